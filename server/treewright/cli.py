"""The `treewright` command line. Each front end registers its subcommands here;
every subcommand calls the same core functions the language server uses."""
from __future__ import annotations

import argparse
import importlib
import sys

from . import __version__

#: modules that contribute subcommands through register(subparsers)
COMMAND_MODULES = [
    "treewright.check.command",
    "treewright.lsp.command",
    "treewright.gen.command",
    "treewright.sim.command",
    "treewright.eval.command",
]


from .errors import UsageError  # noqa: E402  (re-exported: front ends raise treewright.cli.UsageError)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="treewright",
        description=(
            "Tools for BehaviorTree.CPP XML: check a tree against BT.CPP's rules and node palettes, "
            "fix it, generate one from a description, simulate it against a task, or serve the editor."
        ),
        epilog="Run `treewright COMMAND --help` for each command's options. Exit codes: 0 ok, 1 problems found, 2 usage or I/O error.",
    )
    parser.add_argument("--version", action="version", version=f"treewright {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as e:
            if e.name and name.startswith(e.name):
                continue  # front end not present in this build
            raise
        mod.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except UsageError as e:
        print(f"treewright {args.command}: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
