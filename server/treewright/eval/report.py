"""The evaluation report, rebuilt from the cell files alone: report.json, report.md, chart.png.

Every number in the report is computed here from DIR/cells/*.json; nothing else is read
(besides the paper's figures, which are shown beside ours and labelled as the paper's)."""
from __future__ import annotations

import json
import time
from pathlib import Path
from statistics import mean

from ..atomic import open_for_write
from ..taskdir import TaskError, task_spec
from .cells import MODE_TEXT, MODES, CellStore, write_atomic

PAPER_FILE = Path(__file__).with_name("paper_figures.json")
SHOTS_NAME = {0: "Zero-Shot", 1: "One-Shot"}
SHOTS_SHORT = {0: "ZS", 1: "OS"}
#: our (shots, mode) -> the paper's column name in its validation table
PAPER_COLUMN = {(0, "raw"): "ZS", (1, "raw"): "OS", (1, "fixed"): "OS+SA"}


def paper_figures() -> dict:
    return json.loads(PAPER_FILE.read_text(encoding="utf-8"))


def _task_info(task: str) -> dict:
    try:
        return task_spec(task)[1]
    except (KeyError, TaskError):
        return {}


# --- per-cell facts --------------------------------------------------------------------------------

def cell_facts(rec: dict) -> dict:
    """The few facts of a cell record that the tables count."""
    c = rec["cell"]
    ok = rec.get("status") == "done"
    syn = (rec.get("syntax") or {}) if ok else {}
    sim = (rec.get("simulation") or {}) if ok else {}
    t = rec.get("timing") or {}
    gen = rec.get("generation") or {}
    btcpp = (syn.get("btcpp") or {}).get("status") if ok else None
    run = sim.get("seeds_run") or 0
    return {
        "key": rec["key"], "model": rec.get("model_label") or rec["key"].split("__", 1)[0], "task": c["task"],
        "shots": int(c["shots"]), "mode": c["mode"], "seed": int(c["seed"]), "status": rec.get("status"),
        "error": rec.get("error"),
        "syntax_ok": bool(ok and (syn.get("validator") or {}).get("ok")),
        "validator_errors": (syn.get("validator") or {}).get("errors"),
        "btcpp": btcpp,  # ok | error | n/a | None (cell failed)
        "sim_passed": bool(ok and sim.get("passed")), "sim_invalid": bool(sim.get("invalid")),
        "sim_seed_fraction": (sim.get("seeds_passed", 0) / run) if run else 0.0,
        "sim_reason": sim.get("reason"),
        "decode_s": t.get("decode_s"), "simulate_s": t.get("simulate_s"), "total_s": t.get("total_s"),
        "new_tokens": gen.get("new_tokens"), "attempts": gen.get("attempts"),
        "fixes": gen.get("fixes", []), "fingerprint": rec.get("fingerprint"),
    }


def _pct(a: int, n: int) -> float | None:
    return round(100.0 * a / n, 1) if n else None


def _mean(xs) -> float | None:
    xs = [x for x in xs if x is not None]
    return round(mean(xs), 2) if xs else None


# --- the tables --------------------------------------------------------------------------------

