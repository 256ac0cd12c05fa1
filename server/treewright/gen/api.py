"""Generation: description + palette -> a checked (and repaired) BT.CPP v4 tree.

    generate(request, progress=None, cancel=None) -> GenerationResult

Steps: resolve the palette (files, the task's, --actions, or the actions named in
the description); load the model once per process (backend.get_model); build the
prompt (the paper's templates for the Llama-2 family, the chat template else);
decode, constrained by the palette's grammar unless ``constrain=False``; check
the text (treewright.check.check_text), apply the paper's static fixes
(treewright.fix.fix_all profile "paper"), and when errors remain prompt again
with the diagnostics, up to ``repair`` times. With a task and ``simulate`` (or
``samples`` > 1) each valid tree is simulated (treewright.sim.api.simulate) and
the first that passes is kept; further samples are drawn at temperature
``sample_temperature``.

Cancellation: ``cancel.is_set()`` is checked between tokens and between steps;
it raises treewright.cancel.Cancelled. ``time_budget_s`` bounds the whole call
(the current decode stops, the best tree so far is returned).
"""
from __future__ import annotations

import logging
import re
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from ..bt.palette import DEFAULT_CHILDREN, NodeModel, Palette, PaletteError
from ..bt import palette as BP
from ..bt.parse import parse_xml
from ..check import check_text
from ..fix import fix_all
from ..cancel import Cancelled
from ..taskdir import TaskError, task_spec
from . import prompts as P
from .backend import ModelError, get_model
from .prompts import actions_named_in  # noqa: F401  (part of this module's API)
from .decode import decode_batch
from .draft import draft as draft_tree
from .verdict_edits import edit_by_verdict
from .grammar import GrammarOptions, build_grammar
from .grounding import ground
from .rank import coverage, named_nodes

Progress = Callable[[str, "float | None"], None]

_log = logging.getLogger(__name__)


#: candidates decoded as one batch by default (row 0 greedy): with bf16 decoding a batch of 8 costs about
#: 1.3x one row on 2 cores, and under a task the simulator keeps the first that does the job
DEFAULT_SAMPLES = 8
#: batches of DEFAULT_SAMPLES at most, with a task: while no candidate passes the simulation (after the
#: verdict edits), another batch with other seeds. Only where the simulator judges: without a task the judge
#: would be coverage, and on the open descriptions more batches found hot samples that use every counted
#: action and value in trees that do not do the job (a Fallback between the two waypoints, "Water 3
#: liters" for "row 3"), so there one batch it is
DEFAULT_ROUNDS = 3


class GenerationError(Exception):
    """Bad request (unknown task, unreadable palette, no model): a clear message."""


@dataclass
class GenerationRequest:
    description: str | None = None
    task_id: str | None = None
    palette: Palette | None = None
    palette_files: list[str] = field(default_factory=list)
    actions: list[str] | None = None
    model: str = "embedded"
    adapter: str | None = None
    mix_adapter: str | None = None  # None: the model config's mix adapter (half the search's rows); "none": no mix
    shots: int | None = None  # None: 1 with a task, else 0
    example: P.Example | None = None
    constrain: bool = True
    repair: int = 2
    samples: int = DEFAULT_SAMPLES  # K candidates decoded as one batch (row 0 greedy); 1: exactly one greedy sample
    simulate: bool = False
    ground: bool = True  # restrict literal values to those of the description and palette (gen/grounding.py)
    cover: bool = True  # keep the top control open until every node the description names is in (decode.CoverGuard)
    draft: bool = True  # the search (samples > 1) also ranks the rule-based draft of the description (gen/draft.py)
    rounds: int = DEFAULT_ROUNDS  # with a task: batches at most, another (other seeds) while none passes
    verdict_edits: bool = True  # with a task: edit a failing tree by the simulator's verdict (gen/verdict_edits.py)
    sim_seeds: list[int] | None = None
    seed: int = 0
    temperature: float = 0.0
    sample_temperature: float = 1.0
    max_new_tokens: int = 768
    device: str | None = None
    dtype: str | None = None
    quantize: str | None = None  # fp | bf16 | int8 (CPU) | auto; None: backend.default_quantize
    time_budget_s: float | None = None
    grammar: GrammarOptions = field(default_factory=GrammarOptions)
    ports_in_prompt: bool | None = None


