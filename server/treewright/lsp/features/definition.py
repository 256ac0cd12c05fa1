"""textDocument/definition: ``ide.definition`` (a subtree's tree, a model declared in the file, the writers of
a blackboard key) as LSP locations."""
from __future__ import annotations

from lsprotocol import types as lsp

from ... import ide
from ..server import TreewrightServer
from .common import on_snapshot

#: the most locations one definition request answers (a key written a million times)
MAX_LOCATIONS = 1000


async def definition(ls: TreewrightServer, params: lsp.DefinitionParams):
    def work(snap, pos):
        spans = ide.definition(snap, pos.offset(params.position))[:MAX_LOCATIONS]
        return [lsp.Location(params.text_document.uri, pos.range(s)) for s in spans] or None

    return await on_snapshot(ls, params.text_document.uri, work)


def register(server: TreewrightServer) -> None:
    server.feature(lsp.TEXT_DOCUMENT_DEFINITION)(definition)
