"""The `treewright` command line: the top layer, over every core package (README, Architecture).

Each front end is a module of this package (check, lsp, gen, sim, eval, monitor) that registers its
subcommands; every subcommand calls the same core functions the language server uses. The core never
imports this package: it raises treewright.errors.UsageError (re-exported here) or its own errors."""
from __future__ import annotations

import argparse
import errno
import importlib
import math
import os
import sys

from .. import __version__
from ..errors import UsageError  # re-exported: front ends raise treewright.cli.UsageError
from ..extras import install_hint, needed_extra, require

#: modules that contribute subcommands through register(subparsers), each the front end of the core
#: package of its name (cli/check.py of treewright.check, ...)
COMMAND_MODULES = [
    "treewright.cli.check",
    "treewright.cli.lsp",
    "treewright.cli.gen",
    "treewright.cli.sim",
    "treewright.cli.eval",
    "treewright.cli.monitor",
]
#: commands that need an optional extra (server/pyproject.toml); checked before the command runs
COMMAND_EXTRAS = {"simulate": "sim", "generate": "gen", "train": "gen", "eval": "gen"}


def positive_seconds(value: str) -> float:
    """argparse type of every --time-budget: a finite number of seconds above 0 (nan or inf would
    never stop a run, 0 or less would never start one)."""
    try:
        v = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r} is not a number of seconds") from None
    if not math.isfinite(v) or v <= 0:
        raise argparse.ArgumentTypeError(f"{value!r}: give a positive, finite number of seconds")
    return v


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
            core = "treewright." + name.rsplit(".", 1)[1]
            if e.name and (name.startswith(e.name) or core.startswith(e.name)):
                continue  # front end, or the core package it fronts, not present in this build
            raise
        mod.register(sub)
    return parser


class _Marked:
    """Standard output (or its .buffer) as the commands see it: an OSError raised while writing to it is
    marked, so main() can tell a full disk or a closed pipe on stdout from any other error."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, data):
        try:
            return self._stream.write(data)
        except OSError as e:
            e.treewright_stdout = True
            raise

    def flush(self):
        try:
            return self._stream.flush()
        except OSError as e:
            e.treewright_stdout = True
            raise

    @property
    def buffer(self):
        return _Marked(self._stream.buffer)

    def __getattr__(self, name):
        return getattr(self._stream, name)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    stdout = sys.stdout
    if args.command != "serve":  # the language server owns its stdout (the LSP channel)
        sys.stdout = _Marked(stdout)
    try:
        if args.command in COMMAND_EXTRAS and not getattr(args, "report_only", False):
            require(COMMAND_EXTRAS[args.command])
        rc = int(args.func(args) or 0)
        sys.stdout.flush()  # here, where a failing write can still be reported
        return rc
    except UsageError as e:
        print(f"treewright {args.command}: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except ModuleNotFoundError as e:
        missing = needed_extra(e)
        if missing is None:
            raise
        print(f"treewright {args.command}: {install_hint(*missing)}", file=sys.stderr)
        return 2
    except OSError as e:
        if not getattr(e, "treewright_stdout", False):
            raise
        return _output_failed(args.command, e, stdout)
    finally:
        sys.stdout = stdout


def _output_failed(command: str, e: OSError, stdout) -> int:
    """The exit code after an error writing standard output.

    A reader that stops early (`treewright check ... | head -1`) closes the pipe: exit quietly, with the
    status a shell shows for a program stopped by SIGPIPE (141). A full device (`> /dev/full`), a quota or
    an I/O error: say so in one line and exit 2. Either way standard output then points at /dev/null, so
    the interpreter's last flush cannot fail again with a traceback."""
    if isinstance(e, BrokenPipeError) or e.errno == errno.EPIPE:
        rc = 141
    else:
        print(f"treewright {command}: cannot write to standard output: {e.strerror or e}", file=sys.stderr)
        rc = 2
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass
    return rc
