"""Generation on descriptions that come with palettes of their own and no simulation world.

    run_open(cases_file, out_dir, samples=None, seed=0, model="embedded") -> report dict

A cases file is JSON: ``{"cases": [{"id", "description", "palette": "path/relative/to/the/file.xml"}]}``.
Each case is generated with the default settings of ``treewright generate --description ... --palette ...``
(K candidates in one batch, ranked by the validator and by coverage; no simulator, there is no task), and
the winner is judged as a reader of the description would (treewright.gen.rank.coverage):
- **valid**: no validator error against the case's palette;
- **actions**: every action the description names is a node of the tree;
- **structure**: every structure cue of the words is followed ("up to N attempts" -> RetryUntilSuccessful
  num_attempts=N, "repeat N times" -> Repeat num_cycles=N, "until" -> a loop, "otherwise" / "on failure" ->
  an alternative);
- **values**: every number and quoted name of the description is an attribute value, as written.
The report (``open.json``, ``open.md`` in ``out_dir``) has one row per case and the totals.
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from .. import atomic
from ..bt.palette import PaletteError
from ..bt.palette import resolve as resolve_palette
from ..gen.api import DEFAULT_ROUNDS, DEFAULT_SAMPLES, GenerationRequest, generate
from ..gen.rank import coverage


class OpenSetError(Exception):
    """A cases file that cannot be used: the message names the file and what is wrong."""


@dataclass
class OpenCase:
    id: str
    description: str
    palette: Path


def load_cases(path: str | Path) -> list[OpenCase]:
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise OpenSetError(f"{path}: cannot read the cases file: {e}") from e
    raw = data.get("cases") if isinstance(data, dict) else None
    if not isinstance(raw, list) or not raw:
        raise OpenSetError(f'{path}: expected {{"cases": [{{"id", "description", "palette"}}, ...]}}')
    cases, seen = [], set()
    for i, c in enumerate(raw):
        if not isinstance(c, dict) or not all(isinstance(c.get(k), str) and c.get(k).strip()
                                               for k in ("id", "description", "palette")):
            raise OpenSetError(f"{path}: case {i + 1} needs the strings id, description and palette")
        if c["id"] in seen:
            raise OpenSetError(f"{path}: case id {c['id']!r} is used twice")
        seen.add(c["id"])
        pal = (path.parent / c["palette"]).resolve()
        if not pal.is_file():
            raise OpenSetError(f"{path}: case {c['id']!r}: palette file {c['palette']} not found next to the cases file")
        cases.append(OpenCase(c["id"], c["description"], pal))
    return cases


def run_case(case: OpenCase, *, samples: int | None = None, seed: int = 0, model: str = "embedded",
             adapter: str | None = None, cancel=None, cover: bool = True, rounds: int = DEFAULT_ROUNDS,
             mix_adapter: str | None = None, draft: bool = True) -> dict:
    try:
        palette = resolve_palette([str(case.palette)])[0]
    except PaletteError as e:
        raise OpenSetError(f"case {case.id!r}: {e}") from e
    t0 = time.time()
    res = generate(GenerationRequest(description=case.description, palette=palette, model=model, adapter=adapter,
                                     mix_adapter=mix_adapter, samples=samples or DEFAULT_SAMPLES, seed=seed, cover=cover, rounds=rounds,
                                     draft=draft),
                   cancel=cancel)
    cov = coverage(case.description, palette, res.text)
    errors = [d for d in res.diagnostics if int(d.severity) == 1]
    return {
        "id": case.id, "description": case.description, "tree": res.text, "valid": not errors,
        "errors": [f"{d.code} {d.message}" for d in errors],
        "actions": cov.actions, "actions_missing": cov.actions_missing,
        "cues": cov.cues, "cues_missing": cov.cues_missing,
        "values": cov.values, "values_missing": cov.values_missing,
        "selection": (res.selection or {}).get("reason"), "source": _source(res), "seconds": round(time.time() - t0, 2),
        "generated_tokens": res.tokens.get("generated"),
    }


def summarize(rows: list[dict]) -> dict:
    def frac(have: str, missing: str) -> tuple[int, int]:
        n = sum(len(r[have]) for r in rows)
        return n - sum(len(r[missing]) for r in rows), n

    a_ok, a_n = frac("actions", "actions_missing")
    c_ok, c_n = frac("cues", "cues_missing")
    v_ok, v_n = frac("values", "values_missing")
    return {
        "cases": len(rows),
        "valid": sum(1 for r in rows if r["valid"]),
        "every_action_used": sum(1 for r in rows if not r["actions_missing"]),
        "actions": [a_ok, a_n], "cues": [c_ok, c_n], "values": [v_ok, v_n],
        "everything": sum(1 for r in rows if r["valid"] and not (r["actions_missing"] or r["cues_missing"]
                                                                   or r["values_missing"])),
    }


def _source(res) -> str:
    """Which candidate won: the rule-based draft, the mix adapter's rows or the model's own adapter."""
    i = (res.selection or {}).get("candidate")
    a = res.attempts[i] if isinstance(i, int) and 0 <= i < len(res.attempts) else None
    if a is None:
        return "-"
    return "draft" if a.draft else ("mix" if a.mix else "own")


def render_markdown(rep: dict) -> str:
    s = rep["summary"]
    n = s["cases"]
    lines = [
        "# Generation on descriptions with their own palettes",
        "",
        f"{n} cases from `{rep['cases_file']}`, model `{rep['model']}`, {rep['samples']} candidates per case "
        f"(the default of `treewright generate`), seed {rep['seed']}; no simulation (there is no task)"
        + ("; with `--no-cover` (the top control may close before every named action is in)." if rep.get("cover") is False
           else "; named actions kept in by the cover guard (the default)")
        + ("; without the rule-based draft (`--no-draft`)." if rep.get("draft") is False
           else "; the rule-based draft ranked with the decoded trees (the default)."),
        "",
        f"- valid (no validator error): **{s['valid']}/{n}**",
        f"- every named action used: **{s['every_action_used']}/{n}** ({s['actions'][0]}/{s['actions'][1]} actions)",
        f"- structure cues followed: **{s['cues'][0]}/{s['cues'][1]}**",
        f"- values exactly as written: **{s['values'][0]}/{s['values'][1]}**",
        f"- cases with everything above: **{s['everything']}/{n}**",
        "",
        "| case | valid | actions | structure | values | missing | from | s |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rep["rows"]:
        miss = r["actions_missing"] + r["cues_missing"] + r["values_missing"] + r["errors"][:1]
        lines.append(f"| {r['id']} | {'yes' if r['valid'] else 'no'} | "
                     f"{len(r['actions']) - len(r['actions_missing'])}/{len(r['actions'])} | "
                     f"{len(r['cues']) - len(r['cues_missing'])}/{len(r['cues'])} | "
                     f"{len(r['values']) - len(r['values_missing'])}/{len(r['values'])} | "
                     f"{'; '.join(m.replace('|', '/') for m in miss) or '-'} | {r.get('source', '-')} | {r['seconds']} |")
    lines += ["", "from: which candidate won (own: the model's own adapter, mix: the mix adapter, draft: the rule-based "
              "draft). The trees are in `open.json` (`rows[].tree`)."]
    return "\n".join(lines) + "\n"


def run_open(cases_file: str | Path, out_dir: str | Path, *, samples: int | None = None, seed: int = 0,
             model: str = "embedded", adapter: str | None = None, mix_adapter: str | None = None,
             progress: Callable[[str], None] | None = None, cancel=None, cover: bool = True,
             rounds: int = DEFAULT_ROUNDS, draft: bool = True) -> dict:
    cases = load_cases(cases_file)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for i, c in enumerate(cases):
        if progress:
            progress(f"[{i + 1}/{len(cases)}] {c.id}")
        rows.append(run_case(c, samples=samples, seed=seed, model=model, adapter=adapter, mix_adapter=mix_adapter, cancel=cancel, cover=cover,
                             rounds=rounds, draft=draft))
    rep = {"cases_file": Path(cases_file).as_posix(), "model": model, "adapter": adapter, "mix_adapter": mix_adapter, "cover": cover, "rounds": rounds, "draft": draft,
           "samples": samples or DEFAULT_SAMPLES, "seed": seed, "rows": rows, "summary": summarize(rows)}
    atomic.write_text(out / "open.json", json.dumps(rep, indent=1))
    atomic.write_text(out / "open.md", render_markdown(rep))
    return rep