def compute(records: list[dict], planned: list[str] | None = None) -> dict:
    facts = [cell_facts(r) for r in records]
    models = sorted({f["model"] for f in facts})
    tasks = sorted({f["task"] for f in facts})
    shots = sorted({f["shots"] for f in facts})
    modes = [m for m in MODES if any(f["mode"] == m for f in facts)]

    def sel(**kw):
        return [f for f in facts if all(f[k] == v for k, v in kw.items())]

    syntax, btcpp, validation, timing = {}, {}, {}, {}
    for m in models:
        syntax[m], btcpp[m], validation[m], timing[m] = {}, {}, {}, {}
        for s in shots:
            syntax[m][str(s)], btcpp[m][str(s)] = {}, {}
            for mode in modes:
                fs = sel(model=m, shots=s, mode=mode)
                ok = sum(f["syntax_ok"] for f in fs)
                syntax[m][str(s)][mode] = {"ok": ok, "n": len(fs), "pct": _pct(ok, len(fs))}
                judged = [f for f in fs if f["btcpp"] in ("ok", "error")]
                btcpp[m][str(s)][mode] = {
                    "loaded": sum(f["btcpp"] == "ok" for f in judged), "judged": len(judged),
                    "n/a": sum(f["btcpp"] == "n/a" for f in fs), "n": len(fs),
                    "agree_with_validator": sum((f["btcpp"] == "ok") == f["syntax_ok"] for f in judged),
                }
        for t in tasks:
            validation[m][t], timing[m][t] = {}, {}
            for s in shots:
                validation[m][t][str(s)], timing[m][t][str(s)] = {}, {}
                for mode in modes:
                    fs = sel(model=m, task=t, shots=s, mode=mode)
                    if not fs:
                        continue
                    validation[m][t][str(s)][mode] = {
                        "passed": sum(f["sim_passed"] for f in fs), "n": len(fs),
                        "syntax_ok": sum(f["syntax_ok"] for f in fs),
                        "errors": sum(f["status"] != "done" for f in fs),
                        "seed_fraction": _mean(f["sim_seed_fraction"] for f in fs if f["status"] == "done"),
                        "cells": [f["key"] for f in fs],
                    }
                    timing[m][t][str(s)][mode] = {
                        "decode_s": _mean(f["decode_s"] for f in fs), "simulate_s": _mean(f["simulate_s"] for f in fs),
                        "total_s": _mean(f["total_s"] for f in fs), "new_tokens": _mean(f["new_tokens"] for f in fs),
                        "n": len(fs),
                    }
    totals = {m: {str(s): {mode: {"passed_tasks": sum(1 for t in tasks
                                                        if validation[m][t][str(s)].get(mode, {}).get("passed")),
                                  "tasks": sum(1 for t in tasks if mode in validation[m][t][str(s)])}
                           for mode in modes} for s in shots} for m in models}
    have = {f["key"] for f in facts}
    planned = sorted(planned) if planned is not None else sorted(have)
    return {
        "generated_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "counts": {"planned": len(planned), "done": sum(1 for f in facts if f["key"] in set(planned)
                                                        and f["status"] == "done"),
                   "failed": sum(1 for f in facts if f["status"] != "done"), "cells_in_folder": len(facts),
                   "missing": [k for k in planned if k not in have]},
        "fingerprints": {m: sorted({f["fingerprint"] or "" for f in facts if f["model"] == m}) for m in models},
        "models": models, "tasks": tasks, "shots": shots, "modes": modes,
        "syntax": syntax, "btcpp": btcpp, "validation": validation, "validation_totals": totals, "time": timing,
        "cells": facts,
    }


# --- markdown ----------------------------------------------------------------------------------

def _mark(v: dict | None) -> str:
    if not v:
        return "—"
    if v["n"] == 1:
        if v["errors"]:
            return "ERR"
        if v["passed"]:
            return "✓"
        if not v["syntax_ok"]:
            return "inv"
        frac = v.get("seed_fraction") or 0.0
        return f"✗ ({frac:.0%})" if frac else "✗"
    return f"{v['passed']}/{v['n']}"


def _fmt(x, unit="") -> str:
    return "—" if x is None else f"{x:g}{unit}"


def _paper_label(task: str, info: dict) -> str:
    return str(info.get("paper_task", "")) or task


