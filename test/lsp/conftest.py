"""A real LSP client (pytest-lsp) driving `treewright serve --stdio` in a subprocess."""
from __future__ import annotations

import asyncio
import sys
from pathlib import Path

import pytest_lsp
from lsprotocol import types as lsp
from pytest_lsp import ClientServerConfig, LanguageClient, client_capabilities
from pytest_lsp.client import DEFAULT_CLIENT_FEATURES, default_converter, register_lsp_features

ROOT = Path(__file__).resolve().parents[2]
NAV2 = ROOT / "test" / "data" / "nav2"  # shipped copy, with SOURCE.md and LICENSE
SERVER = [sys.executable, "-m", "treewright", "serve", "--stdio"]


def apply_lsp_edits(text: str, edits: list[lsp.TextEdit]) -> str:
    """Apply LSP edits (UTF-16 positions; these tests use ASCII text) like an editor."""
    lines = text.split("\n")
    starts = [0]
    for ln in lines[:-1]:
        starts.append(starts[-1] + len(ln) + 1)

    def off(p: lsp.Position) -> int:
        if p.line >= len(starts):
            return len(text)
        return min(starts[p.line] + p.character, len(text))

    for e in sorted(edits, key=lambda e: (e.range.start.line, e.range.start.character), reverse=True):
        text = text[:off(e.range.start)] + e.new_text + text[off(e.range.end):]
    return text


class Editor:
    """The client-side copy of open documents: versions, texts, what the server published."""

    def __init__(self, client: LanguageClient):
        self.client = client
        self.texts: dict[str, str] = {}
        self.versions: dict[str, int] = {}
        self.published: list[lsp.PublishDiagnosticsParams] = []
        self.registrations: list[lsp.Registration] = []

    def open(self, uri: str, text: str, language: str = "xml") -> None:
        self.texts[uri] = text
        self.versions[uri] = 1
        self.client.text_document_did_open(lsp.DidOpenTextDocumentParams(
            lsp.TextDocumentItem(uri=uri, language_id=language, version=1, text=text)))

    def replace_all(self, uri: str, text: str) -> int:
        old = self.texts[uri]
        lines = old.split("\n")
        end = lsp.Position(len(lines) - 1, len(lines[-1]))
        return self.change(uri, [lsp.TextEdit(lsp.Range(lsp.Position(0, 0), end), text)])

    def change(self, uri: str, edits: list[lsp.TextEdit]) -> int:
        self.texts[uri] = apply_lsp_edits(self.texts[uri], edits)
        self.versions[uri] += 1
        v = self.versions[uri]
        self.client.text_document_did_change(lsp.DidChangeTextDocumentParams(
            lsp.VersionedTextDocumentIdentifier(uri=uri, version=v),
            [lsp.TextDocumentContentChangePartial(range=e.range, text=e.new_text) for e in edits]))
        return v

    async def diagnostics(self, uri: str, version: int | None = None, timeout: float = 15.0) -> list[lsp.Diagnostic]:
        """The diagnostics published for uri at version (default: the current one)."""
        version = self.versions[uri] if version is None else version
        loop = asyncio.get_running_loop()
        end = loop.time() + timeout
        while loop.time() < end:
            for p in reversed(self.published):
                if p.uri == uri and p.version == version:
                    return list(p.diagnostics)
            await asyncio.sleep(0.01)
        raise AssertionError(f"no diagnostics for {uri} version {version} within {timeout} s; got "
                             f"{[(p.uri, p.version) for p in self.published]}")


def make_client() -> LanguageClient:
    client = LanguageClient(converter_factory=default_converter)
    features = dict(DEFAULT_CLIENT_FEATURES)
    editor = Editor(client)
    client.editor = editor  # type: ignore[attr-defined]
    base_publish = features[lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS]

    def publish(ls, params: lsp.PublishDiagnosticsParams):
        editor.published.append(params)
        base_publish(ls, params)

    def apply_edit(ls, params: lsp.ApplyWorkspaceEditParams):
        for uri, edits in (params.edit.changes or {}).items():
            if uri not in editor.texts:
                return lsp.ApplyWorkspaceEditResult(applied=False, failure_reason=f"{uri} is not open")
            editor.change(uri, list(edits))
        return lsp.ApplyWorkspaceEditResult(applied=True)

    def register_capability(ls, params: lsp.RegistrationParams):
        editor.registrations.extend(params.registrations)  # e.g. the server's file watchers
        return None

    features[lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS] = publish
    features[lsp.WORKSPACE_APPLY_EDIT] = apply_edit
    features[lsp.CLIENT_REGISTER_CAPABILITY] = register_capability
    register_lsp_features(client, features)
    return client


def init_params(root: Path) -> lsp.InitializeParams:
    return lsp.InitializeParams(
        capabilities=client_capabilities("visual-studio-code"),
        root_uri=root.as_uri(),
        workspace_folders=[lsp.WorkspaceFolder(uri=root.as_uri(), name=root.name)],
    )


@pytest_lsp.fixture(config=ClientServerConfig(server_command=SERVER, client_factory=make_client))
async def client(lsp_client: LanguageClient, tmp_path):
    lsp_client.set_configuration({"palettes": []}, section="treewright")
    lsp_client.workspace_root = tmp_path  # type: ignore[attr-defined]
    await lsp_client.initialize_session(init_params(tmp_path))
    yield
    await lsp_client.shutdown_session()
