"""Cooperative cancellation of long work running in a thread."""
from __future__ import annotations

import contextlib
import threading


class Cancelled(Exception):
    """Raised when a long operation sees its cancel event set."""


_local = threading.local()


@contextlib.contextmanager
def cancel_scope(event: threading.Event | None):
    """Within this block, checkpoint() in this thread raises Cancelled once event is set (the language
    server sets it when a newer text of the document supersedes the check running here)."""
    prev = getattr(_local, "event", None)
    _local.event = event
    try:
        yield
    finally:
        _local.event = prev


def checkpoint() -> None:
    """Raise Cancelled if the current thread's cancel_scope event is set; cheap enough to call per finding."""
    ev = getattr(_local, "event", None)
    if ev is not None and ev.is_set():
        raise Cancelled()
