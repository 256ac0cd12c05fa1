"""Each language-server feature, through a real LSP client over stdio."""
from __future__ import annotations

import asyncio
from pathlib import Path

import pytest
from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

from conftest import NAV2, apply_lsp_edits

BROKEN = """<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <RetryUntilSuccesful num_attempts="3">
        <AlwaysSuccess/>
      </RetryUntilSuccesful>
      <FlyTo x="1" altitude="{height}"/>
      <SubTree ID="Land"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Land">
    <SetBlackboard output_key="height" value="0"/>
  </BehaviorTree>
</root>
"""
PALETTE = """<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="FlyTo">
      <input_port name="x" type="double" required="true">Target x (m).</input_port>
      <input_port name="altitude" type="double" default="10">Flight altitude (m).</input_port>
      <output_port name="reached" type="bool">True when the goal was reached.</output_port>
    </Action>
    <Condition ID="BatteryOk"/>
  </TreeNodesModel>
</root>
"""


def pos_of(text: str, needle: str, delta: int = 0) -> lsp.Position:
    off = text.index(needle) + delta
    line = text.count("\n", 0, off)
    return lsp.Position(line, off - (text.rfind("\n", 0, off) + 1))


def uri_in(client: LanguageClient, name: str, text: str | None = None) -> str:
    p = Path(client.workspace_root) / name
    if text is not None:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return p.as_uri()


async def with_palette(client: LanguageClient) -> None:
    """Point the setting at a palette file and wait until the server has re-read it."""
    uri_in(client, "palettes/drone.xml", PALETTE)
    probe = uri_in(client, "probe.xml")
    client.editor.open(probe, BROKEN)
    assert "BT030" in {d.code for d in await client.editor.diagnostics(probe)}
    client.set_configuration({"palettes": ["palettes/*.xml"]}, section="treewright")
    client.workspace_did_change_configuration(lsp.DidChangeConfigurationParams(settings=None))
    for _ in range(1000):
        latest = [p for p in client.editor.published if p.uri == probe][-1]
        if "BT030" not in {d.code for d in latest.diagnostics}:
            return
        await asyncio.sleep(0.01)
    raise AssertionError("the server did not re-read treewright.palettes")


