"""`treewright serve --stdio`: the language server for editors."""
from __future__ import annotations

import logging
import os
import sys


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "serve", help="run the language server (LSP over stdio) for VS Code, Neovim and other editors",
        description="Run the Treewright language server. Editors start it as `treewright serve --stdio` "
                    "(or `python -m treewright serve --stdio`).")
    p.add_argument("--stdio", action="store_true", help="talk LSP over stdin/stdout (the default and only transport)")
    p.add_argument("--debounce-ms", type=float, default=0.0,
                   help="wait this long after an edit before checking (default 0: edits that arrive while a check "
                        "runs are coalesced into the next check anyway)")
    p.add_argument("--log-level", default="WARNING", choices=["DEBUG", "INFO", "WARNING", "ERROR"],
                   help="log level of messages written to stderr (the editor's output channel)")
    p.set_defaults(func=run)


def run(args) -> int:
    logging.basicConfig(stream=sys.stderr, level=getattr(logging, args.log_level),
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
    # pygls and the server's modules load only for `serve` (about 0.7 s), not for every other command
    from ..lsp.handlers import create_server
    from ..lsp.hygiene import serve
    from ..lsp.jobs import stop_all

    server = create_server(debounce=max(0.0, args.debounce_ms) / 1000.0)
    code = serve(server, sys.stdin.buffer, sys.stdout.buffer)
    # exit now: a check still running (a slow file system) or a blocked read must not keep the process
    # alive once the client asked it to go (LSP: 0 after shutdown, else 1; 1 on a broken stream)
    try:
        stop_all()
    finally:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        logging.shutdown()
        os._exit(code)
    return code  # pragma: no cover
