"""`treewright check --format github`: one GitHub Actions workflow command per finding
(`::error file=F,line=L,col=C,endLine=L2,endColumn=C2,title=BT030::message`), which the runner shows as an
annotation on the line of the pull request's diff. Errors are `error`, warnings `warning`, the rest `notice`."""
from __future__ import annotations

COMMAND = {"error": "error", "warning": "warning", "information": "notice", "hint": "notice"}


def _data(s: str) -> str:
    """The message part, escaped as the runner reads it (%, CR, LF)."""
    return s.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _prop(s: str) -> str:
    """A property value, escaped as the runner reads it (also ':' and ',')."""
    return _data(s).replace(":", "%3A").replace(",", "%2C")


def annotation(f: dict) -> str:
    props = [f"file={_prop(f['file'])}", f"line={f['line']}", f"col={f['column']}"]
    if f["end_line"] == f["line"]:  # the runner takes an end column only on the same line
        props += [f"endLine={f['end_line']}", f"endColumn={f['end_column']}"]
    else:
        props.append(f"endLine={f['end_line']}")
    props.append(f"title={_prop(f['code'])}")
    text = f["message"] + (f" (fix: {' | '.join(f['fixes'])})" if f.get("fixes") else "")
    return f"::{COMMAND.get(f['severity'], 'warning')} {','.join(props)}::{_data(text)}"


def annotations(findings: list[dict]) -> list[str]:
    return [annotation(f) for f in findings]
