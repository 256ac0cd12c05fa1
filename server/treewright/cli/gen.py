"""`treewright generate` and `treewright train`: argv/stdout around treewright.gen."""
from __future__ import annotations

import argparse
import json
import sys
import threading
from pathlib import Path

from ..atomic import write_text
from ..errors import UsageError
from ..gen import api
from ..gen import dataengine as DE
from ..gen.api import DEFAULT_ROUNDS, DEFAULT_SAMPLES
from ..gen.grammar import MAX_CHILDREN, MAX_DEPTH
from ..gen.backend import QUANTIZE as QUANTIZE_CHOICES
from ..gen.backend import ModelError, get_model
from . import positive_seconds


def register(sub) -> None:
    g = sub.add_parser(
        "generate", help="generate a behavior tree from a description with a local model",
        description="Generate a BehaviorTree.CPP v4 tree from a task description with a local model "
                    "(default: the embedded Gemma 3 270M + the project's adapter), constrained by a grammar "
                    "built from the palette, then checked, fixed and repaired.",
    )
    src = g.add_mutually_exclusive_group(required=True)
    src.add_argument("--task", metavar="ID|DIR", help="a task: an id (tasks/, TREEWRIGHT_TASKS) or a folder holding "
                                                   "task.json (its text, palette and one-shot example)")
    src.add_argument("--description", metavar="TEXT", help="what the tree should do")
    g.add_argument("--palette", metavar="FILE", action="append", default=[],
                   help="TreeNodesModel file with the available nodes (repeatable)")
    g.add_argument("--actions", metavar="A,B", help="only these palette nodes (comma-separated); "
                   "nodes not in any palette are declared as port-less actions")
    g.add_argument("--model", metavar="NAME|PATH", default="embedded",
                   help="a config in models/ (embedded, btgenbot-llamachat-7b, btgenbot-codellama-7b) or a local folder")
    g.add_argument("--adapter", metavar="PATH", help="LoRA adapter folder ('none': base model alone); it decodes "
                   "every candidate unless --mix-adapter is given too")
    g.add_argument("--mix-adapter", metavar="PATH", help="a second LoRA adapter that decodes the last half of the "
                   "--samples candidates, ranked with the rest (default: the model config's, models/embedded.json "
                   "names models/embedded-mix-adapter; dropped by --adapter; 'none': no mix)")
    g.add_argument("--shots", type=int, choices=(0, 1), default=None,
                   help="0: zero-shot; 1: one-shot with the task's example (default: 1 for the Llama-2 models with --task, as in the paper; 0 for the embedded model, trained zero-shot)")
    g.add_argument("--example", metavar="FILE", help="one-shot example tree (with --example-description)")
    g.add_argument("--example-description", metavar="TEXT")
    g.add_argument("--no-constrain", action="store_true", help="no grammar (the paper's unconstrained decoding)")
    g.add_argument("--repair", type=int, default=2, metavar="N", help="re-prompt with the diagnostics up to N times (default 2)")
    g.add_argument("--samples", type=int, default=DEFAULT_SAMPLES, metavar="K",
                   help="decode K candidates as one batch (the first greedy, the others sampled) and keep the best: "
                        "valid first, then the one that uses every action and value the description names, then, with "
                        f"--task, the first the simulator passes (default {DEFAULT_SAMPLES}; 1: exactly one greedy sample, no simulation)")
    g.add_argument("--simulate", action="store_true", help="with --task: simulate the tree (implied by --samples > 1)")
    g.add_argument("--no-ground", action="store_true",
                   help="let the grammar take any literal value (default: numbers and names only from the description "
                        "and the palette; free-text ports such as message stay free)")
    g.add_argument("--no-cover", action="store_true",
                   help="let the tree end before every action the description names is in it (default: the top "
                        "control stays open until they are)")
    g.add_argument("--no-draft", action="store_true",
                   help="rank only the decoded trees (default: with --samples > 1 the search also ranks a rule-based "
                        "draft read from the description's words: its actions, values, retries, repeats, if/otherwise, "
                        "until and recovery clauses; it wins a coverage tie, and under a task the simulator judges it like the others)")
    g.add_argument("--rounds", type=int, default=DEFAULT_ROUNDS, metavar="N",
                   help="with --task and --samples > 1: while no candidate passes the simulation, decode another "
                        f"batch with other seeds, up to N batches in all (default {DEFAULT_ROUNDS}; 1: one batch)")
    g.add_argument("--no-verdict-edits", action="store_true",
                   help="with --task: do not edit a failing tree by the simulator's verdict (default: on a wrong "
                        "order the branch that acted too late moves before the one that acted first; when the job "
                        "was done but the tree did not end, the branch that acted only afterwards is removed; "
                        "each edit is simulated again)")
    g.add_argument("--sample-temperature", type=float, default=1.0, metavar="T",
                   help="temperature of the first sampled candidate; the next ones get 1.25 T, 1.5 T, ... (default 1.0)")
    g.add_argument("--max-new-tokens", type=int, default=768)
    g.add_argument("--max-depth", type=int, default=MAX_DEPTH, help=f"grammar: node levels under <BehaviorTree> (default {MAX_DEPTH})")
    g.add_argument("--max-children", type=int, default=MAX_CHILDREN, help=f"grammar: children per control node (default {MAX_CHILDREN})")
    g.add_argument("--temperature", type=float, default=0.0, help="0: greedy (default)")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--device", default="auto", help="cpu, cuda, cuda:N (default: cuda if present)")
    g.add_argument("--dtype", default="auto", help="float32, bfloat16, float16, 8bit (default: fp32 on CPU, bf16 on CUDA)")
    g.add_argument("--quantize", choices=QUANTIZE_CHOICES + ("auto",), default=None,
                   help="CPU weights for decoding: fp (the adapter merged into the weights, same output), "
                        "bf16 (bfloat16 weights and activations: several times faster on CPUs with AVX512-BF16 or AMX) or "
                        "int8 (the decoder's linear layers quantized: about 1.5x faster, but it changes the trees and solved 3 of 19 "
                        "held-out tasks against 8 of 19); env TREEWRIGHT_QUANTIZE")
    g.add_argument("--time-budget", type=positive_seconds, default=None, metavar="S", help="stop after S seconds")
    g.add_argument("-o", "--output", metavar="OUT", help="write the tree here instead of stdout")
    g.add_argument("--json", action="store_true", help="print a JSON record: tree, prompt, timing, tokens, attempts, diagnostics")
    g.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    g.set_defaults(func=run_generate)

    t = sub.add_parser(
        "train", help="fine-tune a LoRA adapter on description/tree pairs",
        description="LoRA fine-tuning with peft. Defaults are the BTGenBot paper's: r=8, alpha=16, dropout 0.05, "
                    "q,k,v,o,gate,up,down projections, lr 3e-4, batch 256 from micro-batches of 4, 5%% validation.",
    )
    t.add_argument("--model", default="embedded", metavar="NAME|PATH")
    t.add_argument("--data", metavar="FILE.jsonl", action="append", default=[],
                   help="training pairs {description, palette?, tree} (repeatable); default: build them")
    t.add_argument("--synthetic", type=int, default=2000, metavar="N", help="when building: N palette-driven pairs")
    t.add_argument("--no-btgenbot", action="store_true", help="when building: leave out the BTGenBot set")
    t.add_argument("--engine", type=int, default=0, metavar="N",
                   help="when building: N examples from the data engine's world idioms (treewright.gen.dataengine), "
                        "each a task variant; with --verify, only those the simulator passes")
    t.add_argument("--verify", action="store_true", help="with --engine: simulate every world example (first seed) and keep those that pass")
    t.add_argument("--engine-weights", metavar="FAMILY=W,...", type=_weights,
                   help="with --engine: the mix of world idioms, e.g. priority=3.5,skip=3 (others keep their default "
                        "weight); families: " + ", ".join(_families()))
    t.add_argument("--compose", type=int, default=0, metavar="N",
                   help="with --engine: N composed jobs more: idioms nested as robot tasks nest them (a list of stops "
                        "with an action, a conditional action or a guard at each; retry then give up; if/otherwise with "
                        "the description's label; until; repeat N; first and last steps; recovery on failure), on "
                        "random palettes")
    t.add_argument("--repairs", type=int, default=0, metavar="N",
                   help="with --engine: N repair pairs more: a world example's tree with two children swapped or "
                        "one dropped, the simulator's verdict on it (as the repair loop words it) and the right tree")
    t.add_argument("--engine-seed", type=int, metavar="S", help="with --engine: the data's seed (default: --seed)")
    t.add_argument("--phrasing", type=int, choices=(1, 2), default=1,
                   help="with --engine: 1 the first engine's descriptions, 2 adds paper-style 'tasked to' openings")
    t.add_argument("--init-adapter", metavar="DIR",
                   help="start a new run from this adapter's weights (e.g. models/embedded-adapter) instead of a fresh LoRA")
    t.add_argument("--out", required=True, metavar="DIR", help="run folder: checkpoints, best/, log, record")
    t.add_argument("--resume", action="store_true", help="continue from the newest checkpoint in --out")
    t.add_argument("--r", type=int, default=8)
    t.add_argument("--alpha", type=int, default=16)
    t.add_argument("--dropout", type=float, default=0.05)
    t.add_argument("--targets", default="q_proj,k_proj,v_proj,o_proj,gate_proj,up_proj,down_proj")
    t.add_argument("--lr", type=float, default=3e-4)
    t.add_argument("--batch-size", type=int, default=256, help="effective batch (default 256, the paper's)")
    t.add_argument("--micro-batch", type=int, default=4)
    t.add_argument("--epochs", type=float, default=3.0)
    t.add_argument("--max-steps", type=int, default=None)
    t.add_argument("--max-len", type=int, default=512, help="drop examples longer than this many tokens")
    t.add_argument("--val-fraction", type=float, default=0.05)
    t.add_argument("--save-every", type=float, default=300.0, metavar="S", help="checkpoint every S seconds")
    t.add_argument("--time-budget", type=positive_seconds, default=None, metavar="S", help="stop (with a checkpoint) after S seconds")
    t.add_argument("--threads", type=int, default=None, help="torch CPU threads")
    t.add_argument("--device", default="auto")
    t.add_argument("--dtype", default="auto")
    t.add_argument("--seed", type=int, default=42)
    t.add_argument("--note", default="", help="free text stored in the run record (e.g. why the batch differs)")
    t.add_argument("--ship", metavar="DIR", help="after training, copy the best adapter (fp16) with record.json and loss_curve.png to DIR")
    t.add_argument("--ship-only", action="store_true", help="with --ship: no training, export the best adapter of --out")
    t.set_defaults(func=run_train)


