"""Each LSP feature is one module of treewright.lsp.features exposing register(server); create_server builds
the server and calls each register, nothing more (issue 11)."""
import importlib
import inspect
import pkgutil

from lsprotocol import types as lsp

from treewright.lsp import features
from treewright.lsp import protocol as P
from treewright.lsp.features import FEATURES
from treewright.lsp.handlers import create_server
from treewright.lsp.server import TreewrightServer

HELPERS = {"common"}  # shared by the features, registers nothing


def _feature_names() -> list[str]:
    return sorted(m.name for m in pkgutil.iter_modules(features.__path__) if m.name not in HELPERS)


def test_every_feature_module_has_register_and_create_server_calls_it():
    assert sorted(m.__name__.rsplit(".", 1)[1] for m in FEATURES) == _feature_names()
    for name in _feature_names():
        mod = importlib.import_module(f"treewright.lsp.features.{name}")
        server = TreewrightServer()
        mod.register(server)
        fm = server.protocol.fm
        assert fm.features or fm.commands, f"{name}.register registers nothing"


def test_create_server_is_short():
    src = inspect.getsource(create_server)
    assert len(src.splitlines()) <= 8 and "@" not in src, src  # no handler written inside it


def test_the_server_registers_these_lsp_methods():
    fm = create_server().protocol.fm
    assert set(fm.features) == {
        lsp.INITIALIZED, lsp.SHUTDOWN, lsp.WORKSPACE_DID_CHANGE_CONFIGURATION, lsp.WORKSPACE_DID_CHANGE_WATCHED_FILES,
        lsp.TEXT_DOCUMENT_DID_OPEN, lsp.TEXT_DOCUMENT_DID_CHANGE, lsp.TEXT_DOCUMENT_DID_CLOSE,
        lsp.TEXT_DOCUMENT_CODE_ACTION, lsp.TEXT_DOCUMENT_COMPLETION, lsp.TEXT_DOCUMENT_HOVER,
        lsp.TEXT_DOCUMENT_DOCUMENT_SYMBOL, lsp.TEXT_DOCUMENT_DEFINITION}
    assert set(fm.commands) == set(P.SERVER_COMMANDS.values())
