"""The Treewright language server with its features: each module of ``lsp.features`` registers its own."""
from __future__ import annotations

from .features import FEATURES
from .server import TreewrightServer


def create_server(debounce: float = 0.0) -> TreewrightServer:
    server = TreewrightServer(debounce=debounce)
    for feature in FEATURES:
        feature.register(server)
    return server
