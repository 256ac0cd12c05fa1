"""Jobs for test_workers.py, imported by name in the worker processes."""
from __future__ import annotations

import os
import time


def pid_job(progress=None, cancel=None):
    return os.getpid()


def sleep_job(seconds: float, pid_file: str | None = None, progress=None, cancel=None):
    if pid_file:
        with open(pid_file + ".tmp", "w") as f:
            f.write(str(os.getpid()))
        os.replace(pid_file + ".tmp", pid_file)
    time.sleep(seconds)  # deaf to cancel: only its parent's death may end it
    return "slept"


def alloc_job(mb: int, progress=None, cancel=None):
    """Ask for more memory than the worker may have (the allocation fails before anything is touched)."""
    block = bytearray(mb * 1024 * 1024)
    return len(block)
