"""`treewright check --format sarif`: one SARIF 2.1.0 log (OASIS standard; what GitHub code scanning reads).

One run, Treewright as its tool with every diagnostic code as a rule (name, description, help text, default
level), and one result per finding with the file (a URI relative to the working directory, under the base id
%SRCROOT%, when the file is inside it), its 1-based start and end line and column, the message and the
titles of the fixes Treewright offers.
"""
from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import quote

from .. import __version__
from .rules import RULES, Rule

SCHEMA_URI = "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json"
SRCROOT = "%SRCROOT%"
#: Treewright's severities -> SARIF levels
LEVEL = {"error": "error", "warning": "warning", "information": "note", "hint": "note"}


def _plain(markdown: str) -> str:
    return markdown.replace("`", "")


def default_level(rule: Rule) -> str:
    """The level of the rule's first severity in its description ('[error; warning when ...]' -> error)."""
    m = re.search(r"\[(error|warning|information|hint)", rule.what)
    return LEVEL[m.group(1)] if m else "warning"


def _rule(rule: Rule) -> dict:
    what = rule.what[0].upper() + rule.what[1:]
    fixes = f" Fixes: {rule.fixes}." if rule.fixes else ""
    return {
        "id": rule.code,
        "name": rule.name,
        "shortDescription": {"text": _plain(what)},
        "fullDescription": {"text": _plain(what + "." + fixes)},
        "help": {
            "text": _plain(what + "." + fixes) + " The message of each finding says what to do; treewright fix FILE "
                                                  "applies the safe fixes, the editor offers every fix as a quick fix.",
            "markdown": f"**{rule.code} {rule.name}**: {what}.{fixes}\n\nThe message of each finding says what to do; "
                        "`treewright fix FILE` applies the safe fixes, the editor offers every fix as a quick fix.",
        },
        "defaultConfiguration": {"level": default_level(rule)},
        "properties": {"tags": ["behaviortree", "BehaviorTree.CPP"]},
    }


def artifact_location(file: str, cwd: Path | None = None) -> dict:
    """A file as SARIF names it: relative to the working directory (%SRCROOT%) when inside it, else a file URI."""
    if file == "-":
        return {"uri": "stdin"}
    cwd = (cwd or Path.cwd()).resolve()
    p = Path(file)
    full = (cwd / p).resolve() if not p.is_absolute() else p.resolve()
    try:
        return {"uri": quote(full.relative_to(cwd).as_posix()), "uriBaseId": SRCROOT}
    except ValueError:
        return {"uri": full.as_uri()}


def sarif_log(findings: list[dict], cwd: Path | None = None) -> dict:
    """The SARIF log of ``findings`` (dicts with file, line, column, end_line, end_column, severity, code,
    message, fixes)."""
    rules = dict(RULES)
    for f in findings:  # a code without a table entry still gets a rule (results must name one)
        rules.setdefault(f["code"], Rule(f["code"], f["code"], "Treewright diagnostic [warning]"))
    index = {code: i for i, code in enumerate(rules)}
    results = []
    for f in findings:
        res = {
            "ruleId": f["code"],
            "ruleIndex": index[f["code"]],
            "level": LEVEL.get(f["severity"], "warning"),
            "message": {"text": f["message"]},
            "locations": [{"physicalLocation": {
                "artifactLocation": artifact_location(f["file"], cwd),
                "region": {"startLine": f["line"], "startColumn": f["column"],
                           "endLine": f["end_line"], "endColumn": f["end_column"]},
            }}],
        }
        if f.get("fixes"):
            res["properties"] = {"fixes": list(f["fixes"])}
        results.append(res)
    base = (cwd or Path.cwd()).resolve().as_uri().rstrip("/") + "/"
    return {
        "$schema": SCHEMA_URI,
        "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {"name": "Treewright", "version": __version__, "semanticVersion": __version__,
                                "rules": [_rule(r) for r in rules.values()]}},
            "originalUriBaseIds": {SRCROOT: {"uri": base}},
            "columnKind": "unicodeCodePoints",
            "results": results,
        }],
    }