def headline_lines(rep: dict) -> list[str]:
    """The headline table (README): per prompt style, syntax and tasks passed per mode, the paper's beside."""
    paper = rep["paper"]
    ps, pv = paper["syntax_phase2"]["rows"], paper["validation_phase2"]["rows"]

    def paper_passed(model, col):
        return sum(1 for r in pv.values() if r[model][col])

    L = []
    for m in rep["models"]:
        L.append(f"Headline, model `{m}` (syntax: validator; passed: simulation, every seed):")
        L.append("")
        L.append("| prompt | " + " | ".join(rep["modes"]) + " | paper LlamaChat 7B | paper CodeLlama 7B |")
        L.append("|" + "---|" * (len(rep["modes"]) + 3))
        for s in rep["shots"]:
            syn = rep["syntax"][m][str(s)]
            tot = rep["validation_totals"][m][str(s)]
            cells = [f"syntax {_fmt(syn[mo]['pct'], '%')}, passed {tot[mo]['passed_tasks']}/{tot[mo]['tasks']}"
                     for mo in rep["modes"]]
            k = SHOTS_SHORT[s]
            paper_cells = []
            for pm in ("LlamaChat", "CodeLlama"):
                txt = f"syntax {_fmt(ps.get(SHOTS_NAME[s], {}).get(pm), '%')}, passed {k} {paper_passed(pm, k)}/9"
                if s == 1:
                    txt += f", OS+SA {paper_passed(pm, 'OS+SA')}/9"
                paper_cells.append(txt)
            L.append(f"| {SHOTS_NAME[s]} | " + " | ".join(cells) + " | " + " | ".join(paper_cells) + " |")
        L.append("")
    return L


