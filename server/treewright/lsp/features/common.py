"""What the feature modules share: running an editor feature on a document's snapshot, reading a
command's arguments, a range as the JSON the extension reads."""
from __future__ import annotations

from typing import Any

from lsprotocol import types as lsp

from ..server import Positions, TreewrightServer


def arg(params: Any, name: str, default=None):
    if isinstance(params, dict):
        return params.get(name, default)
    return getattr(params, name, default)


async def on_snapshot(ls: TreewrightServer, uri: str, work, empty=None):
    """work(snapshot, positions) in a feature thread, for an open BT document within the size limit;
    `empty` for anything else (other XML, a file not open, a text over 20 MiB)."""
    opened = ls.open_text(uri)
    if opened is None:
        return empty
    text, _version, codec = opened

    def run():
        snap = ls.snapshot_of(uri, text)
        return work(snap, Positions(text, codec, snap.index))

    return await ls.in_thread(run)


def range_json(r: lsp.Range) -> dict:
    return {"start": {"line": r.start.line, "character": r.start.character},
            "end": {"line": r.end.line, "character": r.end.character}}
