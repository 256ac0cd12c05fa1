"""`treewright check`, `treewright fix` and `treewright schema`: argv/stdout around treewright.check and
treewright.fix."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .. import atomic
from ..bt import source
from ..bt import version as BTV
from ..bt.palette import Palette, PaletteError
from ..bt.palette import resolve as resolve_palette
from ..bt.project import Project
from ..bt.text import TextIndex
from ..bt.xsd import write_xsd
from ..check import Severity, check_source
from ..errors import UsageError
from ..fix import fix_all
from ..lint.github import annotation
from ..lint.sarif import sarif_log
from ..taskdir import task_palette


def add_palette_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--palette",
        action="append",
        default=[],
        metavar="FILE",
        help="TreeNodesModel file (as Groot2 writes) declaring your nodes and ports; repeat for several",
    )
    p.add_argument("--task", metavar="ID|DIR", help="use the palette of a Treewright task: an id (see tasks/, "
                                                 "TREEWRIGHT_TASKS), e.g. t1-navigation, or a folder holding task.json")
    p.add_argument("--btcpp-version", metavar="X.Y[.Z]", default=None,
                   help=f"the BehaviorTree.CPP release whose rules apply (default {BTV.label(BTV.DEFAULT)}; e.g. 4.6.2)")


def palette_from_args(args) -> Palette:
    """--palette FILE... and --task's palette (bt.palette.resolve); its warnings go to stderr."""
    files = list(args.palette)
    if getattr(args, "task", None):
        try:
            files.append(str(task_palette(args.task)))
        except KeyError as e:
            raise UsageError(e.args[0]) from e
    try:
        version = BTV.parse(getattr(args, "btcpp_version", None))
    except ValueError as e:
        raise UsageError(str(e)) from e
    try:
        palette, warnings = resolve_palette(files, version=version)
    except PaletteError as e:
        raise UsageError(str(e)) from e
    for w in warnings:
        print(f"treewright: warning: {w}", file=sys.stderr)
    return palette


def read_input(path: str):
    """The file (or standard input for '-') as a treewright.bt.source.Source."""
    try:
        data = sys.stdin.buffer.read() if path == "-" else Path(path).read_bytes()
    except OSError as e:
        raise UsageError(f"cannot read {path}: {e.strerror or e}") from e
    return source.decode(data)


def register(sub) -> None:
    p = sub.add_parser(
        "check",
        help="report every problem BehaviorTree.CPP would raise, with line and column",
        description=(
            "Check BehaviorTree.CPP XML files against BT.CPP 4's rules (v3 files against v3's), the built-in nodes and "
            "your palettes. Exit 0: no errors; 1: errors found; 2: usage or I/O error. Codes are listed in README.md."
        ),
    )
    add_palette_args(p)
    p.add_argument("--separately", action="store_true",
                   help="check each FILE as if BehaviorTree.CPP loaded it alone (by default, files given together "
                        "are one project: their trees are registered together, as Nav2's bt_search_directories)")
    p.add_argument("--format", choices=("text", "json", "sarif", "github"), default="text",
                   help="text (default), json (one JSON list), sarif (a SARIF 2.1.0 log, for code scanning) or "
                        "github (GitHub Actions annotations)")
    p.add_argument("files", nargs="+", metavar="FILE", help="XML files to check ('-' reads standard input)")
    p.set_defaults(func=run_check)

    f = sub.add_parser(
        "fix",
        help="apply fix-all and print (or write) the result",
        description=(
            "Apply the static analyzer's fixes until nothing is left to fix, keeping comments and layout. "
            "Profiles: safe (default: renames, v3->v4 migration, root attributes), paper (BTGenBot's static analysis: "
            "drop undeclared ports, unknown nodes, empty controls), aggressive (safe, then paper). "
            "Exit 0 when no error remains, 1 otherwise, 2 on usage or I/O error."
        ),
    )
    add_palette_args(f)
    out = f.add_mutually_exclusive_group()
    out.add_argument("--write", action="store_true", help="rewrite FILE in place")
    out.add_argument("-o", "--output", metavar="OUT", help="write the result to OUT")
    f.add_argument("--profile", choices=("safe", "paper", "aggressive"), default="safe", help="which fixes to apply")
    f.add_argument("--only", metavar="CODES", help="comma-separated diagnostic codes to fix, e.g. BT030,BT100")
    f.add_argument("file", metavar="FILE")
    f.set_defaults(func=run_fix)

    s = sub.add_parser(
        "schema",
        help="write an XSD for the built-ins and your palettes (for other XML tools)",
        description="Write an XML Schema of the compact form for the built-in nodes and the given palettes, "
        "as BehaviorTree.CPP's writeTreeXSD does, so tools like Red Hat's XML extension can validate too.",
    )
    add_palette_args(s)
    s.add_argument("-o", "--output", metavar="FILE.xsd", required=True)
    s.set_defaults(func=run_schema)