def _progress(quiet: bool):
    if quiet:
        return None

    def p(msg, frac=None):
        print(f"[treewright] {msg}", file=sys.stderr, flush=True)

    return p


def run_generate(args) -> int:
    try:
        req = api.request_from_args(args)
    except (api.GenerationError, OSError) as e:
        raise UsageError(str(e)) from e
    cancel = threading.Event()
    try:
        res = api.generate(req, progress=_progress(args.quiet), cancel=cancel)
    except api.GenerationError as e:
        raise UsageError(str(e)) from e
    if args.output:
        try:
            write_text(args.output, res.text + ("\n" if not res.text.endswith("\n") else ""))
        except OSError as e:
            raise UsageError(f"cannot write {args.output}: {e.strerror or e}") from e
    if args.json:
        print(json.dumps(res.to_dict(), indent=2))
    elif not args.output:
        print(res.text)
    return 0 if res.ok else 1


def run_train(args) -> int:
    # the training data's readers and the trainer load for `train` only, not for every command
    from ..gen import data as D
    from ..gen.train import TrainConfig, ship_adapter, train, write_record

    out = Path(args.out)
    if args.ship_only:
        if not args.ship:
            raise UsageError("--ship-only needs --ship DIR")
        try:
            rec = ship_adapter(out, Path(args.ship))
        except FileNotFoundError as e:
            raise UsageError(str(e)) from e
        print(json.dumps({"shipped": args.ship, "best": rec["best"], "steps_done": rec["steps_done"]}, indent=2))
        return 0
    out.mkdir(parents=True, exist_ok=True)
    data_file = out / "data.jsonl"
    stats = {}
    if args.data:
        exs = []
        for f in args.data:
            try:
                exs += D.read_jsonl(Path(f))
            except (OSError, ValueError) as e:
                raise UsageError(str(e)) from e
        guard = D.LeakGuard()
        n0 = len(exs)
        exs = [e for e in exs if not guard.leaks(e)]
        stats = {"files": args.data, "removed_as_eval_leak": n0 - len(exs), "total": len(exs)}
        D.write_jsonl(exs, data_file)
    elif args.resume and data_file.is_file():
        exs = D.read_jsonl(data_file)
        stats = json.loads((out / "data_stats.json").read_text()) if (out / "data_stats.json").is_file() else {}
    elif args.engine:
        dseed = args.seed if args.engine_seed is None else args.engine_seed
        exs, stats = DE.build(args.engine, args.synthetic, seed=dseed, simulate=args.verify,
                              progress=_progress(False), weights=args.engine_weights, phrasing=args.phrasing,
                              repairs=args.repairs, compose=args.compose)
        stats["engine_build"] = {"n_world": args.engine, "n_palette": args.synthetic, "seed": dseed,
                                 "weights": args.engine_weights, "phrasing": args.phrasing, "repairs": args.repairs,
                                 "compose": args.compose}
        D.write_jsonl(exs, data_file)
    else:
        exs, stats = D.build_dataset(args.synthetic, seed=args.seed, btgenbot=not args.no_btgenbot)
        D.write_jsonl(exs, data_file)
    stats["sha256"] = D.data_hash(exs)
    write_text(out / "data_stats.json", json.dumps(stats, indent=2))
    print(f"[treewright] {len(exs)} examples, data sha256 {stats['sha256'][:16]}...", file=sys.stderr)
    try:
        # training needs the full-precision layers (fp32 on CPU): the bf16 load is for decoding (packed, merged)
        lm = get_model(args.model, adapter="none", device=args.device, dtype=args.dtype, progress=_progress(False),
                       quantize="fp")
    except ModelError as e:
        raise UsageError(str(e)) from e
    cfg = TrainConfig(
        r=args.r, alpha=args.alpha, dropout=args.dropout, target_modules=tuple(args.targets.split(",")),
        lr=args.lr, batch_size=args.batch_size, micro_batch=args.micro_batch, epochs=args.epochs,
        max_steps=args.max_steps, val_fraction=args.val_fraction, max_len=args.max_len, save_every_s=args.save_every,
        time_budget_s=args.time_budget, seed=args.seed, threads=args.threads, device=lm.device,
    )
    extra = {"model": args.model, "data_sha256": stats["sha256"], "data_stats": stats, "note": args.note}
    if args.init_adapter and not Path(args.init_adapter, "adapter_config.json").is_file():
        raise UsageError(f"--init-adapter {args.init_adapter}: no adapter_config.json there")
    extra["init_adapter"] = args.init_adapter
    res = train(exs, lm, out, cfg, resume=args.resume, extra_record=extra, init_adapter=args.init_adapter)
    write_record(out)
    if args.ship:
        ship_adapter(out, Path(args.ship))
        res["shipped"] = args.ship
    print(json.dumps(res, indent=2))
    return 0


def _families() -> list[str]:
    return list(DE.WORLD_FAMILIES)


def _weights(text: str) -> dict:
    """argparse type for --engine-weights: "priority=3.5,skip=3" -> {"priority": 3.5, "skip": 3.0}."""
    out, known = {}, set(_families())
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, eq, val = part.partition("=")
        if not eq or name.strip() not in known:
            raise argparse.ArgumentTypeError(f"{part!r}: write FAMILY=WEIGHT with a family from {', '.join(sorted(known))}")
        try:
            w = float(val)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{part!r}: the weight must be a number") from None
        if not (w >= 0 and w < float("inf")):
            raise argparse.ArgumentTypeError(f"{part!r}: the weight must be a finite number >= 0")
        out[name.strip()] = w
    return out
