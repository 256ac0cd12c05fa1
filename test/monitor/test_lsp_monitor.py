"""The language server's live monitor and replay commands, through a real LSP client (pytest-lsp)
against `treewright serve --stdio`, with a real BehaviorTree.CPP publisher."""
from __future__ import annotations

import asyncio
import sys
import time

import pytest_lsp
from lsprotocol import types as lsp
from pytest_lsp import ClientServerConfig, LanguageClient, client_capabilities
from pytest_lsp.client import DEFAULT_CLIENT_FEATURES, default_converter, register_lsp_features

from conftest import DATA, Runner, free_port_pair
from test_replay import TREE1

SERVER = [sys.executable, "-m", "treewright", "serve", "--stdio"]


def make_client() -> LanguageClient:
    client = LanguageClient(converter_factory=default_converter)
    client.monitor_events = []  # type: ignore[attr-defined]
    client.published = []  # type: ignore[attr-defined]
    features = dict(DEFAULT_CLIENT_FEATURES)
    base_publish = features[lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS]

    def publish(ls, params):
        client.published.append(params)
        base_publish(ls, params)

    features[lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS] = publish
    features[lsp.CLIENT_REGISTER_CAPABILITY] = lambda ls, params: None
    register_lsp_features(client, features)

    @client.feature("treewright/monitor")
    def on_monitor(ls, params):
        client.monitor_events.append(params)

    return client


@pytest_lsp.fixture(config=ClientServerConfig(server_command=SERVER, client_factory=make_client))
async def client(lsp_client: LanguageClient, tmp_path):
    lsp_client.set_configuration({"palettes": []}, section="treewright")
    await lsp_client.initialize_session(lsp.InitializeParams(
        capabilities=client_capabilities("visual-studio-code"), root_uri=tmp_path.as_uri(),
        workspace_folders=[lsp.WorkspaceFolder(uri=tmp_path.as_uri(), name=tmp_path.name)]))
    yield
    await lsp_client.shutdown_session()


def ev(params, key):
    return params.get(key) if isinstance(params, dict) else getattr(params, key, None)


def transitions(client) -> list:
    return [t for p in client.monitor_events if ev(p, "kind") == "transitions" for t in ev(p, "items")]


async def until(pred, timeout=15.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = pred()
        if v:
            return v
        await asyncio.sleep(0.05)
    return pred()


def _get(x, k):
    return x[k] if isinstance(x, dict) else getattr(x, k)


def open_doc(client, tmp_path, text):
    uri = (tmp_path / "tree1.xml").as_uri()
    client.text_document_did_open(lsp.DidOpenTextDocumentParams(
        lsp.TextDocumentItem(uri=uri, language_id="xml", version=1, text=text)))
    return uri


async def test_connect_map_watch_and_break(client: LanguageClient, tmp_path):
    text = (DATA / "tree1.xml").read_text()
    uri = open_doc(client, tmp_path, text)
    port = free_port_pair()
    r = Runner(DATA / "tree1.xml", port)
    try:
        res = await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.monitor.connect", arguments=[{"host": "127.0.0.1", "port": port, "uri": uri}]))
        graph = _get(res, "graph")
        assert _get(graph, "mapped") == 10
        seq = graph["trees"][0]["children"][0]
        w1 = seq["children"][1]
        assert w1["uid"] == 3 and w1["name"] == "w1"
        assert 'name="w1"' in text.splitlines()[w1["range"]["start"]["line"]]
        await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.monitor.breakpoint", arguments=[{"uid": 3, "action": "set"}]))
        r.send("run")
        assert await until(lambda: [p for p in client.monitor_events if ev(p, "kind") == "breakpoint"])
        # the tree waits at the breakpoint; the server still checks documents at once
        client.text_document_did_change(lsp.DidChangeTextDocumentParams(
            lsp.VersionedTextDocumentIdentifier(uri=uri, version=2),
            [lsp.TextDocumentContentChangeWholeDocument(text=text.replace("<Fail/>", "<Fial/>"))]))
        assert await until(lambda: [p for p in client.published if p.version == 2 and p.diagnostics], 10)
        await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.monitor.breakpoint", arguments=[{"uid": 3, "action": "success", "remove": True}]))
        assert r.expect("done") == "done SUCCESS"
        assert await until(lambda: len(transitions(client)) >= len(TREE1) - 1)
        seen = [(ev(t, "uid"), ev(t, "previous"), ev(t, "status")) for t in transitions(client)]
        assert seen[2] == (3, "IDLE", "SUCCESS") and seen[-1] == (1, "SUCCESS", "IDLE")
        bb = await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.monitor.blackboard", arguments=[{}]))
        assert bb["Main"] == {"x": 1}
        out = await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.monitor.disconnect", arguments=[{}]))
        assert out["disconnected"] is True
    finally:
        r.stop()


async def test_no_publisher_is_a_clear_error_and_diagnostics_go_on(client: LanguageClient, tmp_path):
    text = (DATA / "tree1.xml").read_text()
    uri = open_doc(client, tmp_path, text)
    port = free_port_pair()
    task = asyncio.ensure_future(client.workspace_execute_command_async(lsp.ExecuteCommandParams(
        command="treewright.monitor.connect", arguments=[{"host": "127.0.0.1", "port": port, "timeout": 2}])))
    await asyncio.sleep(0.2)
    client.text_document_did_change(lsp.DidChangeTextDocumentParams(
        lsp.VersionedTextDocumentIdentifier(uri=uri, version=2),
        [lsp.TextDocumentContentChangeWholeDocument(text=text.replace("<Fail/>", "<Fial/>"))]))
    assert await until(lambda: [p for p in client.published if p.version == 2 and p.diagnostics], 10)
    assert not task.done()  # diagnostics came while the connect still waited for an answer
    try:
        await task
        raise AssertionError("connect should fail")
    except Exception as e:  # JsonRpcInternalError carries the server's message
        assert "no Groot2 publisher answered" in str(e)


async def test_replay_command_maps_the_log_onto_the_file(client: LanguageClient, tmp_path):
    log = tmp_path / "run.btlog"
    r = Runner(DATA / "tree1.xml", free_port_pair(), log)
    try:
        r.send("run", "done")
    finally:
        r.stop()
    uri = open_doc(client, tmp_path, (DATA / "tree1.xml").read_text())
    res = await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
        command="treewright.replay.open", arguments=[{"path": str(log), "uri": uri}]))
    assert res["source"] == "btlog" and res["graph"]["mapped"] == 10
    assert [(t["uid"], t["previous"], t["status"]) for t in res["transitions"]] == TREE1
    try:
        await client.workspace_execute_command_async(lsp.ExecuteCommandParams(
            command="treewright.replay.open", arguments=[{"path": str(DATA / "tree1.xml")}]))
        raise AssertionError("replay of an XML file should fail")
    except Exception as e:
        assert "neither a BehaviorTree.CPP FileLogger2 log" in str(e)
