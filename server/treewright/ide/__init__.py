"""Editor features with BehaviorTree.CPP knowledge (completion, hover, outline, definitions, tree
graph), over plain offsets. The language server in ``treewright.lsp`` only translates to LSP."""
from .features import (Completion, CursorContext, Symbol, complete, cursor_context, definition, generate_comment,
                       hover, symbols, task_comment, tree_graph)
from .snapshot import KeyUse, Snapshot

__all__ = ["Completion", "CursorContext", "KeyUse", "Snapshot", "Symbol", "complete", "cursor_context", "definition",
           "generate_comment", "hover", "symbols", "task_comment", "tree_graph"]
