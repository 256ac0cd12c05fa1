"""Benchmark: the search's batch of 8 with and without the mix adapter (gen/rowadapter.py), same process.

The default search decodes 8 candidates as one batch; with the embedded model's mix adapter the last 4
rows decode with it (hooks on every LoRA layer add the two adapters' low-rank difference on those rows).
This prints, for the same prompt and token count, the wall time per token step of 8 rows without the mix,
8 rows with it, and one row (the ``--samples 1`` path, which never sees the mix), run back to back three
times, with the median of the paired ratios; and the memory the mix adds (its float32 factors).

Run: .venv/bin/python test/bench/bench_mix.py [--tokens 48] [--json OUT]
A benchmark, not a test: nothing here fails on time.
"""
from __future__ import annotations

import argparse
import json
import sys
import time


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tokens", type=int, default=48)
    ap.add_argument("--task", default="t1-navigation")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()

    from treewright.bt.palette import Palette
    from treewright.gen import prompts as P
    from treewright.gen.backend import default_quantize, ensure_embedded_cache, load_model, resolve_model
    from treewright.gen.decode import decode_batch
    from treewright.gen.grammar import build_grammar
    from treewright.gen.grounding import ground
    from treewright.taskdir import task_palette

    ensure_embedded_cache()
    spec = resolve_model("embedded")
    if spec.mix_adapter is None:
        print("the embedded config names no mix adapter: nothing to compare")
        return 1
    lm = load_model(spec, quantize=default_quantize())
    ra = lm.row_adapter
    mix_mb = ra.factor_bytes / 2**20
    pal = Palette.from_files([task_palette(a.task)])
    desc = "The robot visits (1,2) and (3,4)."
    prompt = P.build_prompt(P.PromptParts(desc, pal), lm.prompt_style, lm.tokenizer)
    ebnf = build_grammar(pal, grounding=ground(desc, pal))
    half = [i >= 4 for i in range(8)]

    def step_s(k, mix_rows):
        # the grammar may end rows early: time per token step of the longest row, every row forced to the same
        # length by cover=None and a fixed budget
        t0 = time.perf_counter()
        cs, _ = decode_batch(lm, prompt, k=k, ebnf=ebnf, max_new_tokens=a.tokens, temperature=1.0, seed=0,
                             mix_rows=mix_rows, sample_length_factor=None)
        dt = time.perf_counter() - t0
        return dt / max(1, max(c.new_tokens for c in cs)), sum(c.new_tokens for c in cs)

    step_s(8, half)  # warm up both paths
    step_s(8, None)
    runs = []
    for _ in range(3):
        s8, n8 = step_s(8, None)
        s8m, n8m = step_s(8, half)
        s1, n1 = step_s(1, None)
        runs.append({"k8_step_s": s8, "k8_mix_step_s": s8m, "k1_step_s": s1, "mix_vs_plain_k8": s8m / s8,
                     "k8_mix_vs_k1": s8m / s1, "tokens": [n8, n8m, n1]})
    med = lambda key: sorted(r[key] for r in runs)[1]  # noqa: E731
    out = {"decode_weights": lm.dtype, "mix_factors_mb": mix_mb, "mix_layers": ra.layers, "runs": runs,
           "mix_vs_plain_k8": med("mix_vs_plain_k8"), "k8_mix_vs_k1": med("k8_mix_vs_k1"),
           "k8_vs_k1": sorted(r["k8_step_s"] / r["k1_step_s"] for r in runs)[1]}
    print(f"weights {lm.dtype}; mix adapter: {ra.layers} layers, {mix_mb:.1f} MB of float32 factors")
    for i, r in enumerate(runs):
        print(f"pair {i + 1}: a step of 8 rows {r['k8_step_s'] * 1e3:.1f} ms, with the mix {r['k8_mix_step_s'] * 1e3:.1f} ms, "
              f"1 row {r['k1_step_s'] * 1e3:.1f} ms")
    print(f"median of the pairs: 8 rows with the mix cost {out['mix_vs_plain_k8']:.2f}x 8 rows without it; "
          f"{out['k8_mix_vs_k1']:.2f}x one row (without the mix 8 rows cost {out['k8_vs_k1']:.2f}x one row)")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
