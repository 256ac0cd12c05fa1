"""Long requests through the server: simulate and generate run in a worker process with
$/progress, publish their results, and can be cancelled; diagnostics stay fast meanwhile."""
from __future__ import annotations

import asyncio
import sys
import time
from pathlib import Path

import pytest
from lsprotocol import types as lsp
from pygls.exceptions import JsonRpcException
from pytest_lsp import LanguageClient

from conftest import ROOT

sys.path.insert(0, str(ROOT / "test" / "gen"))
from tiny import build_tiny_model  # noqa: E402  (the generation tests' offline tiny model)

NAV = """<!-- treewright-task: t1-navigation -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <MoveTo x="0" y="0"/>
      <MoveTo x="200" y="3"/>
    </Sequence>
  </BehaviorTree>
</root>
"""
# runs until the task's time budget: long enough to cancel
FOREVER = NAV.replace('<MoveTo x="200" y="3"/>', '<KeepRunningUntilFailure><MoveTo x="0" y="0"/></KeepRunningUntilFailure>')


def _cmd(client, command, arg):
    return client.workspace_execute_command_async(lsp.ExecuteCommandParams(command=command, arguments=[arg]))


def _kinds(client):
    return [type(v).__name__ for reports in client.progress_reports.values() for v in reports]


async def test_simulate_reports_progress_and_failed_nodes(client: LanguageClient):
    ed = client.editor
    uri = (client.workspace_root / "nav.xml").as_uri()
    ed.open(uri, NAV)
    await ed.diagnostics(uri)
    res = await _cmd(client, "treewright.simulate", {"uri": uri, "seeds": [1], "reportDir": str(client.workspace_root / "r")})
    assert res["passed"] is False and res["task"] == "t1-navigation"
    kinds = _kinds(client)
    assert kinds[0] == "WorkDoneProgressBegin" and "WorkDoneProgressReport" in kinds and kinds[-1] == "WorkDoneProgressEnd"
    for _ in range(200):
        latest = [p for p in ed.published if p.uri == uri][-1]
        sim = [d for d in latest.diagnostics if d.code == "simulation"]
        if sim:
            break
        await asyncio.sleep(0.01)
    assert len(sim) == 1 and sim[0].severity == lsp.DiagnosticSeverity.Information
    assert sim[0].range.start == lsp.Position(5, 7) and "unreachable" in sim[0].message
    # the next edit drops the simulation's findings (their lines may have moved)
    v = ed.replace_all(uri, NAV.replace('x="200"', 'x="2"'))
    assert not [d for d in await ed.diagnostics(uri, v) if d.code == "simulation"]


async def test_simulate_runs_the_trees_of_included_files(client: LanguageClient):
    """The editor's simulate resolves <include> against the document's folder, as check and the CLI do:
    a main tree that lives in an included file runs (it reaches (0, 0) and fails at (200, 3))."""
    ed = client.editor
    inc = client.workspace_root / "parts.xml"
    inc.write_text(NAV.split("\n", 1)[1].replace('main_tree_to_execute="MainTree"', ""))
    uri = (client.workspace_root / "main.xml").as_uri()
    ed.open(uri, '<!-- treewright-task: t1-navigation -->\n<root BTCPP_format="4" main_tree_to_execute="MainTree">\n'
                 '  <include path="parts.xml"/>\n</root>\n')
    await ed.diagnostics(uri)
    res = await _cmd(client, "treewright.simulate", {"uri": uri, "seeds": [1]})
    assert res["passed"] is False and not res.get("invalid"), res.get("reason")
    assert "unreachable" in res["seeds"][0]["reason"] or "(200, 3)" in res["seeds"][0]["reason"], res["seeds"][0]


async def test_a_task_comment_naming_a_path_is_not_a_task(client: LanguageClient):
    ed = client.editor
    uri = (client.workspace_root / "climb.xml").as_uri()
    ed.open(uri, NAV.replace("t1-navigation", "../tasks/t1-navigation"))
    res = await _cmd(client, "treewright.simulate", {"uri": uri})
    assert res["needTask"] is True


async def test_simulate_asks_for_a_task(client: LanguageClient):
    ed = client.editor
    uri = (client.workspace_root / "plain.xml").as_uri()
    ed.open(uri, NAV.split("\n", 1)[1])
    res = await _cmd(client, "treewright.simulate", {"uri": uri})
    assert res["needTask"] is True and "t1-navigation" in res["tasks"]