def render_markdown(rep: dict, meta: dict) -> str:
    paper = rep["paper"]
    c = rep["counts"]
    L: list[str] = []
    L.append("# Treewright evaluation: the BTGenBot paper's tables, redone")
    L.append("")
    status = "complete" if c["done"] == c["planned"] and not c["missing"] else "PARTIAL"
    extra = ""
    if c["failed"]:
        extra += f", {c['failed']} failed (recorded)"
    if c["missing"]:
        extra += f", {len(c['missing'])} not run yet"
    L.append(f"**Status: {status}: {c['done']} of {c['planned']} planned cells done{extra}.** "
             f"Built {rep['generated_at']} from the cell files in `cells/` "
             "(`treewright eval --report-only -o DIR` rebuilds this page from them).")
    L.append("")
    if meta.get("command"):
        L.append("Reproduce (resumable; finished cells are kept):")
        L.append("")
        L.append("```")
        L.append(meta["command"])
        L.append("```")
        L.append("")
    ids = meta.get("identities") or {}
    if ids:
        L.append("Models:")
        for label, ident in ids.items():
            L.append(f"- `{label}`: " + ", ".join(f"{k}={v}" for k, v in ident.items() if v is not None))
        L.append("")
    if meta.get("settings"):
        L.append("Settings: " + ", ".join(f"{k}={v}" for k, v in meta["settings"].items()))
        L.append("")
    for m, fps in rep.get("fingerprints", {}).items():
        if len(fps) > 1:
            L.append(f"**Warning: the cells of `{m}` come from {len(fps)} different model files or settings "
                     f"(fingerprints {', '.join(fps)}); rerun `treewright eval` with the same options to recompute "
                     "the stale ones.**")
            L.append("")
    L.extend(headline_lines(rep))
    L.append("Modes (each cell is one model x task x prompt style x mode x generation seed):")
    for m in rep["modes"]:
        L.append(f"- **{m}**: {MODE_TEXT[m]}")
    L.append("")
    L.append("Judges: *syntax* = Treewright's validator against the task's palette (no error); *BT.CPP* = "
             "BehaviorTree.CPP 4.8's own loader (behaviortreepy `create_tree_from_text`, the palette's nodes "
             "registered as port-less simple actions/conditions); a tree whose palette nodes carry ports cannot be "
             "loaded that way and is counted *n/a*, never guessed; *task* = the simulator "
             "(`treewright.sim.api.simulate`, the task's PyBullet world under each simulation seed; pass = every "
             "seed passed; an invalid tree is not simulated and fails).")
    L.append("")

    # syntax
    ps = paper["syntax_phase2"]
    L.append("## Syntactic correctness (share of cells, tasks x generation seeds, whose tree has no validator error)")
    L.append("")
    for m in rep["models"]:
        head = "| prompt | " + " | ".join(rep["modes"]) + \
               f" | paper LlamaChat ({ps['table']}) | paper CodeLlama ({ps['table']}) |"
        L.append(f"Model `{m}`:")
        L.append("")
        L.append(head)
        L.append("|" + "---|" * (len(rep["modes"]) + 3))
        for s in rep["shots"]:
            row = rep["syntax"][m][str(s)]
            cells = [f"{_fmt(row[mo]['pct'], '%')} ({row[mo]['ok']}/{row[mo]['n']})" for mo in rep["modes"]]
            pr = ps["rows"].get(SHOTS_NAME[s], {})
            L.append(f"| {SHOTS_NAME[s]} | " + " | ".join(cells) +
                     f" | {_fmt(pr.get('LlamaChat'), '%')} | {_fmt(pr.get('CodeLlama'), '%')} |")
        L.append("")
        L.append("BehaviorTree.CPP's loader on the same trees (loaded / judged; n/a = palette nodes with ports):")
        L.append("")
        L.append("| prompt | " + " | ".join(rep["modes"]) + " |")
        L.append("|" + "---|" * (len(rep["modes"]) + 1))
        for s in rep["shots"]:
            row = rep["btcpp"][m][str(s)]
            L.append(f"| {SHOTS_NAME[s]} | " + " | ".join(
                f"{row[mo]['loaded']}/{row[mo]['judged']} (n/a {row[mo]['n/a']}; agrees with validator "
                f"{row[mo]['agree_with_validator']}/{row[mo]['judged']})" for mo in rep["modes"]) + " |")
        L.append("")
    L.append(f"Paper, {paper['syntax_phase1']['table']} ({paper['syntax_phase1']['caption']}, "
             f"{paper['syntax_phase1']['judge']}), fine-tuned rows: " + "; ".join(
                 f"{r}: LlamaChat {v['LlamaChat']}%, CodeLlama {v['CodeLlama']}%"
                 for r, v in paper["syntax_phase1"]["rows"].items() if r.startswith("Fine")) + ".")
    L.append("")

    # validation
    pv = paper["validation_phase2"]
    L.append("## Validation per task (simulation verdict)")
    L.append("")
    L.append("✓ passed every simulation seed; ✗ (p%) valid tree, p% of the seeds passed; inv = invalid tree "
             "(not simulated); ERR = the cell failed (see below); k/n = passes over n generation seeds. "
             f"The paper's columns are its {pv['table']} ({pv['caption']}), its own models, labelled *paper*.")
    L.append("")
    cols = [(s, mo) for s in rep["shots"] for mo in rep["modes"]]
    col_name = {(s, mo): f"{SHOTS_SHORT[s]} {mo}" + (f" (= {PAPER_COLUMN[(s, mo)]})" if (s, mo) in PAPER_COLUMN else "")
                for s, mo in cols}
    for m in rep["models"]:
        L.append(f"Model `{m}`:")
        L.append("")
        L.append("| task | " + " | ".join(col_name[c_] for c_ in cols) +
                 " | paper LlamaChat ZS / OS / OS+SA | paper CodeLlama ZS / OS / OS+SA |")
        L.append("|" + "---|" * (len(cols) + 3))
        for t in rep["tasks"]:
            info = _task_info(t)
            n = _paper_label(t, info)
            row = rep["validation"][m][t]
            pr = pv["rows"].get(str(info.get("paper_task")), {})

            def pm(model):
                v = pr.get(model)
                return " / ".join("✓" if v[k] else "·" for k in ("ZS", "OS", "OS+SA")) if v else "—"

            L.append(f"| {n}. {info.get('name', t)} | " + " | ".join(_mark(row.get(str(s), {}).get(mo)) for s, mo in cols)
                     + f" | {pm('LlamaChat')} | {pm('CodeLlama')} |")
        tot = rep["validation_totals"][m]
        L.append("| **tasks passed** | " + " | ".join(
            f"**{tot[str(s)][mo]['passed_tasks']}/{tot[str(s)][mo]['tasks']}**" for s, mo in cols) + " | " +
            " / ".join(str(sum(1 for r in pv["rows"].values() if r["LlamaChat"][k])) for k in ("ZS", "OS", "OS+SA")) +
            " of 9 | " + " / ".join(str(sum(1 for r in pv["rows"].values() if r["CodeLlama"][k]))
                                   for k in ("ZS", "OS", "OS+SA")) + " of 9 |")
        L.append("")
    L.append("![success per task and mode](chart.png)")
    L.append("")

    # time
    L.append("## Time per task (mean seconds of decoding; tokens generated)")
    L.append("")
    L.append("Decoding only (prompt + new tokens, as the paper's inference time); `repair` sums every attempt. "
             "raw and fixed share one unconstrained answer, constrained is the first attempt of the repair call. "
             f"The paper gives no table: \"{paper['time']['text']}\"")
    L.append("")
    for m in rep["models"]:
        gcols = [(s, mo) for s in rep["shots"] for mo in rep["modes"] if mo != "fixed"]
        L.append(f"Model `{m}`:")
        L.append("")
        L.append("| task | " + " | ".join(f"{SHOTS_SHORT[s]} {mo}" for s, mo in gcols) + " | simulation (mean per cell) |")
        L.append("|" + "---|" * (len(gcols) + 2))
        for t in rep["tasks"]:
            info = _task_info(t)
            row = rep["time"][m][t]
            cells = []
            for s, mo in gcols:
                v = row.get(str(s), {}).get(mo)
                cells.append("—" if not v or v["decode_s"] is None else f"{v['decode_s']:.1f} s ({v['new_tokens']:.0f} tok)")
            sims = [v["simulate_s"] for sv in row.values() for v in sv.values() if v.get("simulate_s")]
            L.append(f"| {_paper_label(t, info)}. {info.get('name', t)} | " + " | ".join(cells) +
                     f" | {_fmt(round(mean(sims), 1) if sims else None, ' s')} |")
        L.append("")

    # paper reference models
    pr = paper["reference_models"]
    L.append(f"## The paper's reference models ({pr['table']}: {pr['caption']})")
    L.append("")
    L.append("| task | " + " | ".join(next(iter(pr["rows"].values())).keys()) + " |")
    L.append("|" + "---|" * (1 + len(next(iter(pr["rows"].values())))))
    for t, v in pr["rows"].items():
        L.append(f"| {t} | " + " | ".join("✓" if x else "·" for x in v.values()) + " |")
    L.append("")

    failed = [f for f in rep["cells"] if f["status"] != "done"]
    if failed:
        L.append("## Failed cells (recorded, not fatal)")
        L.append("")
        for f in failed:
            L.append(f"- `{f['key']}`: {(f['error'] or '').splitlines()[0][:300]}")
        L.append("")
    if c["missing"]:
        L.append(f"## Not run yet ({len(c['missing'])})")
        L.append("")
        L.append(", ".join(f"`{k}`" for k in c["missing"][:100]) + (" ..." if len(c["missing"]) > 100 else ""))
        L.append("")
    L.append("## All cells")
    L.append("")
    L.append("<details><summary>one row per cell: its tree is cells/KEY.xml, its record cells/KEY.json</summary>")
    L.append("")
    L.append("| cell | syntax | BT.CPP | simulation | decode s | tokens |")
    L.append("|---|---|---|---|---|---|")
    for f in rep["cells"]:
        sim = "ERR" if f["status"] != "done" else ("pass" if f["sim_passed"] else
                                                    ("invalid" if f["sim_invalid"] else f"fail ({f['sim_seed_fraction']:.0%})"))
        syn = "ok" if f["syntax_ok"] else (f"{f['validator_errors']} err" if f["validator_errors"] is not None else "—")
        L.append(f"| `{f['key']}` | {syn} "
                 f"| {f['btcpp'] or '—'} | {sim} | {_fmt(f['decode_s'])} | {_fmt(f['new_tokens'])} |")
    L.append("")
    L.append("</details>")
    L.append("")
    return "\n".join(L)


