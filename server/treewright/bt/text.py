"""Offsets in a text and their line/column form.

Internally every range is a pair of character offsets into the document's str.
Lines and columns are 0-based here; the CLI adds 1 and the LSP layer converts
columns to the client's units.
"""
from __future__ import annotations

import bisect
from itertools import accumulate
from operator import add
from dataclasses import dataclass


@dataclass(frozen=True)
class Span:
    start: int
    end: int

    def __post_init__(self):
        if self.end < self.start:
            raise ValueError(f"span end {self.end} before start {self.start}")


@dataclass(frozen=True)
class TextEdit:
    """Replace text[start:end] by new_text."""

    start: int
    end: int
    new_text: str


class TextIndex:
    """Maps offsets to (line, column) and back, built lazily once per text."""

    def __init__(self, text: str):
        self.text = text
        self._starts: list[int] | None = None

    @property
    def line_starts(self) -> list[int]:
        if self._starts is None:
            # C-level passes (split, len, running sum): a 5 MB file takes milliseconds
            lens = accumulate(map(len, self.text.split("\n")))
            self._starts = [0, *map(add, lens, range(1, self.text.count("\n") + 1))]
        return self._starts

    def position(self, offset: int) -> tuple[int, int]:
        offset = max(0, min(offset, len(self.text)))
        line = bisect.bisect_right(self.line_starts, offset) - 1
        return line, offset - self.line_starts[line]

    def offset(self, line: int, column: int) -> int:
        starts = self.line_starts
        if line < 0:
            return 0
        if line >= len(starts):
            return len(self.text)
        end = starts[line + 1] - 1 if line + 1 < len(starts) else len(self.text)
        return min(starts[line] + max(column, 0), end)


def apply_edits(text: str, edits: list[TextEdit]) -> str:
    """Apply non-overlapping edits; raises ValueError on overlap."""
    out = []
    pos = 0
    for e in sorted(edits, key=lambda e: (e.start, e.end)):
        if e.start < pos:
            raise ValueError("overlapping edits")
        out.append(text[pos:e.start])
        out.append(e.new_text)
        pos = e.end
    out.append(text[pos:])
    return "".join(out)
