"""The LSP features of the Treewright server, one module each: ``register(server)`` registers its handlers,
which translate LSP types to the core's calls (``check``, ``fix``, ``ide``) and the results back."""
from __future__ import annotations

from . import (code_actions, completion, configuration, definition, diagnostics, generate, hover, live, shutdown,
               simulate, symbols, tree_graph)

#: in the order create_server registers them
FEATURES = (configuration, shutdown, diagnostics, tree_graph, code_actions, completion, hover, symbols, definition,
            generate, simulate, live)

__all__ = ["FEATURES"]
