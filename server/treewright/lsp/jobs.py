"""Long requests (generate, simulate) in a child process.

A child process keeps the language server's event loop and its GIL free (diagnostics stay fast
while a model decodes or a physics world steps), and a crash or a hang in the long work cannot take
the server down. The child calls ``module.function(*args, progress=..., cancel=..., **kwargs)``;
progress messages come back over a pipe, cancellation goes out as a multiprocessing Event (it has
``is_set()`` like threading.Event), and a child that ignores it is terminated after a grace period.
"""
from __future__ import annotations

import importlib
import multiprocessing as mp
import threading
import time
import traceback
from typing import Any, Callable

from ..cancel import Cancelled

_CTX = mp.get_context("spawn")  # never fork a process that runs threads and an event loop


class JobError(Exception):
    """The long request failed in the child; the message is the child's error."""


def _child(conn, cancel, module: str, function: str, args: tuple, kwargs: dict) -> None:
    def progress(message: str, fraction: float | None = None) -> None:
        try:
            conn.send(("progress", str(message), None if fraction is None else float(fraction)))
        except (BrokenPipeError, OSError):
            pass

    try:
        fn = getattr(importlib.import_module(module), function)
        result = fn(*args, progress=progress, cancel=cancel, **kwargs)
        conn.send(("result", result))
    except Cancelled:
        conn.send(("cancelled", None))
    except BaseException as e:  # report everything, the parent decides
        conn.send(("error", f"{type(e).__name__}: {e}", traceback.format_exc()))
    finally:
        conn.close()


def run_job(
    module: str,
    function: str,
    args: tuple = (),
    kwargs: dict | None = None,
    progress: Callable[[str, float | None], None] | None = None,
    cancel: threading.Event | None = None,
    timeout: float | None = None,
    grace: float = 5.0,
) -> Any:
    """Run module.function in a child process; blocks (call it from a worker thread).

    Raises Cancelled when ``cancel`` is set (or the time budget ``timeout`` runs out: TimeoutError),
    JobError when the child fails."""
    parent, child = _CTX.Pipe(duplex=False)
    child_cancel = _CTX.Event()
    proc = _CTX.Process(target=_child, args=(child, child_cancel, module, function, tuple(args), dict(kwargs or {})),
                        daemon=True, name=f"treewright-{function}")
    proc.start()
    child.close()
    start = time.monotonic()
    cancelled_at = None
    reason: type[BaseException] | None = None
    try:
        while True:
            if cancelled_at is None:
                if cancel is not None and cancel.is_set():
                    reason = Cancelled
                elif timeout is not None and time.monotonic() - start > timeout:
                    reason = TimeoutError
                if reason is not None:
                    child_cancel.set()
                    cancelled_at = time.monotonic()
            elif time.monotonic() - cancelled_at > grace:
                proc.terminate()
                proc.join(2)
                if proc.is_alive():
                    proc.kill()
                break
            if parent.poll(0.05):
                try:
                    msg = parent.recv()
                except EOFError:
                    break
                kind = msg[0]
                if kind == "progress":
                    if progress is not None:
                        progress(msg[1], msg[2])
                elif kind == "result":
                    if reason is not None:
                        break
                    return msg[1]
                elif kind == "cancelled":
                    reason = reason or Cancelled
                    break
                elif kind == "error":
                    if reason is not None:
                        break
                    raise JobError(msg[1])
            elif not proc.is_alive() and not parent.poll(0):
                break
        if reason is TimeoutError:
            raise TimeoutError(f"{function} ran past its time budget of {timeout:.0f} s and was stopped")
        if reason is not None:
            raise Cancelled(f"{function} was cancelled")
        code = proc.exitcode
        raise JobError(f"the {function} process ended without a result (exit code {code})")
    finally:
        parent.close()
        proc.join(1)
        if proc.is_alive():
            proc.kill()
            proc.join(1)
