"""Settings and configuration: initialized, workspace/didChangeConfiguration, workspace/didChangeWatchedFiles.

The settings are checked by ``lsp.settings.check_settings``; a change expands treewright.palettes again
(``lsp.palettes``) and checks every open document again."""
from __future__ import annotations

import asyncio
import logging
import os
from typing import Any

from lsprotocol import types as lsp
from pygls.uris import to_fs_path

from ...taskdir import set_search_path
from ..jobs import set_idle
from ..server import TreewrightServer
from ..settings import DEFAULT_MODEL_IDLE_MIN, check_settings
from .diagnostics import recheck_all, schedule

log = logging.getLogger("treewright.lsp")


async def load_settings(ls: TreewrightServer, initial: Any = None) -> None:
    """Take the settings (initial ones from initializationOptions or a didChangeConfiguration, then
    workspace/configuration), check their types, expand treewright.palettes, and say what was wrong."""
    raw = initial
    if initial is not None:  # usable at once, by checks of documents opened meanwhile
        ls.settings, _ = check_settings(initial)
    caps = ls.client_capabilities
    if caps and caps.workspace and caps.workspace.configuration:
        try:
            res = await asyncio.wait_for(ls.workspace_configuration_async(
                lsp.ConfigurationParams(items=[lsp.ConfigurationItem(section="treewright")])), 10)
            if res and res[0] is not None:
                raw = res[0]
        except Exception as e:
            log.warning("workspace/configuration failed: %s", e)
    if raw is not None:
        ls.settings, problems = check_settings(raw)
    else:
        problems = []
    if problems and problems != ls.setting_problems:
        try:
            ls.window_show_message(lsp.ShowMessageParams(
                lsp.MessageType.Warning, "Treewright: " + " ".join(problems)))
        except Exception:
            log.exception("window/showMessage failed")
    ls.setting_problems = problems
    try:  # the generation worker keeps its model loaded this long between requests
        set_idle("generate_job", 60.0 * float(ls.settings.get("modelIdleMinutes", DEFAULT_MODEL_IDLE_MIN)))
    except Exception:
        log.exception("treewright.modelIdleMinutes not applied")
    try:
        set_search_path(task_folders(ls))
    except Exception:
        log.exception("treewright.tasks not applied")
    ls.palettes.forget()
    try:
        await ls.palettes.refresh()
    except Exception:  # checks expand lazily then, with the same bounds
        log.exception("expanding treewright.palettes failed")


def task_folders(ls: TreewrightServer) -> list[str]:
    """The setting treewright.tasks: folders of tasks (each holding <id>/task.json), relative ones
    taken relative to the workspace folder."""
    folders = ls.settings.get("tasks") or []
    if isinstance(folders, str):
        folders = [folders]
    if not isinstance(folders, list):
        return []
    base = ls.workspace.root_path or os.getcwd()
    return [os.path.join(base, os.path.expanduser(f)) for f in folders if isinstance(f, str) and f.strip()]


async def files_changed(ls: TreewrightServer, changes: list[lsp.FileEvent]) -> None:
    """workspace/didChangeWatchedFiles: expand treewright.palettes again when files come or go, and check
    again the documents that see a changed file (as a palette or an <include>)."""
    paths = set()
    for c in changes:
        p = to_fs_path(c.uri) if c.uri.startswith("file:") else None
        if p:
            paths.add(os.path.realpath(p))
            paths.add(p)
    come_or_go = any(c.type in (lsp.FileChangeType.Created, lsp.FileChangeType.Deleted) for c in changes)
    changed_set = await ls.palettes.refresh() if come_or_go else False
    palettes = ls.palettes.paths()
    if changed_set or paths & palettes:
        recheck_all(ls)
        return
    for uri, st in list(ls.docs.items()):
        if uri in ls.workspace.text_documents and paths & st.include_files:
            schedule(ls, uri)


async def register_file_watchers(ls: TreewrightServer) -> None:
    """Ask the client to send workspace/didChangeWatchedFiles for XML files (palettes, included files)."""
    caps = ls.client_capabilities
    dyn = caps and caps.workspace and caps.workspace.did_change_watched_files and \
        caps.workspace.did_change_watched_files.dynamic_registration
    if not dyn:
        return
    try:
        await asyncio.wait_for(ls.client_register_capability_async(lsp.RegistrationParams([lsp.Registration(
            id="treewright-watch-xml", method=lsp.WORKSPACE_DID_CHANGE_WATCHED_FILES,
            register_options=lsp.DidChangeWatchedFilesRegistrationOptions(
                watchers=[lsp.FileSystemWatcher(glob_pattern="**/*.xml")]))])), 10)
    except Exception as e:
        log.warning("file watching not available: %s", e)


# ---- handlers ----------------------------------------------------------------------------------------

async def initialized(ls: TreewrightServer, params: lsp.InitializedParams):
    opts = ls.protocol.initialization_options if hasattr(ls.protocol, "initialization_options") else None
    initial = opts.get("settings") if isinstance(opts, dict) else None
    await load_settings(ls, initial)
    recheck_all(ls)
    asyncio.ensure_future(register_file_watchers(ls))


async def did_change_configuration(ls: TreewrightServer, params: lsp.DidChangeConfigurationParams):
    s = params.settings
    await load_settings(ls, s.get("treewright") if isinstance(s, dict) else None)
    recheck_all(ls)


async def did_change_watched_files(ls: TreewrightServer, params: lsp.DidChangeWatchedFilesParams):
    await files_changed(ls, list(params.changes or []))


def register(server: TreewrightServer) -> None:
    server.feature(lsp.INITIALIZED)(initialized)
    server.feature(lsp.WORKSPACE_DID_CHANGE_CONFIGURATION)(did_change_configuration)
    server.feature(lsp.WORKSPACE_DID_CHANGE_WATCHED_FILES)(did_change_watched_files)
