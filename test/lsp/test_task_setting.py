"""The setting treewright.tasks: more folders of tasks, for the task comment's palette, the task list
and Simulate tree (which runs in a worker process, so the folders must reach it too)."""
from __future__ import annotations

import asyncio
import shutil

from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

from conftest import ROOT


def _cmd(client, command, arg=None):
    return client.workspace_execute_command_async(
        lsp.ExecuteCommandParams(command=command, arguments=[arg if arg is not None else {}]))


async def test_tasks_setting_adds_task_folders(client: LanguageClient):
    ws = client.workspace_root
    shutil.copytree(ROOT / "tasks" / "t1-navigation", ws / "mytasks" / "ws-nav")
    assert "ws-nav" not in await _cmd(client, "treewright.server.tasks")
    client.set_configuration({"palettes": [], "tasks": ["mytasks"]}, section="treewright")  # relative to the workspace
    client.workspace_did_change_configuration(lsp.DidChangeConfigurationParams(settings=None))
    for _ in range(500):
        ids = await _cmd(client, "treewright.server.tasks")
        if "ws-nav" in ids:
            break
        await asyncio.sleep(0.01)
    assert "ws-nav" in ids and "t1-navigation" in ids
    ed = client.editor
    text = "<!-- treewright-task: ws-nav -->\n" + (ROOT / "tasks" / "t1-navigation" / "reference.xml").read_text()
    uri = (ws / "nav.xml").as_uri()
    ed.open(uri, text)
    assert not [d for d in await ed.diagnostics(uri) if d.code == "BT030"]  # MoveTo: from ws-nav's palette
    res = await _cmd(client, "treewright.simulate", {"uri": uri, "seeds": [1]})
    assert res["passed"] is True and res["task"] == "ws-nav"
