"""shutdown: stop the requests still running (a generation, a simulation) and the worker processes."""
from __future__ import annotations

from lsprotocol import types as lsp

from ..jobs import stop_all
from ..server import TreewrightServer


def shutdown(ls: TreewrightServer, params=None):
    # Cancel requests still running (a generation, a simulation) before pygls does: pygls 2.1
    # cancels them while iterating its own dict of futures, and a cancelled request removes
    # itself from that dict ("dictionary changed size during iteration").
    proto = ls.protocol
    for msg_id, fut in list(getattr(proto, "_request_futures", {}).items()):
        if msg_id != getattr(proto, "msg_id", None) and not fut.done():
            fut.cancel()
    stop_all()


def register(server: TreewrightServer) -> None:
    server.feature(lsp.SHUTDOWN)(shutdown)
