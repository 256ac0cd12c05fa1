"""Long requests (generate, simulate) in worker processes.

A worker process keeps the language server's event loop and its GIL free (diagnostics stay fast
while a model decodes or a physics world steps), and a crash or a hang in the long work cannot take
the server down. Each kind of job has one long-lived worker (started on first use, so a loaded
model stays loaded between requests); it runs ``module.function(*args, progress=..., cancel=...,
**kwargs)`` one job at a time. Progress comes back over a pipe; cancellation goes out as a
multiprocessing Event (it has ``is_set()`` like threading.Event); a worker that does not stop
within a grace period is killed, and the next job starts a fresh one.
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
    """The long request failed in the worker; the message is the worker's error."""


def _serve(conn, cancel) -> None:
    """The worker's loop: one job per message until the pipe closes."""
    import os
    import sys

    # the server's stdout is the LSP stream: nothing the long work prints may land there
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    try:
        os.nice(10)  # background work: the server's own checks get the CPU first
    except (AttributeError, OSError):
        pass
    def progress(message: str, fraction: float | None = None) -> None:
        try:
            conn.send(("progress", str(message), None if fraction is None else float(fraction)))
        except (BrokenPipeError, OSError):
            pass

    while True:
        try:
            module, function, args, kwargs = conn.recv()
        except (EOFError, OSError):
            return
        try:
            fn = getattr(importlib.import_module(module), function)
            result = fn(*args, progress=progress, cancel=cancel, **kwargs)
            conn.send(("result", result))
        except Cancelled:
            conn.send(("cancelled", None))
        except BaseException as e:  # report everything, the parent decides
            try:
                conn.send(("error", f"{type(e).__name__}: {e}", traceback.format_exc()))
            except Exception:
                return


class Worker:
    def __init__(self, name: str):
        self.name = name
        self.proc = None
        self.conn = None
        self.cancel = _CTX.Event()
        self.lock = threading.Lock()

    def _ensure(self) -> None:
        if self.proc is not None and self.proc.is_alive():
            return
        parent, child = _CTX.Pipe(duplex=True)
        self.proc = _CTX.Process(target=_serve, args=(child, self.cancel), daemon=True, name=f"treewright-{self.name}")
        self.proc.start()
        child.close()
        self.conn = parent

    def stop(self) -> None:
        if self.proc is None:
            return
        try:
            self.conn.close()
        except Exception:
            pass
        self.proc.join(1)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join(1)
        self.proc = None

    def run(self, module: str, function: str, args: tuple = (), kwargs: dict | None = None,
            progress: Callable[[str, float | None], None] | None = None, cancel: threading.Event | None = None,
            timeout: float | None = None, grace: float = 5.0) -> Any:
        """Run one job; blocks (call it from a thread). Raises Cancelled, TimeoutError or JobError."""
        with self.lock:
            self._ensure()
            self.cancel.clear()
            self.conn.send((module, function, tuple(args), dict(kwargs or {})))
            start = time.monotonic()
            stopped_at = None
            reason: type[BaseException] | None = None
            while True:
                if stopped_at is None:
                    if cancel is not None and cancel.is_set():
                        reason = Cancelled
                    elif timeout is not None and time.monotonic() - start > timeout:
                        reason = TimeoutError
                    if reason is not None:
                        self.cancel.set()
                        stopped_at = time.monotonic()
                elif time.monotonic() - stopped_at > grace:
                    self.stop()  # it ignored the cancel: kill it; the next job starts a fresh worker
                    break
                try:
                    ready = self.conn.poll(0.05)
                except (EOFError, OSError):
                    ready = False
                if ready:
                    try:
                        msg = self.conn.recv()
                    except (EOFError, OSError):
                        self.stop()
                        if reason is None:
                            raise JobError(f"the {self.name} worker ended without a result") from None
                        break
                    kind = msg[0]
                    if kind == "progress":
                        if progress is not None and reason is None:
                            progress(msg[1], msg[2])
                        continue
                    if kind == "result" and reason is None:
                        return msg[1]
                    if kind == "error" and reason is None:
                        raise JobError(msg[1])
                    break  # cancelled, or a late answer after we asked it to stop
                if not self.proc.is_alive():
                    code = self.proc.exitcode
                    self.stop()
                    if reason is None:
                        raise JobError(f"the {self.name} worker died (exit code {code})")
                    break
            if reason is TimeoutError:
                raise TimeoutError(f"{function} ran past its time budget of {timeout:.0f} s and was stopped")
            raise Cancelled(f"{function} was cancelled")


_WORKERS: dict[str, Worker] = {}
_WORKERS_LOCK = threading.Lock()


def worker(name: str) -> Worker:
    with _WORKERS_LOCK:
        w = _WORKERS.get(name)
        if w is None:
            w = _WORKERS[name] = Worker(name)
        return w


def stop_all() -> None:
    with _WORKERS_LOCK:
        for w in _WORKERS.values():
            w.stop()
        _WORKERS.clear()


def run_job(module: str, function: str, args: tuple = (), kwargs: dict | None = None,
            progress: Callable[[str, float | None], None] | None = None, cancel: threading.Event | None = None,
            timeout: float | None = None, grace: float = 5.0, kind: str | None = None) -> Any:
    return worker(kind or function).run(module, function, args, kwargs, progress, cancel, timeout, grace)
