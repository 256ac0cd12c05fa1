"""Benchmark: didChange -> publishDiagnostics latency of `treewright serve --stdio` on a 1,000-node
document, over LSP with a real client (pygls's LanguageClient, stdio), idle and while a long request
(a real simulation, in the server's worker process) runs. Also completion latency on the same file.

Run: .venv/bin/python test/bench/bench_lsp.py [--edits 200] [--nodes 1000]
Prints p50/p95/max and ratios to the idle baseline measured in the same process; target: p95 < 100 ms
in both cases. A benchmark, not a test: nothing here fails on time.
"""
from __future__ import annotations

import argparse
import os
import asyncio
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

from lsprotocol import types as lsp
from pygls.lsp.client import LanguageClient

from treewright.check import check_text

SERVER = [sys.executable, "-m", "treewright", "serve", "--stdio"]


def make_document(n_nodes: int, seed: int = 7) -> str:
    """A realistic tree: controls, decorators, leaves with ports and blackboard keys."""
    rnd = random.Random(seed)
    out = ['<!-- treewright-task: t1-navigation -->', '<root BTCPP_format="4" main_tree_to_execute="Main">',
           '  <BehaviorTree ID="Main">', "    <Sequence>"]
    count = 1
    while count < n_nodes:
        out.append('      <Fallback name="step">')
        out.append('        <ReactiveSequence>')
        for _ in range(3):
            out.append(f'          <MoveTo x="{rnd.randint(0, 5)}" y="{rnd.randint(0, 5)}"/>')
        out.append('          <SetBlackboard output_key="goal" value="1"/>')
        out.append('        </ReactiveSequence>')
        out.append('        <RetryUntilSuccessful num_attempts="3">')
        out.append('          <Script code="done := true"/>')
        out.append('        </RetryUntilSuccessful>')
        out.append('        <Inverter><AlwaysFailure/></Inverter>')
        out.append('      </Fallback>')
        count += 10
    out += ["    </Sequence>", "  </BehaviorTree>", "</root>", ""]
    return "\n".join(out)


FOREVER = """<!-- treewright-task: t1-navigation -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <KeepRunningUntilFailure><MoveTo x="0" y="0"/></KeepRunningUntilFailure>
  </BehaviorTree>
</root>
"""


def pct(xs: list[float], p: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, max(0, int(round(p / 100 * (len(xs) - 1)))))]