async def test_diagnostics_on_open_and_change(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    diags = await ed.diagnostics(uri, 1)
    codes = {d.code for d in diags}
    assert {"BT032", "BT030"} <= codes
    bad = next(d for d in diags if d.code == "BT030")
    assert bad.range.start == pos_of(BROKEN, "FlyTo") and bad.severity == lsp.DiagnosticSeverity.Error
    assert bad.source == "treewright"
    # an edit that removes the unknown node: the next version no longer has it
    fixed = BROKEN.replace('      <FlyTo x="1" altitude="{height}"/>\n', "")
    v = ed.replace_all(uri, fixed)
    assert "BT030" not in {d.code for d in await ed.diagnostics(uri, v)}


async def test_palette_setting_read_and_reread_on_change(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    assert "BT030" in {d.code for d in await ed.diagnostics(uri)}
    n = len(ed.published)
    await with_palette(client)
    for _ in range(500):  # the server re-checks open documents after a configuration change
        if any(p.uri == uri for p in ed.published[n:]):
            break
        await asyncio.sleep(0.01)
    latest = [p for p in ed.published if p.uri == uri][-1]
    assert "BT030" not in {d.code for d in latest.diagnostics}


async def palette_warnings(client: LanguageClient, palette: str, palette_text: str, doc: str):
    """Configure one palette file, open BROKEN as doc: its 'palette' warnings (the setting arrives through
    workspace/configuration, and the file is re-checked then) and all its diagnostics."""
    ed = client.editor
    uri_in(client, palette, palette_text)
    client.set_configuration({"palettes": [palette]}, section="treewright")
    client.workspace_did_change_configuration(lsp.DidChangeConfigurationParams(settings=None))
    uri = uri_in(client, doc)
    ed.open(uri, BROKEN)
    await ed.diagnostics(uri)
    pal, diags = [], []
    for _ in range(500):
        diags = [p for p in ed.published if p.uri == uri][-1].diagnostics
        pal = [d for d in diags if d.code == "palette"]
        if pal:
            break
        await asyncio.sleep(0.01)
    return pal, diags


async def test_bad_palette_is_reported_not_fatal(client: LanguageClient):
    pal, diags = await palette_warnings(client, "palettes/bad.xml", "<root><TreeNodesModel>", "main.xml")
    assert pal and "bad.xml" in pal[0].message and pal[0].severity == lsp.DiagnosticSeverity.Warning
    assert "BT032" in {d.code for d in diags}  # the file itself is still checked


async def test_a_palette_model_clashing_with_a_builtin_is_reported(client: LanguageClient):
    clash = '<root BTCPP_format="4"><TreeNodesModel><Action ID="Sequence"/></TreeNodesModel></root>'
    pal, diags = await palette_warnings(client, "palettes/clash.xml", clash, "clash-main.xml")
    assert pal and "Sequence is a built-in Control" in pal[0].message and "clash.xml" in pal[0].message
    assert "BT042" not in {d.code for d in diags}  # Sequence keeps its rules


async def test_stale_results_never_overwrite_newer_versions(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    before = len(ed.published)  # the client is shared: count only what this test causes
    ed.open(uri, BROKEN)
    texts = [BROKEN[:k] for k in range(len(BROKEN) // 2, len(BROKEN), 7)] + [BROKEN]
    for t in texts:
        ed.replace_all(uri, t)
    final = ed.versions[uri]
    await ed.diagnostics(uri, final)
    await asyncio.sleep(0.3)
    mine = [p for p in ed.published[before:] if p.uri == uri]
    versions = [p.version for p in mine]
    assert versions == sorted(versions), versions  # never an older version after a newer one
    assert mine[-1].version == final
    # whether a burst coalesces depends on how fast the machine checks: measured in test/bench/bench_lsp.py


async def test_quick_fix_per_fix_and_fix_all(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    diags = await ed.diagnostics(uri)
    typo = next(d for d in diags if d.code == "BT032")
    actions = await client.text_document_code_action_async(lsp.CodeActionParams(
        lsp.TextDocumentIdentifier(uri), typo.range, lsp.CodeActionContext(diagnostics=[typo])))
    quick = [a for a in actions if a.kind == lsp.CodeActionKind.QuickFix]
    assert [a.title for a in quick] == ["Rename to RetryUntilSuccessful"]
    assert list(quick[0].diagnostics) == [typo] and quick[0].is_preferred
    text = apply_lsp_edits(BROKEN, quick[0].edit.changes[uri])
    assert "RetryUntilSuccessful num_attempts" in text and "</RetryUntilSuccessful>" in text
    # source.fixAll: every safe fix as one edit
    actions = await client.text_document_code_action_async(lsp.CodeActionParams(
        lsp.TextDocumentIdentifier(uri), lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)),
        lsp.CodeActionContext(diagnostics=[], only=[lsp.CodeActionKind.SourceFixAll])))
    assert len(actions) == 1 and actions[0].kind.startswith("source.fixAll")
    fixed = apply_lsp_edits(BROKEN, actions[0].edit.changes[uri])
    assert "RetryUntilSuccesful" not in fixed and 'main_tree_to_execute="Main"' in fixed
    assert "<FlyTo" in fixed  # removing an unknown node is not a safe fix


async def test_fix_all_command_applies_edit(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    await ed.diagnostics(uri)
    res = await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
        command="treewright.server.fixAll", arguments=[{"uri": uri}]))
    assert len(res["applied"]) == 2 and res["remaining"] >= 1
    assert "RetryUntilSuccessful" in ed.texts[uri] and ed.versions[uri] == 2
    diags = await ed.diagnostics(uri, 2)
    assert "BT032" not in {d.code for d in diags} and "BT030" in {d.code for d in diags}


async def test_completion_nodes_where_a_child_goes(client: LanguageClient):
    ed = client.editor
    await with_palette(client)
    uri = uri_in(client, "main.xml")
    text = BROKEN.replace("      <SubTree ID=\"Land\"/>\n", "      <\n")
    ed.open(uri, text)
    where = pos_of(text, "      <\n", 7)
    res = await client.text_document_completion_async(lsp.CompletionParams(lsp.TextDocumentIdentifier(uri), where))
    labels = {i.label: i for i in res.items}
    assert {"FlyTo", "BatteryOk", "Sequence", "RetryUntilSuccessful", "SubTree Land"} <= set(labels)
    assert "SubTree Main" not in labels  # a tree does not call itself
    fly = labels["FlyTo"]
    assert fly.text_edit.new_text.startswith('FlyTo x="${1}"') and "altitude" not in fly.text_edit.new_text
    assert fly.insert_text_format == lsp.InsertTextFormat.Snippet and "Action" in fly.detail
    retry = labels["RetryUntilSuccessful"].text_edit.new_text  # a decorator: its child goes inside
    assert retry == 'RetryUntilSuccessful num_attempts="${1}">\n\t$0\n</RetryUntilSuccessful>'
    # inside a leaf nothing may go
    text2 = BROKEN.replace("<AlwaysSuccess/>", "<AlwaysSuccess>\n<\n</AlwaysSuccess>")
    ed.replace_all(uri, text2)
    res = await client.text_document_completion_async(lsp.CompletionParams(
        lsp.TextDocumentIdentifier(uri), pos_of(text2, "<\n</Always", 1)))
    assert list(res.items) == []


async def test_completion_ports_and_blackboard_keys(client: LanguageClient):
    ed = client.editor
    await with_palette(client)
    uri = uri_in(client, "main.xml")
    text = BROKEN.replace('<FlyTo x="1" altitude="{height}"/>', '<FlyTo x="1"  reached="{"/>')
    ed.open(uri, text)
    res = await client.text_document_completion_async(lsp.CompletionParams(
        lsp.TextDocumentIdentifier(uri), pos_of(text, 'x="1" ', 6)))
    ports = {i.label: i for i in res.items if i.kind == lsp.CompletionItemKind.Property}
    assert set(ports) == {"altitude"}  # x and reached are already there
    assert ports["altitude"].detail == "input port · double = 10"
    res = await client.text_document_completion_async(lsp.CompletionParams(
        lsp.TextDocumentIdentifier(uri), pos_of(text, 'reached="{', 10)))
    keys = [i.label for i in res.items if i.kind == lsp.CompletionItemKind.Variable]
    assert "{height}" in keys
    item = next(i for i in res.items if i.label == "{height}")
    assert "SetBlackboard" in item.detail  # where it is written


async def test_hover_node_port_key(client: LanguageClient):
    ed = client.editor
    await with_palette(client)
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    h = await client.text_document_hover_async(lsp.HoverParams(lsp.TextDocumentIdentifier(uri), pos_of(BROKEN, "FlyTo", 2)))
    md = h.contents.value
    assert "**FlyTo** — Action" in md and "`altitude`: double (input) = `10`" in md and "Flight altitude" in md
    h = await client.text_document_hover_async(lsp.HoverParams(lsp.TextDocumentIdentifier(uri), pos_of(BROKEN, "<Sequence>", 3)))
    assert "Control" in h.contents.value and "built-in" in h.contents.value
    h = await client.text_document_hover_async(lsp.HoverParams(lsp.TextDocumentIdentifier(uri), pos_of(BROKEN, "{height}", 3)))
    assert "height" in h.contents.value and "SetBlackboard" in h.contents.value
    h = await client.text_document_hover_async(lsp.HoverParams(lsp.TextDocumentIdentifier(uri), lsp.Position(0, 0)))
    assert h is None  # the root element is structure: nothing to say


async def test_document_symbols_outline(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    syms = await client.text_document_document_symbol_async(lsp.DocumentSymbolParams(lsp.TextDocumentIdentifier(uri)))
    assert [s.name for s in syms] == ["Main", "Land"]
    main = syms[0]
    assert [c.name for c in main.children] == ["Sequence"]
    assert [c.name for c in main.children[0].children] == ["RetryUntilSuccesful", "FlyTo", "SubTree Land"]
    assert main.children[0].children[0].children[0].name == "AlwaysSuccess"
    assert main.kind == lsp.SymbolKind.Class


async def test_definition_subtree_and_key(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    locs = await client.text_document_definition_async(lsp.DefinitionParams(
        lsp.TextDocumentIdentifier(uri), pos_of(BROKEN, 'SubTree ID="Land"', 13)))
    assert len(locs) == 1 and locs[0].range.start == pos_of(BROKEN, '<BehaviorTree ID="Land"')
    locs = await client.text_document_definition_async(lsp.DefinitionParams(
        lsp.TextDocumentIdentifier(uri), pos_of(BROKEN, "{height}", 2)))
    assert len(locs) == 1 and locs[0].range.start == pos_of(BROKEN, 'output_key="height"', 12)


async def test_other_xml_gets_nothing(client: LanguageClient):
    ed = client.editor
    pom = "<project><modelVersion>4.0.0</modelVersion><BehaviorTree/></project>\n"
    svg = '<svg xmlns="http://www.w3.org/2000/svg"><rect/></svg>\n'
    for name, text in (("pom.xml", pom), ("icon.svg.xml", svg)):
        uri = uri_in(client, name)
        ed.open(uri, text)
        res = await client.text_document_completion_async(lsp.CompletionParams(
            lsp.TextDocumentIdentifier(uri), lsp.Position(0, 1)))
        assert res is None
        syms = await client.text_document_document_symbol_async(lsp.DocumentSymbolParams(lsp.TextDocumentIdentifier(uri)))
        assert syms is None
    # a BT document opened at the same time is served, and nothing was published for the others
    uri = uri_in(client, "tree.xml")
    ed.open(uri, BROKEN)
    await ed.diagnostics(uri)
    assert {p.uri for p in ed.published} == {uri}


async def test_btproj_is_served(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "project.btproj")
    text = '<root BTCPP_format="4" project_name="p">\n  <include path="main.xml"/>\n' + PALETTE.split("\n", 1)[1]
    ed.open(uri, text)
    diags = await ed.diagnostics(uri)
    assert all(d.severity != lsp.DiagnosticSeverity.Error for d in diags), diags
    syms = await client.text_document_document_symbol_async(lsp.DocumentSymbolParams(lsp.TextDocumentIdentifier(uri)))
    assert [s.name for s in syms] == ["TreeNodesModel"] and {c.name for c in syms[0].children} == {"FlyTo", "BatteryOk"}


async def test_tree_graph_command(client: LanguageClient):
    ed = client.editor
    uri = uri_in(client, "main.xml")
    ed.open(uri, BROKEN)
    g = await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
        command="treewright.server.treeGraph", arguments=[{"uri": uri}]))
    assert [t["id"] for t in g["trees"]] == ["Main", "Land"] and g["main"] is None
    seq = g["trees"][0]["children"][0]
    assert seq["type"] == "Sequence" and seq["category"] == "Control"
    kids = seq["children"]
    assert [k["type"] for k in kids] == ["RetryUntilSuccesful", "FlyTo", "Land"]
    assert kids[1]["known"] is False and kids[1]["ports"][1] == {"name": "altitude", "value": "{height}", "direction": None}
    assert kids[2]["category"] == "SubTree"
    assert kids[1]["range"]["start"] == {"line": 6, "character": 6}


async def test_ranges_in_utf16_units(client: LanguageClient):
    """Columns after non-ASCII text count UTF-16 code units, as VS Code expects (an emoji is 2)."""
    ed = client.editor
    uri = uri_in(client, "main.xml")
    text = BROKEN.replace('<FlyTo x="1"', '<Sequence name="🚀 café"><FlyTo x="1"').replace(
        '<SubTree ID="Land"/>', '<SubTree ID="Land"/></Sequence>')
    ed.open(uri, text)
    diags = await ed.diagnostics(uri)
    fly = next(d for d in diags if d.code == "BT030")
    line = text.split("\n")[fly.range.start.line]
    prefix = line[:line.index("FlyTo")]
    assert fly.range.start.character == len(prefix.encode("utf-16-le")) // 2 == len(prefix) + 1
    # and back: a hover at that UTF-16 position finds the node
    h = await client.text_document_hover_async(lsp.HoverParams(lsp.TextDocumentIdentifier(uri), fly.range.start))
    assert h is not None and "FlyTo" in h.contents.value
