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

import json
import re
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from ..bt.palette import DEFAULT_CHILDREN, NodeModel, Palette, PaletteError
from ..cancel import Cancelled
from . import prompts as P
from .grammar import GRAMMARS, GrammarOptions, build_grammar

Progress = Callable[[str, "float | None"], None]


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
    shots: int | None = None  # None: 1 with a task, else 0
    example: P.Example | None = None
    constrain: bool = True
    repair: int = 2
    samples: int = 1
    simulate: bool = False
    sim_seeds: list[int] | None = None
    seed: int = 0
    temperature: float = 0.0
    sample_temperature: float = 0.8
    max_new_tokens: int = 768
    device: str | None = None
    dtype: str | None = None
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

    def to_dict(self) -> dict:
        return {
            "tree": self.text, "ok": self.ok,
            "diagnostics": [d.to_dict(self.index, None) if self.index is not None else
                            {"code": d.code, "severity": int(d.severity), "message": d.message}
                            for d in self.diagnostics],
            "attempts": [a.to_dict() for a in self.attempts], "prompt": self.prompt, "model": self.model,
            "palette_nodes": self.palette_nodes, "timing": self.timing, "tokens": self.tokens,
            "simulation": self.simulation,
        }


# --- request from CLI arguments / a task ------------------------------------------------------

def _task_info(task_id: str) -> tuple[Path, dict]:
    from ..taskdir import task_dir

    try:
        d = task_dir(task_id)
    except KeyError as e:
        raise GenerationError(str(e.args[0])) from e
    try:
        return d, json.loads((d / "task.json").read_text())
    except (OSError, ValueError) as e:
        raise GenerationError(f"task {task_id}: cannot read task.json: {e}") from e