@dataclass
class Attempt:
    sample: int
    repair: int
    prompt_tokens: int
    new_tokens: int
    seconds: float
    raw: str
    text: str
    errors: int
    fixes: list[str]
    stop: str  # eos | max_tokens | time | cancelled
    simulation: dict | None = None
    prompt: str = ""  # the repair prompt (repair attempts only; the first prompt is GenerationResult.prompt)
    mix: bool = False  # decoded with the mix adapter
    draft: bool = False  # the rule-based draft (gen/draft.py), not decoded

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass
class GenerationResult:
    text: str
    ok: bool  # no error left (and the simulation passed when asked)
    diagnostics: list
    attempts: list[Attempt]
    prompt: str
    model: dict
    palette_nodes: list[str]
    timing: dict
    tokens: dict
    simulation: dict | None = None
    index: object = None
    selection: dict | None = None  # which candidate won and why

    def to_dict(self) -> dict:
        return {
            "tree": self.text, "ok": self.ok,
            "diagnostics": [d.to_dict(self.index, None) if self.index is not None else
                            {"code": d.code, "severity": int(d.severity), "message": d.message}
                            for d in self.diagnostics],
            "attempts": [a.to_dict() for a in self.attempts], "prompt": self.prompt, "model": self.model,
            "palette_nodes": self.palette_nodes, "timing": self.timing, "tokens": self.tokens,
            "simulation": self.simulation, "selection": self.selection,
        }


# --- request from CLI arguments / a task ------------------------------------------------------

def _task_info(task_id: str) -> tuple[Path, dict]:
    try:
        return task_spec(task_id)
    except KeyError as e:
        raise GenerationError(str(e.args[0])) from e
    except TaskError as e:
        raise GenerationError(str(e)) from e


def request_from_args(args) -> GenerationRequest:
    req = GenerationRequest(
        description=args.description, task_id=args.task, palette_files=list(args.palette or []),
        actions=[a.strip() for a in args.actions.split(",") if a.strip()] if args.actions else None,
        model=args.model, adapter=args.adapter, mix_adapter=getattr(args, "mix_adapter", None), shots=args.shots, constrain=not args.no_constrain,
        repair=max(0, args.repair), samples=max(1, args.samples), simulate=bool(args.task and (args.simulate or args.samples > 1)),
        seed=args.seed, temperature=args.temperature, max_new_tokens=args.max_new_tokens,
        device=args.device, dtype=args.dtype, time_budget_s=args.time_budget, ground=not args.no_ground,
        cover=not getattr(args, "no_cover", False), draft=not getattr(args, "no_draft", False), rounds=max(1, getattr(args, "rounds", DEFAULT_ROUNDS)), verdict_edits=not getattr(args, "no_verdict_edits", False),
        quantize=getattr(args, "quantize", None),
        sample_temperature=args.sample_temperature,
        grammar=GrammarOptions(max_depth=max(1, args.max_depth), max_children=max(1, args.max_children)),
    )
    if args.example:
        try:
            tree = Path(args.example).read_text(encoding="utf-8")
        except OSError as e:
            raise GenerationError(f"cannot read example {args.example}: {e.strerror or e}") from e
        if not args.example_description:
            raise GenerationError("--example needs --example-description")
        req.example = P.Example(args.example_description, tree)
        if req.shots is None:
            req.shots = 1
    return req


