"""What the validator reports: diagnostics with ranges and the fixes that mend them."""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum

from ..bt.text import Span, TextEdit, TextIndex


class Severity(IntEnum):
    ERROR = 1
    WARNING = 2
    INFORMATION = 3
    HINT = 4

    @property
    def label(self) -> str:
        return self.name.lower()


@dataclass
class Fix:
    """A named list of minimal text edits.

    ``safe`` fixes keep the author's intent (a rename to an obvious name, a
    v3->v4 migration) and are applied by fix-all; the others (drop an unknown
    node, insert an empty port) are offered as quick fixes and used by the
    ``paper`` profile.
    """

    title: str
    edits: list[TextEdit]
    safe: bool = True
    kind: str = "edit"  # rename | remove | unwrap | insert | migrate | format | edit


@dataclass
class Diagnostic:
    code: str
    severity: Severity
    message: str
    span: Span
    fixes: list[Fix] = field(default_factory=list)

    def to_dict(self, index: TextIndex, file: str | None = None) -> dict:
        """The CLI's JSON shape (1-based lines and columns)."""
        sl, sc = index.position(self.span.start)
        el, ec = index.position(self.span.end)
        d = {
            "line": sl + 1,
            "column": sc + 1,
            "end_line": el + 1,
            "end_column": ec + 1,
            "severity": self.severity.label,
            "code": self.code,
            "message": self.message,
            "fixes": [f.title for f in self.fixes],
        }
        if file is not None:
            d = {"file": file, **d}
        return d