def request_from_args(args) -> GenerationRequest:
    req = GenerationRequest(
        description=args.description, task_id=args.task, palette_files=list(args.palette or []),
        actions=[a.strip() for a in args.actions.split(",") if a.strip()] if args.actions else None,
        model=args.model, adapter=args.adapter, shots=args.shots, constrain=not args.no_constrain,
        repair=max(0, args.repair), samples=max(1, args.samples), simulate=bool(args.task and (args.simulate or args.samples > 1)),
        seed=args.seed, temperature=args.temperature, max_new_tokens=args.max_new_tokens,
        device=args.device, dtype=args.dtype, time_budget_s=args.time_budget,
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


_NAMED_ACTIONS = re.compile(r"available actions are:?\s*(.+)$", re.I | re.S)


def actions_named_in(text: str) -> list[str]:
    """Names quoted after 'The available actions are:' (the paper's task texts)."""
    m = _NAMED_ACTIONS.search(text or "")
    return re.findall(r'"([^"]+)"', m.group(1)) if m else []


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
            pal = pal.with_models(list(Palette.from_files(files).user.values()))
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


# --- decoding ------------------------------------------------------------------------------------

def stop_token_ids(tokenizer, style: str) -> list[int]:
    ids = []
    if tokenizer.eos_token_id is not None:
        ids.append(tokenizer.eos_token_id)
    if style == "chat":
        for t in ("<end_of_turn>", "<|eot_id|>", "<|im_end|>", "<|end|>"):
            tid = tokenizer.convert_tokens_to_ids(t)
            if isinstance(tid, int) and tid != tokenizer.unk_token_id and tid >= 0 and tid not in ids:
                ids.append(tid)
    return ids


def _vocab_size(model) -> int:
    emb = model.get_output_embeddings()
    return int(emb.weight.shape[0]) if emb is not None else int(model.config.vocab_size)


def decode(lm, prompt: str, *, ebnf: str | None, max_new_tokens: int, temperature: float, seed: int,
           cancel: threading.Event | None, deadline: float | None, progress: Progress | None) -> tuple[str, int, int, str]:
    """(text, prompt tokens, new tokens, stop reason) for one completion."""
    import torch
    from transformers import LogitsProcessorList, StoppingCriteria, StoppingCriteriaList

    tok, model = lm.tokenizer, lm.model
    style = lm.prompt_style
    ids = P.encode_prompt(tok, prompt)
    input_ids = torch.tensor([ids], device=lm.device)
    stops = stop_token_ids(tok, style)
    procs = LogitsProcessorList()
    if ebnf is not None:
        procs.append(GRAMMARS.logits_processor(tok, _vocab_size(model), stops, ebnf))  # fresh per call
    why = {"stop": "eos"}
    n0 = len(ids)

    class Watch(StoppingCriteria):
        def __call__(self, input_ids, scores, **kw):
            n = input_ids.shape[1] - n0
            if progress and n and n % 32 == 0:
                progress(f"generating: {n} tokens", None)
            if cancel is not None and cancel.is_set():
                why["stop"] = "cancelled"
                return torch.ones(input_ids.shape[0], dtype=torch.bool, device=input_ids.device)
            if deadline is not None and time.time() > deadline:
                why["stop"] = "time"
                return torch.ones(input_ids.shape[0], dtype=torch.bool, device=input_ids.device)
            return torch.zeros(input_ids.shape[0], dtype=torch.bool, device=input_ids.device)

    torch.manual_seed(seed)
    gen_kwargs = dict(
        max_new_tokens=max_new_tokens, logits_processor=procs, stopping_criteria=StoppingCriteriaList([Watch()]),
        eos_token_id=stops or None, pad_token_id=tok.pad_token_id, attention_mask=torch.ones_like(input_ids),
    )
    if temperature and temperature > 0:
        gen_kwargs.update(do_sample=True, temperature=temperature, top_p=0.95, top_k=0)
    else:
        gen_kwargs.update(do_sample=False, temperature=None, top_p=None, top_k=None)
    with lm.lock, torch.no_grad():
        out = model.generate(input_ids, **gen_kwargs)
    new = out[0, n0:].tolist()
    if why["stop"] == "eos" and (not new or new[-1] not in stops) and len(new) >= max_new_tokens:
        why["stop"] = "max_tokens"
    if why["stop"] == "cancelled":
        raise Cancelled()
    text = tok.decode([t for t in new if t not in stops], skip_special_tokens=True)
    return text, n0, len(new), why["stop"]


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
    from ..bt.parse import parse_xml
    from ..check import check_text
    from ..fix import fix_all
    from .backend import ModelError, get_model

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
        lm = get_model(req.model, req.adapter, req.device, req.dtype, progress, cancel)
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
        ebnf = build_grammar(palette, req.grammar)

    do_sim = bool(req.task_id) and (req.simulate or req.samples > 1)
    attempts: list[Attempt] = []
    best = None  # (score, text, diags)
    first_prompt = None
    total_prompt_tokens = total_new = 0
    final_sim = None
    for k in range(max(1, req.samples)):
        history: list[tuple[str, str]] = []
        temp = req.temperature if k == 0 else (req.temperature or req.sample_temperature)
        for r in range(req.repair + 1):
            check_cancel()
            if deadline is not None and time.time() > deadline:
                break
            parts = P.PromptParts(description, palette, shown, example, history, req.ports_in_prompt)
            prompt = P.build_prompt(parts, style, lm.tokenizer)
            first_prompt = first_prompt or prompt
            if progress:
                progress(f"Generating (sample {k + 1}/{req.samples}, attempt {r + 1}/{req.repair + 1})", None)
            ta = time.time()
            raw, n_p, n_new, stop = decode(lm, prompt, ebnf=ebnf, max_new_tokens=req.max_new_tokens,
                                           temperature=temp, seed=req.seed + 1000 * k + r, cancel=cancel,
                                           deadline=deadline, progress=progress)
            total_prompt_tokens += n_p
            total_new += n_new
            text = extract_tree(raw)
            _, diags = check_text(text, palette)
            fixes: list[str] = []
            if _errors(diags):
                fr = fix_all(text, palette, profile="paper")
                if len(_errors(fr.diagnostics)) < len(_errors(diags)):
                    text, diags, fixes = fr.text, fr.diagnostics, fr.applied
            att = Attempt(k, r, n_p, n_new, round(time.time() - ta, 3), raw, text, len(_errors(diags)), fixes, stop)
            attempts.append(att)
            n_err = len(_errors(diags))
            sim_ok = None
            if n_err == 0 and do_sim:
                check_cancel()
                sim = _simulate(text, req, progress, cancel)
                att.simulation = sim
                sim_ok = bool(sim and sim.get("passed"))
                final_sim = sim
            score = (n_err, 0 if sim_ok or sim_ok is None else 1, len(text))
            if best is None or score < best[0]:
                best = (score, text, diags, att.simulation)
            if n_err == 0 and (sim_ok is None or sim_ok):
                break
            if n_err == 0:
                break  # valid but the simulation failed: draw another sample instead of repairing
            if r < req.repair:
                doc_index = parse_xml(text).index
                history = history + [(raw if stop == "eos" else text,
                                      P.REPAIR_REQUEST.format(problems=P.format_problems(_errors(diags), doc_index)))]
        if best and best[0][0] == 0 and (not do_sim or best[0][1] == 0):
            break
        if deadline is not None and time.time() > deadline:
            break
    if best is None:
        raise GenerationError("time budget spent before any tree was generated")
    _, text, diags, sim = best

    ok = not _errors(diags) and (not do_sim or bool(sim and sim.get("passed")))
    t_end = time.time()
    return GenerationResult(
        text=text, ok=ok, diagnostics=diags, attempts=attempts, prompt=first_prompt or "",
        model=lm.spec.to_dict() | {"device": lm.device, "dtype": lm.dtype, "prompt_style": style,
                                   "constrained": ebnf is not None},
        palette_nodes=[m.name for m in palette.user.values()],
        timing={"load_s": round(t_loaded - t0, 3), "generate_s": round(t_end - t_loaded, 3), "total_s": round(t_end - t0, 3),
                "tokens_per_s": round(total_new / max(1e-9, sum(a.seconds for a in attempts)), 2)},
        tokens={"prompt": total_prompt_tokens, "generated": total_new},
        simulation=sim if do_sim else None, index=parse_xml(text).index,
    )


def _simulate(text: str, req: GenerationRequest, progress, cancel) -> dict | None:
    try:
        from ..sim import api as sim_api
    except ImportError as e:  # the simulator is optional for generation
        return {"passed": False, "error": f"simulator not available: {e}"}
    if progress:
        progress(f"Simulating the tree on task {req.task_id}", None)
    rep = sim_api.simulate(text, req.task_id, seeds=req.sim_seeds, progress=progress, cancel=cancel)
    return rep.to_dict() if hasattr(rep, "to_dict") else {"passed": bool(getattr(rep, "passed", False))}
