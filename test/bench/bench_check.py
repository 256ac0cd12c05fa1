"""Benchmark: checking a 100-node tree and a 100,000-node file, against a bare lxml parse of the same bytes.

Run: .venv/bin/python test/bench/bench_check.py   (prints medians and ratios; targets: 100 nodes < 5 ms,
100,000 nodes <= 5x a bare lxml parse). A benchmark, not a test: nothing here fails on time.
"""
from __future__ import annotations

import random
import statistics
import sys
import time

from lxml import etree

from treewright.bt.palette import NodeModel, Palette, PortModel
from treewright.check import check_text

PALETTE = Palette("4", [
    NodeModel("MoveTo", "Action", {"x": PortModel("x", "input", "double"), "y": PortModel("y", "input", "double")}),
    NodeModel("IsBatteryOk", "Condition", {}),
    NodeModel("Pick", "Action", {"item": PortModel("item", "input", "std::string"), "grasp": PortModel("grasp", "output", "std::string")}),
])


def make_tree(n_nodes: int, seed: int = 1, trees: int = 1) -> str:
    rnd = random.Random(seed)
    out = ['<root BTCPP_format="4" main_tree_to_execute="T0">']
    per = n_nodes // trees
    for t in range(trees):
        out.append(f'  <BehaviorTree ID="T{t}">')
        count = 0
        depth = 2

        def node(d):
            nonlocal count
            count += 1
            if count >= per or d > 8 or (d > 1 and rnd.random() < 0.45):
                leaf = rnd.randrange(3)
                return (f'<MoveTo x="{rnd.randint(0, 9)}" y="{rnd.randint(0, 9)}"/>', '<IsBatteryOk/>', '<Pick item="cube" grasp="{g}"/>')[leaf]
            kind = rnd.choice(["Sequence", "Fallback", "ReactiveSequence", "RetryUntilSuccessful"])
            if kind == "RetryUntilSuccessful":
                return f'<RetryUntilSuccessful num_attempts="3">{node(d + 1)}</RetryUntilSuccessful>'
            kids = []
            for _ in range(rnd.randint(2, 4)):
                if count >= per:
                    break
                kids.append("\n" + "  " * (d + depth) + node(d + 1))
            return f"<{kind}>{''.join(kids)}\n{'  ' * (d + depth - 1)}</{kind}>"

        body = [node(1)]
        while count < per:
            body.append(node(2))
        out.append("    <Sequence>\n      " + "\n      ".join(body) + "\n    </Sequence>")
        out.append("  </BehaviorTree>")
    out.append("</root>\n")
    return "\n".join(out)


def median_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


def interleaved(baseline, subject, repeat: int) -> tuple[float, float, float]:
    """Alternate baseline and subject runs; CPU time of this process (time.process_time), so other load on
    the machine counts less; medians and the median of the paired ratios."""
    b, s, r = [], [], []
    for _ in range(repeat):
        t0 = time.process_time()
        baseline()
        t1 = time.process_time()
        subject()
        t2 = time.process_time()
        b.append(t1 - t0)
        s.append(t2 - t1)
        r.append((t2 - t1) / (t1 - t0))
    return statistics.median(b), statistics.median(s), statistics.median(r)


