"""textDocument/documentSymbol: the outline of ``ide.symbols`` as LSP document symbols."""
from __future__ import annotations

from lsprotocol import types as lsp

from ... import ide
from ..server import TreewrightServer
from .common import on_snapshot

_SYMBOL_KIND = {
    "tree": lsp.SymbolKind.Class,
    "models": lsp.SymbolKind.Namespace,
    "model": lsp.SymbolKind.Interface,
    "control": lsp.SymbolKind.Namespace,
    "decorator": lsp.SymbolKind.Operator,
    "action": lsp.SymbolKind.Function,
    "condition": lsp.SymbolKind.Boolean,
    "subtree": lsp.SymbolKind.Module,
}


def to_symbol(pos, s: ide.Symbol) -> lsp.DocumentSymbol:
    return lsp.DocumentSymbol(
        name=s.name or "?", kind=_SYMBOL_KIND.get(s.kind, lsp.SymbolKind.Object), range=pos.range(s.span),
        selection_range=pos.range(s.selection), detail=s.detail or None,
        children=[to_symbol(pos, c) for c in s.children])


async def document_symbol(ls: TreewrightServer, params: lsp.DocumentSymbolParams):
    uri = params.text_document.uri
    return await on_snapshot(ls, uri, lambda snap, pos: [to_symbol(pos, s) for s in ide.symbols(snap)],
                             [] if ls.is_open_but_too_large(uri) else None)


def register(server: TreewrightServer) -> None:
    server.feature(lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL)(document_symbol)
