"""textDocument/hover: ``ide.hover`` (markdown and the span it describes) as an LSP hover."""
from __future__ import annotations

from lsprotocol import types as lsp

from ... import ide
from ..server import TreewrightServer
from .common import on_snapshot


async def hover(ls: TreewrightServer, params: lsp.HoverParams):
    def work(snap, pos):
        h = ide.hover(snap, pos.offset(params.position))
        if h is None:
            return None
        md, span = h
        return lsp.Hover(lsp.MarkupContent(lsp.MarkupKind.Markdown, md), pos.range(span))

    return await on_snapshot(ls, params.text_document.uri, work)


def register(server: TreewrightServer) -> None:
    server.feature(lsp.TEXT_DOCUMENT_HOVER)(hover)
