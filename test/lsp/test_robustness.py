"""What typing does: every prefix of real trees as successive edits. The server never crashes,
always answers, and ends on exactly the core's diagnostics for the full text."""
from __future__ import annotations

import asyncio

from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

from conftest import NAV2
from treewright.bt.palette import Palette
from treewright.bt.text import TextIndex
from treewright.check import check_text
from treewright import ide

FILES = [
    "navigate_w_replanning_time.xml",
    "navigate_w_replanning_only_if_path_becomes_invalid.xml",
    "navigate_to_pose_w_replanning_and_recovery.xml",
]


def _end(text: str) -> lsp.Position:
    lines = text.split("\n")
    return lsp.Position(len(lines) - 1, len(lines[-1]))


async def test_every_prefix_as_typing(client: LanguageClient):
    ed = client.editor
    palette_uri = (NAV2 / "nav2_tree_nodes.xml").as_posix()
    client.set_configuration({"palettes": [palette_uri]}, section="treewright")
    client.workspace_did_change_configuration(lsp.DidChangeConfigurationParams(settings=None))
    answered = 0
    for name in FILES:
        full = (NAV2 / name).read_text()
        uri = (client.workspace_root / name).as_uri()
        ed.open(uri, "")
        typed = ""
        for k, ch in enumerate(full):
            pos = _end(typed)
            ed.change(uri, [lsp.TextEdit(lsp.Range(pos, pos), ch)])
            typed += ch
            if k % 97 == 0:  # ask for something at the cursor, as an editor does while typing
                where = _end(typed)
                doc = lsp.TextDocumentIdentifier(uri)
                comp, hov, syms = await asyncio.gather(
                    client.text_document_completion_async(lsp.CompletionParams(doc, where)),
                    client.text_document_hover_async(lsp.HoverParams(doc, lsp.Position(where.line, max(0, where.character - 2)))),
                    client.text_document_document_symbol_async(lsp.DocumentSymbolParams(doc)),
                )
                answered += 1
                assert comp is None or isinstance(comp.items, (list, tuple))
        assert ed.texts[uri] == full
        diags = await ed.diagnostics(uri, timeout=30)
        _, core = check_text(full, Palette.from_files([NAV2 / "nav2_tree_nodes.xml"]))
        index = TextIndex(full)
        assert sorted((d.code, d.range.start.line, d.range.start.character) for d in diags if d.code != "palette") == \
            sorted((c.code, *index.position(c.span.start)) for c in core)
    assert answered > 50
    assert client.error is None
    assert not [m for m in client.messages if m.type == lsp.MessageType.Error], client.messages


def test_ide_features_on_prefixes_and_every_offset():
    """The editor features themselves, in process, on many prefixes and cursor offsets."""
    pal = Palette.from_files([NAV2 / "nav2_tree_nodes.xml"])
    full = (NAV2 / "navigate_w_recovery_and_replanning_only_if_path_becomes_invalid.xml").read_text()
    calls = 0
    for cut in range(0, len(full) + 1, 41):
        snap = ide.Snapshot(full[:cut], pal)
        ide.symbols(snap)
        ide.tree_graph(snap)
        for off in range(0, cut + 1, 13):
            ide.complete(snap, off)
            ide.hover(snap, off)
            ide.definition(snap, off)
            calls += 1
    assert calls > 3000