async def test_cancel_a_simulation_and_diagnostics_stay_fast(client: LanguageClient):
    ed = client.editor
    uri = (client.workspace_root / "forever.xml").as_uri()
    ed.open(uri, FOREVER)
    await ed.diagnostics(uri)
    job = asyncio.ensure_future(_cmd(client, "treewright.simulate", {"uri": uri, "seeds": [1, 2, 3]}))
    for _ in range(3000):  # wait until the job reports progress
        if "WorkDoneProgressReport" in _kinds(client):
            break
        await asyncio.sleep(0.01)
    assert "WorkDoneProgressReport" in _kinds(client)
    # while it runs, an edit is checked and published promptly
    other = (client.workspace_root / "other.xml").as_uri()
    t0 = time.perf_counter()
    ed.open(other, NAV.replace("treewright-task", "note"))
    await ed.diagnostics(other, timeout=5)
    assert time.perf_counter() - t0 < 2.0
    assert not job.done()
    token = next(iter(client.progress_reports))
    t0 = time.perf_counter()
    client.window_work_done_progress_cancel(lsp.WorkDoneProgressCancelParams(token=token))
    with pytest.raises(JsonRpcException, match="cancelled"):
        await asyncio.wait_for(job, 15)
    assert time.perf_counter() - t0 < 10
    assert _kinds(client)[-1] == "WorkDoneProgressEnd"


@pytest.fixture(scope="module")
def tiny_model(tmp_path_factory) -> Path:
    return build_tiny_model(tmp_path_factory.mktemp("tiny") / "tiny-llama")


async def test_generate_inserts_below_the_comment(client: LanguageClient, tiny_model: Path):
    ed = client.editor
    uri = (client.workspace_root / "gen.xml").as_uri()
    tail = ('  <BehaviorTree ID="Old">\n    <AlwaysSuccess/>\n  </BehaviorTree>\n'
            '  <TreeNodesModel>\n    <Action ID="GoTo"><input_port name="place"/></Action>\n  </TreeNodesModel>\n</root>\n')
    text = '<root BTCPP_format="4">\n  <!-- Generate: visit the kitchen, then the door -->\n' + tail
    ed.open(uri, text)
    await ed.diagnostics(uri)
    res = await _cmd(client, "treewright.generate", {
        "uri": uri, "position": {"line": 1, "character": 10},
        "options": {"model": str(tiny_model), "max_new_tokens": 120, "repair": 0, "time_budget_s": 120}})
    assert res["description"] == "visit the kitchen, then the door"
    new = ed.texts[uri]
    assert ed.versions[uri] == 2  # one WorkspaceEdit
    head = '<root BTCPP_format="4">\n  <!-- Generate: visit the kitchen, then the door -->\n'
    assert new.startswith(head) and new.endswith(tail) and len(new) > len(text)
    inserted = new[len(head):len(new) - len(tail)]
    assert inserted.startswith("  <") and inserted.endswith("\n"), inserted  # indented like the comment
    from treewright.gen.api import DEFAULT_SAMPLES

    # 8 decoded candidates and the rule-based draft ("visit ..." mentions GoTo)
    assert DEFAULT_SAMPLES == 8 and res["attempts"] == DEFAULT_SAMPLES + 1 and isinstance(res["ok"], bool) and "GoTo" in res["palette_nodes"]
    # the editor's Generate uses generate's default (8 candidates, one batch) and says which won and why
    assert res["selection"]["of"] == DEFAULT_SAMPLES and "candidate" in res["selection"]["reason"]
    kinds = _kinds(client)
    assert kinds[0] == "WorkDoneProgressBegin" and kinds[-1] == "WorkDoneProgressEnd"


async def test_generate_needs_a_description(client: LanguageClient):
    ed = client.editor
    uri = (client.workspace_root / "empty.xml").as_uri()
    ed.open(uri, '<root BTCPP_format="4">\n</root>\n')
    res = await _cmd(client, "treewright.generate", {"uri": uri, "position": {"line": 1, "character": 0}})
    assert res == {"needDescription": True}


async def test_cancel_request_stops_the_job(client: LanguageClient):
    """$/cancelRequest (what an editor sends when the user abandons the request) stops the worker."""
    ed = client.editor
    uri = (client.workspace_root / "forever.xml").as_uri()
    ed.open(uri, FOREVER)
    await ed.diagnostics(uri)
    params = lsp.ExecuteCommandParams(command="treewright.simulate", arguments=[{"uri": uri, "seeds": [1, 2, 3]}])
    job = asyncio.ensure_future(client.protocol.send_request_async(lsp.WORKSPACE_EXECUTE_COMMAND, params, msg_id="sim-1"))
    for _ in range(3000):
        if "WorkDoneProgressReport" in _kinds(client):
            break
        await asyncio.sleep(0.01)
    t0 = time.perf_counter()
    client.protocol.notify(lsp.CANCEL_REQUEST, lsp.CancelParams(id="sim-1"))
    with pytest.raises(JsonRpcException):
        await asyncio.wait_for(job, 15)
    ends = []
    for _ in range(1500):
        ends = [v for reports in client.progress_reports.values() for v in reports if type(v).__name__ == "WorkDoneProgressEnd"]
        if ends:
            break
        await asyncio.sleep(0.01)
    assert ends and ends[-1].message == "cancelled" and time.perf_counter() - t0 < 10
    # the worker is free again: a new job runs to its end
    ed.replace_all(uri, NAV)
    res = await _cmd(client, "treewright.simulate", {"uri": uri, "seeds": [1]})
    assert res["passed"] is False