def main() -> None:
    small = make_tree(100)
    big = make_tree(100_000, trees=50)
    n_small = small.count("<") - small.count("</") - 1
    n_big = big.count("<") - big.count("</") - 1
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False)
    for label, text, repeat in (("100-node tree", small, 300), ("100,000-node file", big, 9)):
        data = text.encode()
        bare, ours, ratio = interleaved(lambda: etree.fromstring(data, parser), lambda: check_text(text, PALETTE), repeat)
        _doc, diags = check_text(text, PALETTE)
        nodes = n_small if text is small else n_big
        print(f"{label}: {nodes} elements, {len(data) / 1e6:.2f} MB, {len(diags)} findings | "
              f"check median {ours * 1e3:.2f} ms | bare lxml parse {bare * 1e3:.2f} ms | ratio {ratio:.1f}x (median of paired runs)")
    # a big file with problems: every range computed
    noisy = big.replace("<IsBatteryOk/>", "<IsBateryOk/>")
    nd = noisy.encode()
    bare, ours, ratio = interleaved(lambda: etree.fromstring(nd, parser), lambda: check_text(noisy, PALETTE), 5)
    _doc, diags = check_text(noisy, PALETTE)
    print(f"100,000-node file with {len(diags)} findings (ranges and fixes for all): check median {ours * 1e3:.0f} ms | ratio {ratio:.1f}x")
    from treewright.fix import fix_all

    times = []
    for _ in range(3):
        t0 = time.process_time()
        result = fix_all(noisy, PALETTE)
        times.append(time.process_time() - t0)
    print(f"fix-all of that file: {len(result.applied)} fixes in {result.rounds} rounds (each re-checks), "
          f"median {statistics.median(times) * 1e3:.0f} ms | {statistics.median(times) / bare:.1f}x a bare lxml parse")
    # other shapes of a big file, so the figure is not one file's luck
    for label, text, palette in other_shapes(big):
        data = text.encode()
        bare, ours, ratio = interleaved(lambda: etree.fromstring(data, parser), lambda: check_text(text, palette), 7)
        _doc, diags = check_text(text, palette)
        nodes = text.count("<") - text.count("</") - text.count("<!") - 1
        print(f"{label}: {nodes} elements, {len(data) / 1e6:.2f} MB, {len(diags)} findings | "
              f"check median {ours * 1e3:.0f} ms | bare lxml parse {bare * 1e3:.0f} ms | ratio {ratio:.1f}x")
    # shapes that were quadratic once: each must stay near linear
    for label, text in hard_shapes():
        times = []
        for _ in range(3):
            t0 = time.process_time()
            _doc, diags = check_text(text)
            times.append(time.process_time() - t0)
        print(f"{label}: {len(text) / 1e6:.2f} MB, {len(diags)} findings | check median {statistics.median(times) * 1e3:.0f} ms")
    # fix-all when a round's fixes raise the error count (fixes near the new errors are set aside)
    body = ('<moveTo x="1" y="2"/>' + '<moveTo z="1" w="2" v="3"/>') * 2000
    text = f'<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Sequence>{body}</Sequence></BehaviorTree></root>'
    t0 = time.process_time()
    result = fix_all(text, PALETTE)
    print(f"fix-all of 2,000 good and 2,000 error-raising renames: {len(result.applied)} applied in {result.rounds} rounds, "
          f"{result.errors} errors left, {(time.process_time() - t0) * 1e3:.0f} ms")
    print(f"python {sys.version.split()[0]}, lxml {etree.__version__}")


def hard_shapes():
    leaves = "\n".join("<AlwaysSuccess/>" for _ in range(100_000))
    yield ("200 nested one-child Fallbacks around 100,000 leaves (each end tag far away)",
           '<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M">' + "<Fallback>" * 200
           + "<Sequence>" + leaves + "</Sequence>" + "</Fallback>" * 200 + "</BehaviorTree></root>")
    attrs = " ".join(f'a{k}="{k}"' for k in range(1_000))
    yield ("one node with 1,000 undeclared attributes (the most whose ports are checked)",
           f'<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><AlwaysSuccess {attrs}/></BehaviorTree></root>')
    chain = "".join(f'<BehaviorTree ID="T{k}"><SubTree ID="T{k + 1}"/></BehaviorTree>' for k in range(20_000))
    yield ("a cycle of 20,001 trees calling each other by SubTree",
           '<root BTCPP_format="4" main_tree_to_execute="T0">' + chain + '<BehaviorTree ID="T20000"><SubTree ID="T0"/></BehaviorTree></root>')


def other_shapes(big: str):
    """The big file in the explicit form Groot writes, the big file with a comment in every Sequence,
    and a real Nav2 tree repeated to 100,000 nodes, checked with Nav2's own palette (test/data/nav2)."""
    import re
    from pathlib import Path

    explicit = re.sub(r"<(MoveTo|Pick|IsBatteryOk)\b",
                      lambda m: f'<{"Condition" if m.group(1) == "IsBatteryOk" else "Action"} ID="{m.group(1)}"', big)
    yield "100,000-node file, explicit form (<Action ID=...>)", explicit, PALETTE
    yield "100,000-node file, a comment in every Sequence", big.replace("<Sequence>", "<Sequence> <!-- step -->"), PALETTE
    nav2 = Path(__file__).resolve().parents[2] / "test" / "data" / "nav2"
    source = nav2 / "navigate_to_pose_w_replanning_and_recovery.xml"
    if source.exists():
        text = source.read_text()
        body = re.search(r"<BehaviorTree ID=\"([^\"]+)\">.*?</BehaviorTree>", text, re.S)
        per = body.group(0).count("<") - body.group(0).count("</") - 1
        copies = [body.group(0).replace(f'ID="{body.group(1)}"', f'ID="T{k}"', 1) for k in range(100_000 // per)]
        doc = '<root BTCPP_format="4" main_tree_to_execute="T0">\n' + "\n".join(copies) + "\n</root>\n"
        yield f"Nav2's {source.name} x{len(copies)}, Nav2 palette", doc, Palette.from_files([nav2 / "nav2_tree_nodes.xml"])
    else:
        print(f"(Nav2 shape skipped: {source} not found)")


if __name__ == "__main__":
    main()
