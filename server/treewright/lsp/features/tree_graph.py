"""The treeGraph command (the extension's tree view): ``ide.tree_graph`` with LSP ranges."""
from __future__ import annotations

from typing import Any

from ... import ide
from ...bt.parse import MAX_BYTES
from .. import protocol as P
from ..server import TreewrightServer
from .common import arg, on_snapshot, range_json


async def tree_graph(ls: TreewrightServer, args: Any = None) -> P.TreeGraphReply:
    uri = arg(args, "uri") if not isinstance(args, str) else args
    if not uri:
        raise ValueError("treeGraph needs {uri}")
    if ls.is_open_but_too_large(uri):
        return {"trees": [], "main": None, "wellFormed": False, "tooLarge": True,
                "message": f"The file is larger than {MAX_BYTES // 2 ** 20} MiB: Treewright does not show it."}

    def work(snap, pos):
        g = ide.tree_graph(snap)

        def conv(node):
            s, e = node.pop("span")
            node["range"] = range_json(pos.range((s, e)))
            for c in node.get("children", []):
                conv(c)

        for t in g["trees"]:
            conv(t)
        return g

    version = ls.workspace.text_documents[uri].version if uri in ls.workspace.text_documents else None
    g = await on_snapshot(ls, uri, work)
    if g is None:
        return {"trees": [], "main": None, "wellFormed": False, "notBehaviorTree": True}
    g["version"] = version
    return g


def register(server: TreewrightServer) -> None:
    server.command(P.TREE_GRAPH)(tree_graph)
