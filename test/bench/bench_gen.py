"""Benchmark: the embedded default (Gemma 3 270M + the shipped adapter) on CPU, against plain transformers + peft.

Prints, in one process: load time (cache already built), grammar compile time,
tokens/s of greedy decoding without and with the palette grammar (same prompt,
same number of tokens, and their ratio), the time to a complete checked tree for
task t1 through generate() (one-shot, constrained, repair loop), and peak RSS.
llama.cpp on the same GGUF is compared only where llama-cpp-python is installed
(it is not in this project's requirements: it builds from source for 14 min and
crashes in the AMX path on these VMs).

Run: .venv/bin/python test/bench/bench_gen.py [--tokens 64] [--threads N] [--json OUT]
A benchmark, not a test: nothing here fails on time.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import os
import resource
import subprocess
import sys
import time


def rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tokens", type=int, default=64)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--task", default="t1-navigation")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    import torch

    if a.threads:
        torch.set_num_threads(a.threads)
    from transformers import LogitsProcessorList

    from treewright.bt.palette import Palette
    from treewright.gen import prompts as P
    from treewright.gen.api import GenerationRequest, generate
    from treewright.gen.decode import stop_token_ids, vocab_size as _vocab_size
    from treewright.gen.backend import ensure_embedded_cache, load_model, resolve_model
    from treewright.gen.grammar import GRAMMARS, build_grammar
    from treewright.taskdir import task_palette

    out = {"threads": torch.get_num_threads()}
    t = time.perf_counter()
    ensure_embedded_cache()
    # the baseline: plain transformers + peft (the adapter's own unmerged layers), fp32, as the issue measures it
    lm = load_model(resolve_model("embedded"), quantize="fp", merge=False)
    out["load_s"] = time.perf_counter() - t
    tok, model = lm.tokenizer, lm.model
    pal = Palette.from_files([task_palette(a.task)])
    prompt = P.build_prompt(P.PromptParts("The robot visits (1,2) and (3,4).", pal), lm.prompt_style, tok)
    ids = torch.tensor([P.encode_prompt(tok, prompt)])
    stops = stop_token_ids(tok, lm.prompt_style)
    ebnf = build_grammar(pal)
    t = time.perf_counter()
    GRAMMARS.compiled(tok, _vocab_size(model), stops, ebnf)
    out["grammar_compile_s"] = time.perf_counter() - t

    def run(constrained: bool) -> tuple[float, int]:
        procs = LogitsProcessorList()
        if constrained:
            procs.append(GRAMMARS.logits_processor(tok, _vocab_size(model), stops, ebnf))
        kw = {} if constrained else {"min_new_tokens": a.tokens}
        t0 = time.perf_counter()
        with torch.no_grad():
            g = model.generate(ids, attention_mask=torch.ones_like(ids), max_new_tokens=a.tokens, do_sample=False,
                               logits_processor=procs, eos_token_id=stops, pad_token_id=tok.pad_token_id,
                               temperature=None, top_p=None, top_k=None, **kw)
        dt = time.perf_counter() - t0
        return dt, g.shape[1] - ids.shape[1]

    run(False)  # warm up
    res = {}
    for name, c in (("unconstrained", False), ("grammar", True), ("unconstrained_again", False)):
        dt, n = run(c)
        res[name] = {"tokens": n, "s": dt, "tokens_per_s": n / dt}
    out["decode"] = res
    base = (res["unconstrained"]["tokens_per_s"] + res["unconstrained_again"]["tokens_per_s"]) / 2
    out["grammar_speed_ratio"] = res["grammar"]["tokens_per_s"] / base

    # the generator's own decoder (gen/decode.py): grounded grammar, head over the allowed tokens only,
    # one row and a batch of 4 (row 0 greedy), against the full head in the same process
    from treewright.gen.decode import decode_batch
    from treewright.gen.grounding import ground

    desc = "The robot visits (1,2) and (3,4)."
    gebnf = build_grammar(pal, grounding=ground(desc, pal))
    dec = {}
    decode_batch(lm, prompt, k=1, ebnf=gebnf, max_new_tokens=4, temperature=0, seed=0)  # compile
    for name, k, pruned in (("decode_full_head_k1", 1, False), ("decode_pruned_head_k1", 1, True),
                            ("decode_pruned_head_k4", 4, True)):
        t0 = time.perf_counter()
        cs, _ = decode_batch(lm, prompt, k=k, ebnf=gebnf, max_new_tokens=a.tokens, temperature=1.0, seed=0,
                             pruned_head=pruned)
        dt = time.perf_counter() - t0
        n = sum(c.new_tokens for c in cs)
        dec[name] = {"tokens": n, "rows": k, "s": dt, "tokens_per_s": n / dt}
    out["decode_batch"] = dec

    # the decoding levers of issue 16, each against plain transformers + peft greedy (above), same prompt:
    # the adapter merged into the weights (same tokens), int8 decoder weights (approximate), on the
    # threads the policy picks; then the default path with CPU burners on every core (load)
    from treewright.gen.backend import default_quantize

    fast = {"fp (merged)": load_model(lm.spec, quantize="fp"), "bf16 (merged)": load_model(lm.spec, quantize="bf16"),
            "int8 (merged)": load_model(lm.spec, quantize="int8")}
    os.environ["TREEWRIGHT_PACKED_LINEAR"] = "0"  # the default without its prepacked linear layers (gen/packed.py)
    try:
        unpacked = {"bf16 (merged, plain linears)": load_model(lm.spec, quantize="bf16")}
    finally:
        del os.environ["TREEWRIGHT_PACKED_LINEAR"]
    default_name = f"{default_quantize()} (merged)"
    out["default"] = default_name
    unmerged = lm
    lev = {}
    texts = {}
    for name, l in [("peft unmerged", unmerged), *fast.items(), *unpacked.items()]:
        decode_batch(l, prompt, k=1, ebnf=gebnf, max_new_tokens=4, temperature=0, seed=0)
        for k in (1, 4):
            t0 = time.perf_counter()
            cs, _ = decode_batch(l, prompt, k=k, ebnf=gebnf, max_new_tokens=a.tokens, temperature=0 if k == 1 else 1.0,
                                 seed=0)
            dt = time.perf_counter() - t0
            n = sum(c.new_tokens for c in cs)
            lev[f"{name} k{k}"] = {"tokens": n, "rows": k, "s": dt, "tokens_per_s": n / dt, "vs_plain": n / dt / base}
            if k == 1:
                texts[name] = cs[0].text
    out["levers"] = lev
    d1, d4 = lev[f"{default_name} k1"], lev[f"{default_name} k4"]
    out["default_vs_plain"] = d1["vs_plain"]
    # the headline ratios again as pairs run back to back (baseline, default one row, default 4 rows; 3
    # times), the median of each pair's ratio: on a shared VM the machine's speed drifts by 2x within minutes,
    # which the single figures above (minutes apart) do not cancel
    dflt = fast[default_name]
    pairs = []
    for _ in range(3):
        tb, nb = run(False)
        t0 = time.perf_counter()
        (c1,), _ = decode_batch(dflt, prompt, k=1, ebnf=gebnf, max_new_tokens=a.tokens, temperature=0, seed=0)
        t1 = time.perf_counter() - t0
        t0 = time.perf_counter()
        c4, _ = decode_batch(dflt, prompt, k=4, ebnf=gebnf, max_new_tokens=a.tokens, temperature=1.0, seed=0)
        t4 = time.perf_counter() - t0
        n4 = sum(c.new_tokens for c in c4)
        pairs.append({"plain_tokens_per_s": nb / tb, "default_tokens_per_s": c1.new_tokens / t1,
                      "vs_plain": (c1.new_tokens / t1) / (nb / tb),
                      "k4_cost_vs_k1": (t4 / max(1, n4 / 4)) / (t1 / max(1, c1.new_tokens))})
    out["paired"] = pairs
    out["paired_default_vs_plain"] = sorted(p["vs_plain"] for p in pairs)[1]
    out["paired_k4_cost_vs_k1"] = sorted(p["k4_cost_vs_k1"] for p in pairs)[1]
    # K samples of one prompt against one: wall time per sample row of the same length
    out["k4_cost_vs_k1"] = (d4["s"] / max(1, d4["tokens"] / 4)) / (d1["s"] / max(1, d1["tokens"]))
    out["same_tokens_as_unmerged"] = {n: texts[n] == texts["peft unmerged"] for n in [*fast, *unpacked]}

    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(os.cpu_count() or 1)]
    try:
        time.sleep(2.0)
        loaded = {}
        for name, l in fast.items():
            t0 = time.perf_counter()
            cs, _ = decode_batch(l, prompt, k=1, ebnf=gebnf, max_new_tokens=a.tokens, temperature=0, seed=0)
            dt = time.perf_counter() - t0
            loaded[name] = {"tokens": cs[0].new_tokens, "s": dt, "tokens_per_s": cs[0].new_tokens / dt,
                            "vs_quiet": cs[0].new_tokens / dt / lev[f"{name} k1"]["tokens_per_s"]}
    finally:
        for b in burners:
            b.kill()
    out["under_load"] = loaded
    # the case: one other CPU-bound process (the run above puts one on every core)
    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"])]
    try:
        time.sleep(2.0)
        rs = []
        for _ in range(3):
            t0 = time.perf_counter()
            cs, _ = decode_batch(fast[default_name], prompt, k=1, ebnf=gebnf, max_new_tokens=a.tokens, temperature=0, seed=0)
            rs.append(cs[0].new_tokens / (time.perf_counter() - t0))
    finally:
        for b in burners:
            b.kill()
    one = sorted(rs)[1]
    out["under_one_burner"] = {"tokens_per_s": one, "vs_quiet": one / lev[f"{default_name} k1"]["tokens_per_s"]}
    del unmerged, fast, unpacked

    # a checked t1 tree with the default settings and one sample, the model already loaded (median of 3)
    generate(GenerationRequest(task_id=a.task, samples=1, max_new_tokens=4))  # load the default model
    runs = []
    for _ in range(3):
        t = time.perf_counter()
        r = generate(GenerationRequest(task_id=a.task, samples=1))
        runs.append(time.perf_counter() - t)
    runs.sort()
    out["t1_complete_tree"] = {"s": runs[1], "runs_s": runs, "ok": r.ok, "attempts": len(r.attempts),
                               "generated_tokens": r.tokens["generated"], "prompt_tokens": r.tokens["prompt"]}
    out["peak_rss_mb"] = rss_mb()
    # peak RSS of a process that does only what the editor's worker does: load the default, write t1's tree
    # (VmHWM of /proc/self/status: getrusage's ru_maxrss survives fork and exec, so a child of this 7 GB
    # process would report 7 GB whatever it did itself)
    code = ("import re; from treewright.gen.api import GenerationRequest, generate; "
            f"generate(GenerationRequest(task_id={a.task!r}, samples=1)); "
            "print(int(re.search(r'VmHWM:\\s*(\\d+)', open('/proc/self/status').read()).group(1)) / 1024)")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    out["default_process_peak_rss_mb"] = float(p.stdout.split()[-1]) if p.returncode == 0 and p.stdout.split() else None
    out["llama_cpp"] = ("installed: not compared yet" if importlib.util.find_spec("llama_cpp")
                        else "llama-cpp-python not installed: no comparison")

    print(f"threads {out['threads']}, load (cached) {out['load_s']:.1f} s, grammar compile {out['grammar_compile_s']:.2f} s")
    for k, v in res.items():
        print(f"{k:>20}: {v['tokens']} tokens in {v['s']:.2f} s = {v['tokens_per_s']:.1f} tokens/s")
    print(f"grammar / unconstrained speed: {out['grammar_speed_ratio']:.2f}x")
    for k, v in out["decode_batch"].items():
        print(f"{k:>22}: {v['tokens']} tokens ({v['rows']} rows) in {v['s']:.2f} s = {v['tokens_per_s']:.1f} tokens/s "
              f"({v['tokens_per_s'] / base:.2f}x plain greedy)")
    for k, v in out["levers"].items():
        print(f"{k:>22}: {v['tokens']} tokens ({v['rows']} rows) in {v['s']:.2f} s = {v['tokens_per_s']:.1f} tokens/s "
              f"({v['vs_plain']:.2f}x plain greedy)")
    print(f"default ({out['default']}): {out['default_vs_plain']:.2f}x plain transformers + peft greedy without a grammar; "
          f"4 samples in one batch cost {out['k4_cost_vs_k1']:.2f}x one sample")
    print(f"paired, back to back (median of 3): default {out['paired_default_vs_plain']:.2f}x plain greedy; 4 samples cost "
          f"{out['paired_k4_cost_vs_k1']:.2f}x one (" + "; ".join(f"{p['plain_tokens_per_s']:.1f} vs {p['default_tokens_per_s']:.1f} tokens/s, "
                                                        f"K=4 {p['k4_cost_vs_k1']:.2f}x" for p in out["paired"]) + ")")
    print("same greedy tokens as peft unmerged: " + ", ".join(f"{k} {v}" for k, v in out["same_tokens_as_unmerged"].items()))
    for k, v in out["under_load"].items():
        print(f"{k:>22} with {os.cpu_count()} CPU burners: {v['tokens_per_s']:.1f} tokens/s ({v['vs_quiet']:.2f}x its quiet figure)")
    u = out["under_one_burner"]
    print(f"{default_name:>22} with 1 CPU burner: {u['tokens_per_s']:.1f} tokens/s ({u['vs_quiet']:.2f}x its quiet figure)")
    c = out["t1_complete_tree"]
    print(f"t1 complete checked tree (--samples 1, model loaded, median of 3): {c['s']:.1f} s, ok={c['ok']}, attempts={c['attempts']}, "
          f"{c['generated_tokens']} generated + {c['prompt_tokens']} prompt tokens")
    rss = out["default_process_peak_rss_mb"]
    print(f"peak RSS of this bench process (4 models) {out['peak_rss_mb']:.0f} MB; of a process that loads the default and "
          f"writes the t1 tree: {rss:.0f} MB; {out['llama_cpp']}" if rss else f"peak RSS {out['peak_rss_mb']:.0f} MB; {out['llama_cpp']}")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