def resolve_palette(req: GenerationRequest, description: str) -> tuple[Palette, list[str] | None]:
    """The palette the tree may use and the node names to show in the prompt."""
    files = list(req.palette_files)
    if req.task_id:
        d, _ = _task_info(req.task_id)
        if (d / "palette.xml").is_file():
            files.append(str(d / "palette.xml"))
    try:
        pal = req.palette.with_models([]) if req.palette is not None else Palette("4")
        if files:
            pal = pal.with_models(list(BP.resolve(files)[0].user.values()))
    except PaletteError as e:
        raise GenerationError(str(e)) from e
    wanted = req.actions or (actions_named_in(description) if not pal.user else None)
    shown = None
    if wanted:
        lower = {n.lower(): n for n in pal.nodes}
        shown = []
        for a in wanted:
            if a.lower() in lower:
                shown.append(lower[a.lower()])
            elif re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", a):
                name = a[0].upper() + a[1:]
                pal.add(NodeModel(name, "Action", {}, DEFAULT_CHILDREN["Action"], source="--actions"))
                shown.append(name)
            else:
                raise GenerationError(f"action name {a!r} is not a valid node name")
    if not any(m.category in ("Action", "Condition") for m in pal.user.values()):
        raise GenerationError(
            "no actions to build the tree from: pass --palette FILE, --actions \"A,B\", a --task, or name them "
            'in the description (The available actions are: "A", "B")'
        )
    return pal, shown


# --- reading the answer ---------------------------------------------------------------------------

def extract_tree(raw: str) -> str:
    """The XML tree inside a model's answer (prose and code fences around it dropped)."""
    s = raw.strip()
    s = re.sub(r"^```[a-zA-Z]*\n?|```\s*$", "", s).strip()
    a = s.find("<root")
    if a >= 0:
        b = s.rfind("</root>")
        return s[a: b + len("</root>")] if b > a else s[a:]
    a = s.find("<BehaviorTree")
    if a >= 0:
        b = s.rfind("</BehaviorTree>")
        body = s[a: b + len("</BehaviorTree>")] if b > a else s[a:]
        return f'<root BTCPP_format="4">\n{body}\n</root>'
    return s


# --- the loop ------------------------------------------------------------------------------------

def _errors(diags) -> list:
    return [d for d in diags if int(d.severity) == 1]