# --- chart ---------------------------------------------------------------------------------------

def render_chart(rep: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    models = rep["models"] or ["(none)"]
    series = [(s, mo) for s in rep["shots"] for mo in rep["modes"]]
    tasks = rep["tasks"]
    fig = Figure(figsize=(max(7.0, 1.1 * len(tasks) + 2), 3.4 * len(models) + 1.0), dpi=100)
    colours = {"raw": "#9e9e9e", "fixed": "#f0a030", "constrained": "#4a7bd0", "repair": "#2c9c4a", "search": "#8e44ad"}
    for i, m in enumerate(models):
        ax = fig.add_subplot(len(models), 1, i + 1)
        width = 0.8 / max(1, len(series))
        for j, (s, mo) in enumerate(series):
            ys, zero = [], []
            for k, t in enumerate(tasks):
                v = rep["validation"].get(m, {}).get(t, {}).get(str(s), {}).get(mo)
                ys.append((v.get("seed_fraction") or 0.0) if v else 0.0)
                if v and not ys[-1]:
                    zero.append(k)
            xs = [k + (j - (len(series) - 1) / 2) * width for k in range(len(tasks))]
            ax.bar(xs, ys, width, color=colours.get(mo, "#777"), alpha=0.55 if s == 0 else 1.0,
                   hatch="//" if s == 0 else None, edgecolor="white", label=f"{SHOTS_SHORT[s]} {mo}")
            # run but nothing passed: a mark on the axis (no mark: not run yet)
            ax.plot([xs[k] for k in zero], [0.015] * len(zero), "x", color=colours.get(mo, "#777"), markersize=4)
        ax.set_xticks(range(len(tasks)))
        ax.set_xticklabels([t.split("-", 1)[0] for t in tasks])
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("share of simulation\nseeds passed")
        ax.set_title(f"{m}: task success per mode", fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
        if i == 0:
            ax.legend(fontsize=7, ncol=min(4, max(1, len(series))), loc="lower center", bbox_to_anchor=(0.5, 1.12),
                      frameon=False)
    fig.text(0.01, 0.005, "x on the axis: run, no seed passed; no bar or mark: not run yet", fontsize=7)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    with open_for_write(path) as fh:
        fig.savefig(fh, format="png")


# --- the whole report ------------------------------------------------------------------------------

def build_report(out_dir: Path | str, meta: dict | None = None) -> dict:
    """Rebuild report.json, report.md and chart.png in out_dir from out_dir/cells/*.json."""
    out_dir = Path(out_dir)
    store = CellStore(out_dir)
    records = store.records()
    planned = None
    try:
        planned = [c["key"] for c in json.loads((out_dir / "plan.json").read_text())["cells"]]
    except (OSError, ValueError, KeyError):
        pass
    meta = dict(meta or {})
    prev = {}
    try:
        prev = json.loads((out_dir / "report.json").read_text()).get("meta", {})
    except (OSError, ValueError):
        pass
    for k, v in prev.items():
        meta.setdefault(k, v)
    if "identities" not in meta or not meta["identities"]:
        ids = {}
        for r in records:
            label = r["key"].split("__", 1)[0]
            if r.get("model_identity"):
                ids.setdefault(label, r["model_identity"])
        meta["identities"] = ids
    if "settings" not in meta:
        for r in records:
            if r.get("settings"):
                meta["settings"] = r["settings"]
                break
    rep = compute(records, planned)
    rep["paper"] = paper_figures()
    rep["meta"] = meta
    write_atomic(out_dir / "report.json", json.dumps(rep, indent=1, ensure_ascii=False))
    render_chart(rep, out_dir / "chart.png")
    write_atomic(out_dir / "report.md", render_markdown(rep, meta))
    return rep
