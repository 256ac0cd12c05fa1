"""textDocument/completion: ``ide.complete`` at the cursor, as LSP completion items."""
from __future__ import annotations

from lsprotocol import types as lsp

from ... import ide
from ..server import TreewrightServer
from .common import on_snapshot

_COMPLETION_KIND = {
    "node": lsp.CompletionItemKind.Class,
    "subtree": lsp.CompletionItemKind.Module,
    "structure": lsp.CompletionItemKind.Snippet,
    "port": lsp.CompletionItemKind.Property,
    "attribute": lsp.CompletionItemKind.Field,
    "key": lsp.CompletionItemKind.Variable,
    "value": lsp.CompletionItemKind.Value,
    "tree": lsp.CompletionItemKind.Reference,
}


async def completion(ls: TreewrightServer, params: lsp.CompletionParams):
    def work(snap, pos):
        items = []
        for c in ide.complete(snap, pos.offset(params.position)):
            items.append(lsp.CompletionItem(
                label=c.label, kind=_COMPLETION_KIND.get(c.kind), detail=c.detail,
                documentation=lsp.MarkupContent(lsp.MarkupKind.Markdown, c.documentation) if c.documentation else None,
                sort_text=c.sort or None, filter_text=c.filter_text,
                insert_text_format=lsp.InsertTextFormat.Snippet if c.snippet else lsp.InsertTextFormat.PlainText,
                text_edit=lsp.TextEdit(pos.range(c.replace), c.insert_text)))
        return lsp.CompletionList(is_incomplete=False, items=items)

    uri = params.text_document.uri
    empty = lsp.CompletionList(is_incomplete=False, items=[]) if ls.is_open_but_too_large(uri) else None
    return await on_snapshot(ls, uri, work, empty)


def register(server: TreewrightServer) -> None:
    server.feature(lsp.TEXT_DOCUMENT_COMPLETION, lsp.CompletionOptions(trigger_characters=["<", " ", '"', "{"]))(completion)
