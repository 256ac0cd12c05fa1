"""Child processes that never outlive their parent, and stay within a memory limit.

Worker processes (the language server's simulate and generate workers, the evaluation's process
pool) call ``die_with_parent(parent_pid)`` first thing: a daemon thread polls ``os.getppid()`` and
ends the process at once when the parent is gone (the child is re-parented), and on Linux, where the
process was started from the parent's main thread, ``PR_SET_PDEATHSIG`` makes the kernel kill it
too. ``limit_memory(mb)`` sets ``RLIMIT_AS``, so a runaway job gets a MemoryError instead of the
machine's memory.
"""
from __future__ import annotations

import os
import sys
import threading

#: how often the watchdog looks at its parent (seconds)
POLL_S = 0.2
_PR_SET_PDEATHSIG = 1


def _parent_gone(parent_pid: int) -> bool:
    return os.getppid() != parent_pid


def die_with_parent(parent_pid: int | None, kernel_signal: bool = False, poll_s: float = POLL_S) -> None:
    """End this process when `parent_pid` (the process that started it) ends. With kernel_signal (the
    parent started us from its main thread: PR_SET_PDEATHSIG fires when the starting *thread* ends),
    also ask Linux for a SIGKILL then."""
    if parent_pid is None or os.name != "posix":
        return
    if kernel_signal and sys.platform.startswith("linux"):
        try:
            import ctypes
            import signal

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except Exception:  # noqa: BLE001 - the watchdog below covers it
            pass
    if _parent_gone(parent_pid):  # it died before we got here
        os._exit(1)

    def watch():
        import time

        while True:
            time.sleep(poll_s)
            if _parent_gone(parent_pid):
                os._exit(1)

    threading.Thread(target=watch, name="treewright-lifeline", daemon=True).start()


def limit_memory(mb: float | None) -> bool:
    """Cap this process's address space at `mb` megabytes (RLIMIT_AS); True if set. Allocations past it
    raise MemoryError. Never raises the limit above one already set."""
    if not mb or mb <= 0:
        return False
    try:
        import resource
    except ImportError:  # not POSIX
        return False
    want = int(mb * 1024 * 1024)
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        want = min(want, hard)
    try:
        resource.setrlimit(resource.RLIMIT_AS, (want, hard))
    except (ValueError, OSError):
        return False
    return True


def rss_mb() -> float | None:
    """This process's resident memory now (MB), where the system tells it."""
    try:
        with open("/proc/self/statm") as f:
            pages = int(f.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / (1024 * 1024)
    except (OSError, ValueError, IndexError, AttributeError):
        return None


def vm_mb() -> float | None:
    """This process's address space now (MB), what RLIMIT_AS counts."""
    try:
        with open("/proc/self/statm") as f:
            pages = int(f.read().split()[0])
        return pages * os.sysconf("SC_PAGE_SIZE") / (1024 * 1024)
    except (OSError, ValueError, IndexError, AttributeError):
        return None