class Bench:
    def __init__(self):
        self.client = LanguageClient("treewright-bench", "1")
        self.waiters: dict[tuple[str, int], asyncio.Future] = {}
        self.progress = 0
        self.tokens: list = []

        @self.client.feature(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        def published(params: lsp.PublishDiagnosticsParams):
            fut = self.waiters.pop((params.uri, params.version), None)
            if fut is not None and not fut.done():
                fut.set_result(time.perf_counter())

        @self.client.feature(lsp.WINDOW_WORK_DONE_PROGRESS_CREATE)
        def create(params: lsp.WorkDoneProgressCreateParams):
            self.tokens.append(params.token)
            return None

        @self.client.feature(lsp.PROGRESS)
        def progress(params):
            self.progress += 1

        @self.client.feature(lsp.WORKSPACE_CONFIGURATION)
        def configuration(params):
            return [{"palettes": []} for _ in params.items]

    async def start(self, root: Path, extra: list[str] = ()):
        await self.client.start_io(*SERVER, *extra)
        caps = lsp.ClientCapabilities(
            window=lsp.WindowClientCapabilities(work_done_progress=True),
            workspace=lsp.WorkspaceClientCapabilities(configuration=True))
        await self.client.initialize_async(lsp.InitializeParams(capabilities=caps, root_uri=root.as_uri()))
        self.client.initialized(lsp.InitializedParams())

    def expect(self, uri: str, version: int) -> asyncio.Future:
        fut = asyncio.get_running_loop().create_future()
        self.waiters[(uri, version)] = fut
        return fut

    async def edits(self, uri: str, text: str, version: int, n: int) -> tuple[list[float], int]:
        """n edits (one attribute value changed each time, as typing does), one at a time."""
        lines = text.split("\n")
        targets = [i for i, ln in enumerate(lines) if "<MoveTo x=" in ln]
        rnd = random.Random(3)
        lat = []
        for k in range(n):
            line = rnd.choice(targets)
            col = lines[line].index('x="') + 3
            version += 1
            fut = self.expect(uri, version)
            t0 = time.perf_counter()
            self.client.text_document_did_change(lsp.DidChangeTextDocumentParams(
                lsp.VersionedTextDocumentIdentifier(uri=uri, version=version),
                [lsp.TextDocumentContentChangePartial(
                    range=lsp.Range(lsp.Position(line, col), lsp.Position(line, col + 1)), text=str(k % 6))]))
            t1 = await asyncio.wait_for(fut, 30)
            lat.append((t1 - t0) * 1000)
        return lat, version

    async def completions(self, uri: str, text: str, n: int) -> list[float]:
        lines = text.split("\n")
        line = next(i for i, ln in enumerate(lines) if "<MoveTo x=" in ln)
        col = lines[line].index("<MoveTo") + 1
        lat = []
        for _ in range(n):
            t0 = time.perf_counter()
            res = await self.client.text_document_completion_async(lsp.CompletionParams(
                lsp.TextDocumentIdentifier(uri), lsp.Position(line, col)))
            lat.append((time.perf_counter() - t0) * 1000)
            assert res and res.items
        return lat


def row(label: str, xs: list[float], base: list[float] | None = None) -> str:
    s = f"{label:<48} p50 {statistics.median(xs):7.1f} ms   p95 {pct(xs, 95):7.1f} ms   max {max(xs):7.1f} ms"
    if base:
        s += f"   p95 ratio to idle {pct(xs, 95) / pct(base, 95):4.2f}x"
    return s


async def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--edits", type=int, default=200)
    ap.add_argument("--nodes", type=int, default=1000)
    ap.add_argument("--debounce-ms", type=float, default=None, help="pass to the server (default: its own)")
    a = ap.parse_args()
    text = make_document(a.nodes)
    from treewright.bt.palette import Palette
    from treewright.taskdir import task_palette

    palette = Palette.from_files([task_palette("t1-navigation")])  # what the server loads for the task comment
    _, core = check_text(text, palette)
    t0 = time.perf_counter()
    for _ in range(5):
        check_text(text, palette)
    in_process = (time.perf_counter() - t0) / 5 * 1000
    nodes = text.count("<") - text.count("</") - 4  # less <!--, root, BehaviorTree
    print(f"document: {nodes} nodes, {len(text):,} chars, {len(text.splitlines())} lines; {len(core)} diagnostics")
    print(f"check_text in process (no LSP): {in_process:.1f} ms; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        b = Bench()
        await b.start(root, [] if a.debounce_ms is None else ["--debounce-ms", str(a.debounce_ms)])
        # two documents: valid with its task palette, and the same without it (every MoveTo unknown)
        bad_text = text.split("\n", 1)[1]
        _, bad_core = check_text(bad_text)
        docs = [("valid", (root / "big.xml").as_uri(), text), (f"{len(bad_core)} errors", (root / "bad.xml").as_uri(), bad_text)]
        versions = {}
        for _, uri, t in docs:
            fut = b.expect(uri, 1)
            b.client.text_document_did_open(lsp.DidOpenTextDocumentParams(lsp.TextDocumentItem(uri, "xml", 1, t)))
            await asyncio.wait_for(fut, 30)
            _, versions[uri] = await b.edits(uri, t, 1, 10)  # warm-up
        idle = {}
        for label, uri, t in docs:
            idle[label], versions[uri] = await b.edits(uri, t, versions[uri], a.edits)
        comp_idle = await b.completions(docs[0][1], text, 50)
        # the same while a long request runs: a real simulation in the server's worker process
        long_uri = (root / "forever.xml").as_uri()
        b.client.text_document_did_open(lsp.DidOpenTextDocumentParams(lsp.TextDocumentItem(long_uri, "xml", 1, FOREVER)))
        job = asyncio.ensure_future(b.client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.simulate", arguments=[{"uri": long_uri, "seeds": list(range(1, 41))}])))
        t_wait = time.perf_counter()
        while b.progress < 3 and time.perf_counter() - t_wait < 60:
            await asyncio.sleep(0.05)
        busy = {}
        for label, uri, t in docs:
            busy[label], versions[uri] = await b.edits(uri, t, versions[uri], a.edits)
        comp_busy = await b.completions(docs[0][1], text, 50)
        still_running = not job.done()
        for token in b.tokens:  # the user's cancel button on the progress notification
            b.client.window_work_done_progress_cancel(lsp.WorkDoneProgressCancelParams(token=token))
        try:
            await asyncio.wait_for(job, 20)
        except Exception as e:
            print(f"long request ended: {type(e).__name__}: {str(e)[:80]}")
        print(f"edits per run: {a.edits} (each waits for its publishDiagnostics); long request still running at the end: {still_running}")
        for label, _, _ in docs:
            print(row(f"didChange -> publish, {label}, idle", idle[label]))
            print(row(f"didChange -> publish, {label}, long request", busy[label], idle[label]))
        print(row("completion, idle", comp_idle))
        print(row("completion, long request", comp_busy, comp_idle))
        idle_all = [x for v in idle.values() for x in v]
        busy_all = [x for v in busy.values() for x in v]
        target = all(pct(x, 95) < 100 for x in (*idle.values(), *busy.values()))
        print(f"target p95 < 100 ms in both cases: {'met' if target else 'NOT met'}")
        try:
            await asyncio.wait_for(b.client.shutdown_async(None), 10)
            b.client.exit(None)
        except Exception:
            pass
        await b.client.stop()


if __name__ == "__main__":
    asyncio.run(main())
