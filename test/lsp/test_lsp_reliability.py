"""Issue 15 through a real LSP client: one document, palette or setting never freezes or ends diagnostics
for the others; huge documents get bounded answers; every BT file the CLI checks is served."""
from __future__ import annotations

import asyncio
import sys
import time
from pathlib import Path

from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "core"))
from core_helpers import fifo  # noqa: E402  (shared with test/core/test_include_files.py)

TREE = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <FlyTo x="1"/>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
</root>
"""
PALETTE = """<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="FlyTo"><input_port name="x"/></Action>
  </TreeNodesModel>
</root>
"""


def write(client: LanguageClient, name: str, text: str) -> Path:
    p = Path(client.workspace_root) / name
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text)
    return p


def uri_of(client: LanguageClient, name: str) -> str:
    return (Path(client.workspace_root) / name).as_uri()


def configure(client: LanguageClient, settings: dict) -> None:
    client.set_configuration(settings, section="treewright")
    client.workspace_did_change_configuration(lsp.DidChangeConfigurationParams(settings=None))


async def latest(client: LanguageClient, uri: str, pred, timeout: float = 5.0) -> list[lsp.Diagnostic]:
    """The newest diagnostics published for uri once pred(diagnostics) holds (AssertionError after timeout)."""
    end = time.monotonic() + timeout
    last = None
    while time.monotonic() < end:
        mine = [p for p in client.editor.published if p.uri == uri]
        if mine:
            last = list(mine[-1].diagnostics)
            if pred(last):
                return last
        await asyncio.sleep(0.02)
    raise AssertionError(f"no matching diagnostics for {uri} within {timeout} s; last: {last}")


async def another_document_is_checked(client: LanguageClient, name: str = "other.xml") -> None:
    uri = uri_of(client, name)
    client.editor.open(uri, TREE.replace("<FlyTo", "<Sequnce"))
    diags = await client.editor.diagnostics(uri, timeout=5)
    assert any(d.code in ("BT030", "BT032") and "Sequnce" in d.message for d in diags), diags




# ---- part 2: files, palettes and settings -----------------------------------------------------------

async def test_fifo_device_and_directory_includes_are_findings_not_waits(client: LanguageClient):
    with fifo(Path(client.workspace_root) / "pipe.xml"):
        (Path(client.workspace_root) / "folder.xml").mkdir()
        text = TREE.replace("  <BehaviorTree", '  <include path="pipe.xml"/>\n  <include path="folder.xml"/>\n'
                                              '  <include path="/dev/zero"/>\n  <BehaviorTree', 1)
        uri = uri_of(client, "main.xml")
        t0 = time.monotonic()
        client.editor.open(uri, text)
        diags = await client.editor.diagnostics(uri, timeout=5)
        assert time.monotonic() - t0 < 5
        bt018 = sorted(d.message for d in diags if d.code == "BT018")
        assert len(bt018) == 3, diags
        assert any("pipe.xml" in m and "FIFO" in m for m in bt018)
        assert any("folder.xml" in m and "directory" in m for m in bt018)
        assert any("/dev/zero" in m and "device" in m for m in bt018)
        await another_document_is_checked(client)


async def test_fifo_palette_is_reported_and_diagnostics_go_on(client: LanguageClient):
    with fifo(Path(client.workspace_root) / "pal.xml"):
        configure(client, {"palettes": ["pal.xml"]})
        uri = uri_of(client, "main.xml")
        client.editor.open(uri, TREE)
        diags = await latest(client, uri, lambda ds: any(d.code == "palette" for d in ds))
        pal = [d for d in diags if d.code == "palette"]
        assert "pal.xml" in pal[0].message and "FIFO" in pal[0].message
        assert any(d.code == "BT030" for d in diags)  # FlyTo: the palette was not loaded, the file still checked
        await another_document_is_checked(client)


async def test_included_files_are_cached_between_keystrokes(client: LanguageClient):
    """Four 10 MB includes: parsed once, not on every keystroke (uncached: seconds per check)."""
    trees = "".join(f'<BehaviorTree ID="T{k}"><Sequence>' + '<AlwaysSuccess name="step"/>' * 60 + "</Sequence></BehaviorTree>"
                    for k in range(6000))
    for k in range(4):
        write(client, f"inc{k}.xml", f'<root BTCPP_format="4">{trees.replace(chr(34) + "T", chr(34) + f"I{k}T")}'
                                     f'<TreeNodesModel><Action ID="Act{k}"/></TreeNodesModel></root>')
    head = "".join(f'  <include path="inc{k}.xml"/>\n' for k in range(4))
    text = TREE.replace("<FlyTo", "<Act3").replace("  <BehaviorTree", head + "  <BehaviorTree", 1)
    uri = uri_of(client, "main.xml")
    ed = client.editor
    ed.open(uri, text)
    first = await ed.diagnostics(uri, timeout=60)
    assert not [d for d in first if d.code in ("BT018", "BT030")], first  # Act3 comes from an include
    t0 = time.monotonic()
    for k in range(8):
        v = ed.change(uri, [lsp.TextEdit(lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)), " ")])
        diags = await ed.diagnostics(uri, v, timeout=30)
        assert not [d for d in diags if d.code in ("BT018", "BT030")]
    assert time.monotonic() - t0 < 5, time.monotonic() - t0


async def test_palette_globs_expand_on_settings_and_file_events_not_per_check(client: LanguageClient):
    ed = client.editor
    write(client, "palettes/base.xml", PALETTE)
    configure(client, {"palettes": ["palettes/*.xml"]})
    uri = uri_of(client, "main.xml")
    text = TREE.replace("<AlwaysSuccess/>", "<Land/>")
    ed.open(uri, text)
    diags = await latest(client, uri, lambda ds: [d for d in ds if d.code == "BT030"] and
                         not [d for d in ds if d.code == "BT030" and "FlyTo" in d.message])
    assert [d for d in diags if d.code == "BT030" and "Land" in d.message]
    # a new palette file: not seen by the next check (the glob is not expanded per check) ...
    new = write(client, "palettes/land.xml", PALETTE.replace("FlyTo", "Land"))
    v = ed.change(uri, [lsp.TextEdit(lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)), " ")])
    assert [d for d in await ed.diagnostics(uri, v, timeout=5) if d.code == "BT030" and "Land" in d.message]
    # ... but after the file event the client sends for it
    n = len(ed.published)
    client.workspace_did_change_watched_files(lsp.DidChangeWatchedFilesParams(
        [lsp.FileEvent(new.as_uri(), lsp.FileChangeType.Created)]))
    await latest(client, uri, lambda ds: len(ed.published) > n and not [d for d in ds if d.code == "BT030"])


async def test_the_server_asks_to_watch_xml_files(client: LanguageClient):
    ed = client.editor
    for _ in range(250):
        if ed.registrations:
            break
        await asyncio.sleep(0.02)
    reg = [r for r in ed.registrations if r.method == lsp.WORKSPACE_DID_CHANGE_WATCHED_FILES]
    assert reg, ed.registrations
    opts = reg[0].register_options
    watchers = opts["watchers"] if isinstance(opts, dict) else opts.watchers
    assert any("*.xml" in str(w["globPattern"] if isinstance(w, dict) else w.glob_pattern) for w in watchers)


async def test_palette_glob_matching_too_many_files_is_bounded_and_said(client: LanguageClient):
    for k in range(300):
        write(client, f"many/p{k:03}.xml", PALETTE.replace("FlyTo", f"Node{k}"))
    configure(client, {"palettes": ["many/**/*.xml"]})
    uri = uri_of(client, "main.xml")
    client.editor.open(uri, TREE)
    diags = await latest(client, uri, lambda ds: any(d.code == "palette" for d in ds), timeout=15)
    note = [d.message for d in diags if d.code == "palette"]
    assert any("more than 256 files" in m for m in note), note
    await another_document_is_checked(client)


async def test_wrong_typed_settings_are_said_and_documents_still_checked(client: LanguageClient):
    configure(client, {"palettes": 5, "tasks": 7})
    uri = uri_of(client, "main.xml")
    client.editor.open(uri, TREE)
    diags = await latest(client, uri, lambda ds: any(d.code == "setting" for d in ds))
    msgs = [d.message for d in diags if d.code == "setting"]
    assert any("treewright.palettes" in m and "list of strings" in m for m in msgs), msgs
    assert any("treewright.tasks" in m for m in msgs), msgs
    assert any(d.code == "BT030" for d in diags)  # the document itself is checked
    for _ in range(100):
        if any("treewright.palettes" in m.message for m in client.messages):
            break
        await asyncio.sleep(0.02)
    shown = [m for m in client.messages if "treewright.palettes" in m.message]
    assert shown and shown[0].type == lsp.MessageType.Warning
    await another_document_is_checked(client)
    # a good setting again: the note goes away
    write(client, "p.xml", PALETTE)
    configure(client, {"palettes": ["p.xml"]})
    await latest(client, uri, lambda ds: not [d for d in ds if d.code in ("setting", "BT030")])


async def test_palette_in_a_non_text_encoding_does_not_end_diagnostics(client: LanguageClient):
    write(client, "b64.xml", PALETTE.replace('<root BTCPP_format="4">',
                                             '<?xml version="1.0" encoding="base64"?>\n<root BTCPP_format="4">'))
    configure(client, {"palettes": ["b64.xml"]})
    uri = uri_of(client, "main.xml")
    client.editor.open(uri, TREE)
    await client.editor.diagnostics(uri, timeout=5)  # a first check may run before the new settings arrive
    # read as UTF-8 like tinyxml2 does, or refused with a warning naming it: either way the file is checked
    await latest(client, uri, lambda ds: any(d.code == "palette" and "b64.xml" in d.message for d in ds)
                 or not [d for d in ds if d.code == "BT030"])
    await another_document_is_checked(client)
    v = client.editor.replace_all(uri, TREE.replace("<FlyTo", "<Sequnce"))
    assert any("Sequnce" in d.message for d in await client.editor.diagnostics(uri, v, timeout=5))


# ---- part 7: huge documents ---------------------------------------------------------------------------

async def test_a_document_over_the_limit_gets_one_diagnostic_and_empty_answers(client: LanguageClient):
    ed = client.editor
    body = '      <AlwaysSuccess name="padding padding padding padding padding padding"/>\n' * 290_000
    huge = TREE.replace("      <AlwaysSuccess/>\n", body)
    assert len(huge) > 21 * 2 ** 20
    uri = uri_of(client, "huge.xml")
    t0 = time.monotonic()
    ed.open(uri, huge)
    diags = await ed.diagnostics(uri, timeout=20)
    assert [d.code for d in diags] == ["BT005"], diags
    doc = lsp.TextDocumentIdentifier(uri)
    where = lsp.Position(3, 8)
    syms, hov, comp, defs, acts, graph = await asyncio.gather(
        client.text_document_document_symbol_async(lsp.DocumentSymbolParams(doc)),
        client.text_document_hover_async(lsp.HoverParams(doc, where)),
        client.text_document_completion_async(lsp.CompletionParams(doc, where)),
        client.text_document_definition_async(lsp.DefinitionParams(doc, where)),
        client.text_document_code_action_async(lsp.CodeActionParams(
            doc, lsp.Range(lsp.Position(0, 0), lsp.Position(10 ** 6, 0)), lsp.CodeActionContext(diagnostics=[]))),
        client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.server.treeGraph", arguments=[{"uri": uri}])),
    )
    assert syms is not None and list(syms) == [] and hov is None and comp is not None and list(comp.items) == [] and defs is None
    assert acts is not None and list(acts) == [] and list(graph["trees"]) == [] and graph["tooLarge"] is True
    assert time.monotonic() - t0 < 30
    await another_document_is_checked(client)


async def test_findings_are_capped_per_document(client: LanguageClient):
    body = "".join(f'      <Unknown{k % 7}/>\n' for k in range(3000))
    uri = uri_of(client, "many.xml")
    client.editor.open(uri, TREE.replace("      <AlwaysSuccess/>\n", body))
    diags = await client.editor.diagnostics(uri, timeout=30)
    assert len(diags) == 1001, len(diags)
    last = diags[-1]
    assert last.code == "truncated" and "more findings not shown" in last.message
    assert last.message.startswith("2001 more findings")  # 3000 unknown nodes and FlyTo, 1000 shown


async def test_code_actions_are_capped_per_request(client: LanguageClient):
    body = '      <AlwaysSucess/>\n' * 2000  # each a typo with a rename fix
    uri = uri_of(client, "typos.xml")
    client.editor.open(uri, TREE.replace("      <AlwaysSuccess/>\n", body))
    await client.editor.diagnostics(uri, timeout=30)
    acts = await client.text_document_code_action_async(lsp.CodeActionParams(
        lsp.TextDocumentIdentifier(uri), lsp.Range(lsp.Position(0, 0), lsp.Position(10 ** 6, 0)),
        lsp.CodeActionContext(diagnostics=[], only=[lsp.CodeActionKind.QuickFix])))
    assert 0 < len(acts) <= 100, len(acts)
    assert any(a.title == "Rename to AlwaysSuccess" for a in acts), {a.title for a in acts}


async def test_heavy_requests_do_not_block_the_event_loop(client: LanguageClient):
    """An outline of a 100,000-node document takes seconds; a hover on a small one answers meanwhile."""
    ed = client.editor
    big = uri_of(client, "big.xml")
    ed.open(big, TREE.replace("      <AlwaysSuccess/>\n", '      <AlwaysSuccess/>\n' * 100_000))
    small = uri_of(client, "small.xml")
    ed.open(small, TREE)
    await ed.diagnostics(small, timeout=30)
    done: list[str] = []

    async def outline():
        r = await client.text_document_document_symbol_async(lsp.DocumentSymbolParams(lsp.TextDocumentIdentifier(big)))
        done.append("outline")
        return r

    async def hover():
        await asyncio.sleep(0.05)
        r = await client.text_document_hover_async(lsp.HoverParams(lsp.TextDocumentIdentifier(small), lsp.Position(3, 8)))
        done.append("hover")
        return r

    syms, hov = await asyncio.gather(outline(), hover())
    assert done == ["hover", "outline"], done
    assert hov is not None and "FlyTo" in hov.contents.value
    assert syms[-1].name == "(outline cut at 10000 entries)"  # the reply is bounded too


async def test_a_newer_text_supersedes_the_check_in_flight(client: LanguageClient):
    """A check of 100,000 findings takes many seconds; the edit that replaces the text is answered at once."""
    ed = client.editor
    uri = uri_of(client, "slow.xml")
    ed.open(uri, TREE.replace("      <AlwaysSuccess/>\n", "      <Foo/>\n" * 100_000))
    await asyncio.sleep(0.5)  # the check of version 1 is running
    t0 = time.monotonic()
    v = ed.replace_all(uri, TREE)
    diags = await ed.diagnostics(uri, v, timeout=30)
    assert time.monotonic() - t0 < 3, time.monotonic() - t0
    assert [d.code for d in diags if d.code == "BT030"] == ["BT030"]
    await another_document_is_checked(client)


# ---- part 8: files the CLI checks, the editor serves ---------------------------------------------------

async def test_root_case_doctype_and_bom_files_are_served(client: LanguageClient):
    ed = client.editor
    cases = {
        "cased.xml": (TREE.replace("<root ", "<Root ").replace("</root>", "</Root>"), "BT010"),
        "doctype.xml": ('<?xml version="1.0"?>\n<!DOCTYPE root [<!ENTITY x "y">]>\n' + TREE, "BT002"),
        "bom.xml": ("\ufeff" + TREE.replace(' BTCPP_format="4"', ' BTCPP_format="3"'), "BT012"),
    }
    for name, (text, code) in cases.items():
        uri = uri_of(client, name)
        ed.open(uri, text)
        diags = await ed.diagnostics(uri, timeout=5)
        assert code in {d.code for d in diags}, (name, diags)
    cased = uri_of(client, "cased.xml")
    syms = await client.text_document_document_symbol_async(lsp.DocumentSymbolParams(lsp.TextDocumentIdentifier(cased)))
    assert [s.name for s in syms] == ["Main"]


async def test_bt018_names_the_included_file_but_quotes_none_of_it(client: LanguageClient):
    write(client, "secret.xml", '<root>\n  <SecretTagXyz password="hunter2">\n</root>\n')
    uri = uri_of(client, "main.xml")
    client.editor.open(uri, TREE.replace("  <BehaviorTree", '  <include path="secret.xml"/>\n  <BehaviorTree', 1))
    diags = await client.editor.diagnostics(uri, timeout=5)
    msg = next(d.message for d in diags if d.code == "BT018")
    assert "secret.xml" in msg and "line 3" in msg
    assert "SecretTagXyz" not in msg and "hunter2" not in msg and "password" not in msg
