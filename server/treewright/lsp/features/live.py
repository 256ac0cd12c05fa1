"""LSP wiring of the live monitor and replay (``treewright.monitor``): commands in, notifications out.

The monitor runs in its own thread and never touches the event loop; its events come back to the
loop with ``call_soon_threadsafe`` and go to the client as ``treewright/monitor`` notifications. The
first contact (which may wait for the timeout) runs in the loop's default executor, not in the pool
that checks documents, so diagnostics never wait on the network.
"""
from __future__ import annotations

import asyncio
import logging
from typing import Any

from ... import ide
from ...monitor import ReplayError, open_replay
from ...monitor.groot2 import Groot2Error
from ...monitor.live import Monitor
from ...monitor.livetree import attach_ranges
from .. import protocol as P

log = logging.getLogger("treewright.lsp")


def _arg(args: Any, name: str, default=None):
    if isinstance(args, list):
        args = args[0] if args else None
    return args.get(name, default) if isinstance(args, dict) else default


def _doc_graph(ls, uri: str | None) -> dict | None:
    """The open file's tree graph with LSP ranges, or None."""
    if not uri:
        return None
    try:
        doc = ls.workspace.get_text_document(uri)
        text = doc.source
        if not ls.is_ours(uri, text):
            return None
        snap = ide.Snapshot(text, ls.palettes.palette_for(uri, text))
        pos = ls.positions(uri, text, snap.index)
    except Exception:  # noqa: BLE001 - a file that cannot be read maps nothing
        log.exception("monitor: cannot read %s for mapping", uri)
        return None
    g = ide.tree_graph(snap)

    def conv(node):
        s, e = node.pop("span")
        r = pos.range((s, e))
        node["range"] = {"start": {"line": r.start.line, "character": r.start.character},
                         "end": {"line": r.end.line, "character": r.end.character}}
        for c in node.get("children", []):
            conv(c)

    for t in g["trees"]:
        conv(t)
    return g


def register(server) -> None:
    state: dict[str, Any] = {"monitor": None, "uri": None}

    def mapped(ls, graph: dict, uri: str | None) -> dict:
        doc = _doc_graph(ls, uri)
        graph["mapped"] = attach_ranges(graph, doc) if doc else 0
        return graph

    def stop_current() -> None:
        m = state["monitor"]
        state["monitor"] = None
        if m is not None:
            m.stop(wait=0.5)

    @server.command(P.MONITOR_CONNECT)
    async def connect(ls, args: Any = None) -> P.MonitorConnected:
        settings = ls.settings.get("monitor") if isinstance(ls.settings.get("monitor"), dict) else {}
        host = str(_arg(args, "host") or settings.get("host") or "localhost")
        port = _arg(args, "port") or settings.get("port") or 1667
        try:
            port = int(port)
        except (TypeError, ValueError):
            raise ValueError(f"treewright.monitor.port must be a number, not {port!r}") from None
        timeout = float(_arg(args, "timeout") or settings.get("timeout") or 3.0)
        uri = _arg(args, "uri")
        stop_current()
        loop = asyncio.get_running_loop()

        def send(ev: dict) -> None:  # monitor thread -> event loop -> client
            def deliver():
                if state["monitor"] is not mon:
                    return
                if ev.get("kind") == "connected":
                    mapped(ls, ev["graph"], state["uri"])
                ls.protocol.notify(P.MONITOR_NOTIFICATION, ev)
            try:
                loop.call_soon_threadsafe(deliver)
            except RuntimeError:  # the loop is closed: the server is going away
                pass

        mon = Monitor(host, port, send, timeout=timeout)
        try:
            first = await loop.run_in_executor(None, mon.connect)
        except Groot2Error as e:
            await loop.run_in_executor(None, mon.stop)
            raise RuntimeError(str(e)) from None
        state["monitor"], state["uri"] = mon, uri
        mon.want_blackboard = bool(_arg(args, "blackboard", True))
        mon.start()
        mapped(ls, first["graph"], uri)
        return first

    @server.command(P.MONITOR_DISCONNECT)
    async def disconnect(ls, args: Any = None) -> P.MonitorDisconnectReply:
        m = state["monitor"]
        state["monitor"] = None
        if m is not None:
            await asyncio.get_running_loop().run_in_executor(None, m.stop)
        return {"disconnected": m is not None}

    @server.command(P.MONITOR_BREAKPOINT)
    async def breakpoint(ls, args: Any = None) -> P.BreakpointReply:
        m = state["monitor"]
        if m is None:
            raise RuntimeError("no live monitor is connected: run 'Treewright: Connect live monitor' first")
        uid = int(_arg(args, "uid"))
        action = str(_arg(args, "action") or "set").lower()
        if action == "set":
            fut = m.set_breakpoint(uid)
        elif action == "clear":
            fut = m.clear_breakpoint(uid)
        elif action in ("continue", "success", "failure"):
            status = {"continue": "SKIPPED", "success": "SUCCESS", "failure": "FAILURE"}[action]
            fut = m.resume(uid, status, remove=bool(_arg(args, "remove", False)))
        else:
            raise ValueError(f"breakpoint action must be set, clear, continue, success or failure, not {action!r}")
        try:
            await asyncio.wrap_future(fut)
        except Groot2Error as e:
            raise RuntimeError(str(e)) from None
        return {"uid": uid, "action": action}

    @server.command(P.MONITOR_BLACKBOARD)
    async def blackboard(ls, args: Any = None):
        m = state["monitor"]
        if m is None:
            raise RuntimeError("no live monitor is connected")
        try:
            return await asyncio.wrap_future(m.blackboard())
        except Groot2Error as e:
            raise RuntimeError(str(e)) from None

    @server.command(P.REPLAY_OPEN)
    async def replay(ls, args: Any = None) -> P.ReplayReply:
        path = _arg(args, "path")
        if not path:
            raise ValueError("replay needs {path}: a .btlog or a report.json")
        seed = _arg(args, "seed")
        try:
            tl = await asyncio.get_running_loop().run_in_executor(None, lambda: open_replay(path, seed))
        except ReplayError as e:
            raise RuntimeError(str(e)) from None
        out = tl.to_json()
        mapped(ls, out["graph"], _arg(args, "uri"))
        return out

    server.treewright_monitor = state  # for shutdown and tests
