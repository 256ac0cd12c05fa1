"""Benchmark: what the rule-based draft (gen/draft.py) adds to a search, same process.

The search ranks the draft beside its 8 decoded trees, and every candidate is checked by the validator. This
times, over the held-out open sets' descriptions and palettes (docs/eval/open/cases*.json), the draft itself
and the ranker's coverage of the draft's tree (gen/rank.coverage, a cost every candidate pays; the validator's
check is cached per text, so it is no fair baseline), and prints the median and the largest of each and
their paired ratio. Decoding one tree takes seconds; these are milliseconds.

Run: .venv/bin/python test/bench/bench_draft.py [--repeat 5] [--json OUT]
A benchmark, not a test: nothing here fails on time.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()

    from treewright.bt import palette as BP
    from treewright.bt.palette import Palette
    from treewright.gen.rank import coverage
    from treewright.gen.draft import draft

    cases = []
    for f in sorted((ROOT / "docs" / "eval" / "open").glob("cases*.json")):
        for c in json.loads(f.read_text(encoding="utf-8"))["cases"]:
            pal = Palette("4").with_models(list(BP.resolve([str(f.parent / c["palette"])])[0].user.values()))
            cases.append((c["description"], pal))
    t_draft, t_cov, ratios = [], [], []
    for desc, pal in cases:
        best_d = best_c = float("inf")
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            x = draft(desc, pal)
            t1 = time.perf_counter()
            if x is not None:
                coverage(desc, pal, x)
            t2 = time.perf_counter()
            best_d, best_c = min(best_d, t1 - t0), min(best_c, t2 - t1)
        t_draft.append(best_d * 1000)
        t_cov.append(best_c * 1000)
        ratios.append(best_d / best_c if best_c > 0 else float("nan"))
    out = {
        "cases": len(cases),
        "draft_ms": {"median": round(statistics.median(t_draft), 2), "max": round(max(t_draft), 2)},
        "coverage_ms": {"median": round(statistics.median(t_cov), 2), "max": round(max(t_cov), 2)},
        "draft_over_coverage": {"median": round(statistics.median(ratios), 2), "max": round(max(ratios), 2)},
    }
    print(f"{out['cases']} descriptions: draft median {out['draft_ms']['median']} ms (max {out['draft_ms']['max']}), "
          f"coverage of it median {out['coverage_ms']['median']} ms (max {out['coverage_ms']['max']}); "
          f"draft / coverage median {out['draft_over_coverage']['median']}x")
    # the largest input the draft takes (draft.MAX_CHARS characters on a MAX_NODES-node palette): its worst case
    from treewright.gen.draft import MAX_CHARS, MAX_NODES
    nodes = "".join(f'<Action ID="DoTask{i}Step"><input_port name="p{i}" type="std::string"/></Action>'
                    for i in range(MAX_NODES - 4))
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "big.xml"
        f.write_text('<root BTCPP_format="4"><TreeNodesModel>' + nodes + '<Action ID="MoveToTree"><input_port '
                     'name="tree" type="int"/></Action><Action ID="SprayTree"><input_port name="ml" type="double"/>'
                     '</Action><Condition ID="BinIsFull"/><Action ID="PickFruit"/></TreeNodesModel></root>')
        big = Palette("4").with_models(list(BP.resolve([str(f)])[0].user.values()))
    text = ('Visit trees 4, 9 and 12. At each tree, drive there, pick fruit until the bin is full, and spray 5 ml; '
            'if the bin is full, do task 7 step with "x". ' * 60)[:MAX_CHARS]
    t0 = time.perf_counter()
    draft(text, big)
    out["largest_s"] = round(time.perf_counter() - t0, 2)
    print(f"the largest input ({len(text)} characters, {len(big.user)} nodes): {out['largest_s']} s")
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
