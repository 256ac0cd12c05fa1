"""The executor's exceptions (where BT.CPP throws RuntimeError, LogicError or NodeExecutionError)."""
from __future__ import annotations


class ExecutorError(Exception):
    """The tree cannot be built or failed the way BT.CPP throws; the message has the line."""

    def __init__(self, message: str, line: int | None = None, path: str | None = None):
        super().__init__(message)
        self.line = line
        self.path = path


class PortError(ExecutorError):
    """A port is missing or its value cannot be converted to the port's type."""


class WallTimeExceeded(Exception):
    """The executor's wall-clock deadline passed (while building the tree or between two ticks)."""

    def __init__(self, message: str, phase: str):
        super().__init__(message)
        self.phase = phase  # "build" or "run"