def generate(request: GenerationRequest, progress: Progress | None = None,
             cancel: threading.Event | None = None) -> GenerationResult:

    t0 = time.time()
    req = request
    deadline = (t0 + req.time_budget_s) if req.time_budget_s else None

    def check_cancel():
        if cancel is not None and cancel.is_set():
            raise Cancelled()

    # what to generate
    task = None
    description = req.description
    shots = req.shots
    example = req.example
    if req.task_id:
        tdir, task = _task_info(req.task_id)
        if description is None:
            description = task.get("zero_shot_task") or task.get("one_shot_task")  # for the palette; re-read below
    if not description or not description.strip():
        raise GenerationError("nothing to generate: give a description or a task")
    palette, shown = resolve_palette(req, description)
    check_cancel()
    try:
        lm = get_model(req.model, req.adapter, req.device, req.dtype, progress, cancel, quantize=req.quantize,
                       mix_adapter=req.mix_adapter)
    except ModelError as e:
        raise GenerationError(str(e)) from e
    if shots is None:
        # the paper prompts the Llama-2 models one-shot; the embedded adapter is trained on
        # single-turn prompts, and one-shot makes it copy the example, so zero-shot there
        shots = 1 if (req.task_id and lm.prompt_style == "llama2") or example is not None else 0
    if req.task_id and req.description is None:
        description = task.get("one_shot_task" if shots == 1 else "zero_shot_task") or description
    if req.task_id and shots == 1 and example is None:
        ex_file = tdir / "example.xml"
        ex_tree = ex_file.read_text(encoding="utf-8") if ex_file.is_file() else task.get("one_shot_example_bt_paper")
        if ex_tree and task.get("one_shot_example_description"):
            example = P.Example(task["one_shot_example_description"], ex_tree)
    if shots == 1 and example is None:
        raise GenerationError("one-shot needs an example: a --task with an example, or --example and --example-description")
    if shots == 0:
        example = None
    t_loaded = time.time()
    check_cancel()
    style = lm.prompt_style
    ebnf = None
    if req.constrain:
        if progress:
            progress("Building the grammar from the palette", None)
        ebnf = build_grammar(palette, req.grammar, grounding=ground(description, palette) if req.ground else None)
    grounded = ebnf is not None and req.ground

    do_sim = bool(req.task_id) and (req.simulate or req.samples > 1)
    cover = named_nodes(description, palette) if (req.cover and ebnf is not None) else None
    attempts: list[Attempt] = []
    total_prompt_tokens = total_new = 0
    k = max(1, req.samples)
    parts = P.PromptParts(description, palette, shown, example, [], req.ports_in_prompt)
    prompt = P.build_prompt(parts, style, lm.tokenizer)
    rounds = max(1, req.rounds) if k > 1 else 1
    # with a mix adapter the last half of the rows decode with it (their own greedy row first): the two
    # adapters' candidates are ranked together, by the validator, the simulation and coverage
    mix_rows = [i >= k - k // 2 for i in range(k)] if (k > 1 and getattr(lm, "row_adapter", None) is not None) else None
    cands: list[Candidate] = []
    seen: dict[str, Candidate] = {}
    edits: list[str] = []
    dt = 0.0
    winner, why = None, ""
    row_cap: int | None = None
    rounds_done = 0
    for rnd in range(rounds):
        if rnd > 0:
            if not _another_round(winner, do_sim):
                break
            check_cancel()
            if deadline is not None and time.time() > deadline:
                break
        if progress:
            msg = (f"Generating {k} candidate{'s' if k > 1 else ''} as one batch" if k > 1 else "Generating")
            if rnd > 0:
                msg = f"{msg} (round {rnd + 1} of {rounds}: the best so far {_incomplete(winner)})"
            progress(msg, None)
        ta = time.time()
        # later rounds: other seeds, every row sampled (the greedy row would repeat round 1's)
        outs, n_p = decode_batch(lm, prompt, k=k, ebnf=ebnf, max_new_tokens=req.max_new_tokens,
                                 temperature=req.sample_temperature if req.temperature <= 0 else req.temperature,
                                 seed=req.seed + ROUND_SEED_STEP * rnd, cancel=cancel, deadline=deadline, progress=progress,
                                 greedy_first=req.temperature <= 0 and rnd == 0, cover=cover, row_cap=row_cap,
                                 mix_rows=mix_rows)
        dt_r = time.time() - ta
        rounds_done = rnd + 1
        if rnd == 0 and outs[0].greedy and outs[0].stop == "eos":
            n0 = outs[0].new_tokens  # the greedy tree's length caps the later rounds' rows (as decode_batch does)
            row_cap = max(2 * n0, n0 + 64)
        dt += dt_r
        total_prompt_tokens += n_p
        fresh: list[Candidate] = []
        for i, c in enumerate(outs):
            total_new += c.new_tokens
            cand = _candidate(len(attempts), c.text, c.stop, description, palette)
            att = Attempt(rnd * k + i, 0, n_p if i == 0 else 0, c.new_tokens, round(dt_r, 3), c.text, cand.text,
                          len(cand.errors), cand.fixes, c.stop, mix=c.mix)
            attempts.append(att)
            cand.attempt = att
            if cand.text in seen:
                continue
            seen[cand.text] = cand
            fresh.append(cand)
        if rnd == 0 and k > 1 and req.draft:
            d = _draft_candidate(len(attempts), description, palette, seen)
            if d is not None:
                attempts.append(d.attempt)
                seen[d.text] = d
                fresh.append(d)
        fresh.sort(key=lambda c: c.key())
        if fresh:
            w, w_why = _select(fresh, do_sim, req, progress, cancel, deadline, of=k * (rnd + 1), distinct=len(seen))
            if winner is None or w.key() < winner.key():
                winner, why = w, w_why
        cands = sorted(cands + fresh, key=lambda c: c.key())
        if do_sim and req.verdict_edits and not _good(winner, do_sim) and fresh:
            edited, edits = _verdict_edit_search(fresh, req, description, palette, progress, cancel, deadline)
            if edited is not None:
                winner, why = edited, f"{why}; edited by the simulator's verdict: " + "; ".join(edits) + ": " + _reason(edited, do_sim)
    # repair: re-prompt with the validator's diagnostics (invalid tree) or the simulation's verdict
    history: list[tuple[str, str]] = []
    r = 0
    while r < req.repair and not _good(winner, do_sim):
        check_cancel()
        if deadline is not None and time.time() > deadline:
            break
        r += 1
        problems = _problems(winner)
        history = history + [(winner.attempt.raw if winner.attempt.stop == "eos" else winner.text,
                              P.REPAIR_REQUEST.format(problems=problems))]
        rp = P.build_prompt(P.PromptParts(description, palette, shown, example, history, req.ports_in_prompt),
                            style, lm.tokenizer)
        if progress:
            progress(f"Repairing (attempt {r}/{req.repair}): {problems.splitlines()[0][2:]}", None)
        ta = time.time()
        (c,), n_p = decode_batch(lm, rp, k=1, ebnf=ebnf, max_new_tokens=req.max_new_tokens, temperature=0.0,
                                 seed=req.seed + r, cancel=cancel, deadline=deadline, progress=progress, cover=cover)
        total_prompt_tokens += n_p
        total_new += c.new_tokens
        cand = _candidate(len(attempts), c.text, c.stop, description, palette)
        att = Attempt(0, r, n_p, c.new_tokens, round(time.time() - ta, 3), c.text, cand.text, len(cand.errors),
                      cand.fixes, c.stop, prompt=rp)
        attempts.append(att)
        cand.attempt = att
        if do_sim and not cand.errors:
            cand.simulation = _simulate(cand.text, req, progress, cancel)
            att.simulation = cand.simulation
        if cand.key() < winner.key() or _good(cand, do_sim):
            winner = cand
            why = f"repair attempt {r} " + _reason(cand, do_sim)
    text, diags = winner.text, winner.diags
    sim = winner.simulation
    ok = not _errors(diags) and (not do_sim or bool(sim and sim.get("passed")))
    if progress:
        progress(f"Chosen: {why}", None)
    t_end = time.time()
    return GenerationResult(
        text=text, ok=ok, diagnostics=diags, attempts=attempts, prompt=prompt,
        model=lm.spec.to_dict() | {"device": lm.device, "dtype": lm.dtype, "prompt_style": style,
                                   "constrained": ebnf is not None, "grounded": grounded, "cover": cover or []},
        palette_nodes=[m.name for m in palette.user.values()],
        timing={"load_s": round(t_loaded - t0, 3), "generate_s": round(t_end - t_loaded, 3), "total_s": round(t_end - t0, 3),
                "tokens_per_s": round(total_new / max(1e-9, sum(a.seconds for a in attempts if a.repair > 0) + dt), 2)},
        tokens={"prompt": total_prompt_tokens, "generated": total_new},
        simulation=sim if do_sim else None, index=parse_xml(text).index,
        selection={"candidate": winner.index, "of": k * rounds_done, "rounds": rounds_done, "reason": why, "coverage": winner.coverage.to_dict(),
                   "candidates": [c.summary() for c in cands], "edits": edits},
    )


@dataclass
class Candidate:
    """One decoded tree, checked (and fixed by the paper's static analysis when that helps)."""

    index: int
    text: str
    diags: list
    fixes: list[str]
    coverage: object
    stop: str
    simulation: dict | None = None
    attempt: Attempt | None = None

    @property
    def mix(self) -> bool:
        """Decoded with the mix adapter."""
        return self.attempt is not None and self.attempt.mix

    @property
    def draft(self) -> bool:
        """The rule-based draft of the description (gen/draft.py)."""
        return self.attempt is not None and self.attempt.draft

    @property
    def errors(self) -> list:
        return _errors(self.diags)

    def sim_rank(self) -> int:
        if self.simulation is None:
            return 1
        return 0 if self.simulation.get("passed") else 2

    def seeds_passed(self) -> float:
        sims = (self.simulation or {}).get("seeds") or []
        return sum(1 for s in sims if s.get("passed")) / len(sims) if sims else 0.0

    def key(self):
        """Validator first, then the simulation (passed < not run < failed, then seeds passed), then coverage;
        on a tie the rule-based draft first (decoded trees that match its coverage were wrong in structure in
        every held-out case read: docs/eval/open/draft.md), then the first decoded."""
        return (len(self.errors), self.sim_rank(), -self.seeds_passed(), -self.coverage.score, not self.draft, self.index)

    def summary(self) -> dict:
        d = {"candidate": self.index, "errors": len(self.errors), "coverage": round(self.coverage.score, 3)}
        if self.mix:
            d["adapter"] = "mix"
        if self.draft:
            d["source"] = "draft"
        if self.simulation is not None:
            d["simulation"] = "passed" if self.simulation.get("passed") else "failed"
        return d


def _candidate(i: int, raw: str, stop: str, description: str, palette: Palette) -> Candidate:

    text = extract_tree(raw)
    _, diags = check_text(text, palette)
    fixes: list[str] = []
    if _errors(diags):
        fr = fix_all(text, palette, profile="paper")
        if len(_errors(fr.diagnostics)) < len(_errors(diags)):
            text, diags, fixes = fr.text, fr.diagnostics, fr.applied
    return Candidate(i, text, diags, fixes, coverage(description, palette, text), stop)


def _draft_candidate(index: int, description: str, palette: Palette, seen: dict) -> Candidate | None:
    """The rule-based draft as one more candidate (None: the words name no palette node, or a model row
    wrote the same tree)."""
    t0 = time.time()
    try:
        text = draft_tree(description, palette)
    except Exception:  # noqa: BLE001 - the draft is one optional candidate: its failure must not end the search
        _log.exception("the rule-based draft failed on this description; the search goes on without it")
        return None
    if not text:
        return None
    cand = _candidate(index, text, "draft", description, palette)
    if cand.text in seen:
        return None
    cand.attempt = Attempt(index, 0, 0, 0, round(time.time() - t0, 3), text, cand.text, len(cand.errors), cand.fixes,
                           "draft", draft=True)
    return cand


def _good(c: Candidate, do_sim: bool) -> bool:
    return not c.errors and (not do_sim or c.sim_rank() == 0)


#: seed offset between search rounds (decode_batch seeds row i's generator with seed * 1009 + i)
ROUND_SEED_STEP = 7919


def _another_round(c: Candidate | None, do_sim: bool) -> bool:
    """Whether another batch may find more: only under a task (the simulator judges, see DEFAULT_ROUNDS),
    while the best candidate is invalid or fails the simulation."""
    return do_sim and (c is None or not _good(c, do_sim))


def _incomplete(c: Candidate | None) -> str:
    if c is None:
        return "is missing"
    if c.errors:
        return f"has {len(c.errors)} error(s)"
    return "fails the simulation"


def _reason(c: Candidate, do_sim: bool) -> str:
    bits = ["valid" if not c.errors else f"{len(c.errors)} error(s) left", f"covers {c.coverage.summary()}"]
    if do_sim and c.simulation is not None:
        sims = c.simulation.get("seeds") or []
        n = sum(1 for s in sims if s.get("passed"))
        bits.append(f"simulation passed {n}/{len(sims)} seeds" if sims else
                    ("simulation passed" if c.simulation.get("passed") else "simulation failed"))
    return ", ".join(bits)


def _select(cands: list[Candidate], do_sim: bool, req: GenerationRequest, progress, cancel, deadline,
            of: int | None = None, distinct: int | None = None):
    """The winner among the batch and why: ranked by the validator and coverage; with a task, the
    valid candidates are simulated in that order and the first that passes every seed wins."""
    if do_sim:
        for c in cands:
            if c.errors:
                continue
            if deadline is not None and time.time() > deadline:
                break
            if progress:
                progress(f"Simulating candidate {c.index + 1} ({_reason(c, False)})", None)
            c.simulation = _simulate(c.text, req, progress, cancel)
            if c.attempt is not None:
                c.attempt.simulation = c.simulation
            if c.sim_rank() == 0:
                break
        cands.sort(key=lambda c: c.key())
    w = cands[0]
    of = of or req.samples
    n = distinct or len(cands)
    head = (f"candidate {w.index + 1} of {of} ({n} distinct)" if n > 1 else
            ("the only candidate" if of == 1 else f"candidate 1 of {of} (all {of} the same tree)"))
    if w.mix:
        head += ", from the mix adapter"
    if w.draft:
        head = f"the rule-based draft of the description (candidate {w.index + 1}, beside {of} decoded)"
    return w, f"{head}: {_reason(w, do_sim)}"


#: how many failing candidates the verdict edits start from, and how many edits each may take
EDIT_CANDIDATES = 3
EDIT_STEPS = 8


def _failing_seed(sim: dict | None) -> dict | None:
    """The first failing seed's result that carries an edit hint (order or surplus), or None."""
    for s in (sim or {}).get("seeds") or []:
        if not s.get("passed"):
            return s if (s.get("order") or s.get("surplus")) else None
    return None


def _verdict_edit_search(cands: list[Candidate], req: GenerationRequest, description: str, palette: Palette,
                         progress, cancel, deadline) -> tuple[Candidate | None, list[str]]:
    """The first edit chain (gen/verdict_edits.py) that turns a valid, failing candidate into a passing one:
    from each of the best EDIT_CANDIDATES failing candidates whose verdict carries a hint (a wrong order,
    or leaves that acted after the job was done), apply the edit, simulate, and repeat while the new verdict
    carries one (at most EDIT_STEPS edits). (None, []) when no chain passes."""
    tried = 0
    for c in cands:
        if c.errors or c.simulation is None or c.sim_rank() == 0 or _failing_seed(c.simulation) is None:
            continue
        tried += 1
        if tried > EDIT_CANDIDATES:
            break
        cur, steps = c, []
        for _ in range(EDIT_STEPS):
            if cancel is not None and cancel.is_set():
                raise Cancelled()
            if deadline is not None and time.time() > deadline:
                return None, []
            e = edit_by_verdict(cur.text, _failing_seed(cur.simulation))
            if e is None:
                break
            nxt = _candidate(c.index, e.text, c.stop, description, palette)
            if nxt.errors:
                break
            steps.append(e.describe())
            if progress:
                progress(f"Candidate {c.index + 1}: {steps[-1]} (the simulator's verdict); simulating", None)
            nxt.simulation = _simulate(nxt.text, req, progress, cancel)
            nxt.attempt = c.attempt
            if nxt.sim_rank() == 0:
                return nxt, steps
            cur = nxt
    return None, []


def _problems(c: Candidate) -> str:
    if c.errors:

        return P.format_problems(c.errors, parse_xml(c.text).index)
    return P.simulation_problems(c.simulation)


def _simulate(text: str, req: GenerationRequest, progress, cancel) -> dict | None:
    try:
        from ..sim import api as sim_api
    except ImportError as e:  # the simulator is optional for generation
        return {"passed": False, "error": f"simulator not available: {e}"}
    if progress:
        progress(f"Simulating the tree on task {req.task_id}", None)
    rep = sim_api.simulate(text, req.task_id, seeds=req.sim_seeds, progress=progress, cancel=cancel,
                           stop_on_failure=True)
    return rep.to_dict() if hasattr(rep, "to_dict") else {"passed": bool(getattr(rep, "passed", False))}