def _text_line(file: str, d: dict) -> str:
    line = f"{file}:{d['line']}:{d['column']}: {d['severity']} {d['code']}: {d['message']}"
    if d["fixes"]:
        line += "\n    fix: " + " | ".join(d["fixes"])
    return line


def run_check(args) -> int:
    palette = palette_from_args(args)
    texts = [(f, read_input(f)) for f in args.files]  # read all first: I/O errors exit 2 before output
    files = [f for f in args.files if f != "-"]
    # files given together are one project: one factory registers them all (a SubTree may call a sibling's
    # tree, and the program picks the tree by ID); --separately checks each as if loaded alone
    project = Project.from_files(files) if len(files) > 1 and not getattr(args, "separately", False) else None
    all_out = []
    errors = 0
    for name, src in texts:
        path = None if name == "-" else name
        doc, diags = check_source(src, palette, path=path, project=project.without(path) if project else None)
        for d in diags:
            errors += d.severity == Severity.ERROR
            all_out.append(d.to_dict(doc.parsed.index, name))
    if args.format == "json":
        json.dump(all_out, sys.stdout, indent=1)
        sys.stdout.write("\n")
    elif args.format == "sarif":
        json.dump(sarif_log(all_out), sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        for d in all_out:
            print(annotation(d) if args.format == "github" else _text_line(d["file"], d))
        n = len(all_out)
        sys.stdout.flush()
        print(f"{len(texts)} file{'s' if len(texts) != 1 else ''}: {errors} error{'s' if errors != 1 else ''}, "
              f"{n - errors} other finding{'s' if n - errors != 1 else ''}", file=sys.stderr)
    return 1 if errors else 0


def run_fix(args) -> int:
    palette = palette_from_args(args)
    src = read_input(args.file)
    only = [c.strip() for c in args.only.split(",") if c.strip()] if args.only else None
    result = fix_all(src.text, palette, profile=args.profile, only=only, path=None if args.file == "-" else args.file)
    text, encoding, applied = result.text, src.encoding, list(result.applied)
    if src.problem:  # BT003: BehaviorTree.CPP reads UTF-8 only; re-encoding loses nothing
        text = source.as_utf8(text)
        encoding = "utf-8"
        applied.insert(0, "BT003: Save as UTF-8")
    elif src.declared:  # BT001: the declaration names no encoding the file is in; it was read as UTF-8
        text = source.as_utf8(text)
        applied.insert(0, 'BT001: Declare encoding="UTF-8"')
    if text == src.text and src.raw is not None:
        data = src.raw  # nothing fixed: the very bytes read, whatever the encoding does on the way back
    else:
        data = source.encode(text, encoding)  # the file's bytes, where no fix changed them
    target = args.file if args.write else args.output
    if target and target != "-":
        if not (args.write and data == src.raw):  # --write with nothing to change leaves the file alone
            _write_file(target, data)
    else:
        sys.stdout.flush()
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
    counts: dict[str, int] = {}
    for t in applied:  # one line per kind of fix, in the order first applied
        counts[t] = counts.get(t, 0) + 1
    for t, n in counts.items():
        print(f"fixed {t}" + (f" (x{n})" if n > 1 else ""), file=sys.stderr)
    idx = TextIndex(result.text)
    for d in result.diagnostics:
        print("left: " + _text_line(args.file, d.to_dict(idx)), file=sys.stderr)
    return 1 if result.errors else 0


def _write_file(target: str, data: bytes) -> None:
    """Write a whole file atomically (the original stays intact if the write fails); I/O errors exit 2."""
    try:
        atomic.write_bytes(target, data)
    except OSError as e:
        raise UsageError(f"cannot write {target}: {e.strerror or e}") from e


def run_schema(args) -> int:
    palette = palette_from_args(args)
    _write_file(args.output, write_xsd(palette).encode("utf-8"))
    print(f"wrote {args.output} ({len(palette.nodes)} node types)", file=sys.stderr)
    return 0
