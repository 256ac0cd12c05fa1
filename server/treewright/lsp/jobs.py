"""Long requests (generate, simulate) in worker processes.

A worker process keeps the language server's event loop and its GIL free (diagnostics stay fast
while a model decodes or a physics world steps), and a crash or a hang in the long work cannot take
the server down. Each kind of job has one long-lived worker (started on first use, so a loaded
model stays loaded between requests); it runs ``module.function(*args, progress=..., cancel=...,
**kwargs)`` one job at a time. Progress comes back over a pipe; cancellation goes out as a
multiprocessing Event (it has ``is_set()`` like threading.Event); a worker that does not stop
within a grace period is killed, and the next job starts a fresh one.

Bounded (``Policy``, per kind of job): a worker dies with the server (treewright.lifeline: it
watches its parent, so killing the server ends its jobs within a fraction of a second); its address
space is capped (RLIMIT_AS, a headroom above what it holds once its modules are loaded), so a runaway
job fails with a clear error instead of taking the machine's memory; a worker that holds much memory
after a job is retired, and one left idle is stopped (the next job starts a fresh one).
"""
from __future__ import annotations

import dataclasses
import importlib
import multiprocessing as mp
import os
import sys
import threading
import time
import traceback
import weakref
from dataclasses import asdict, dataclass
from typing import Any, Callable

from ..cancel import Cancelled
from ..lifeline import die_with_parent, limit_memory, rss_mb, vm_mb

_CTX = mp.get_context("spawn")  # never fork a process that runs threads and an event loop


class JobError(Exception):
    """The long request failed in the worker; the message is the worker's error."""


def _env_mb(name: str, default: float | None) -> float | None:
    v = os.environ.get(name)
    if v is None or not v.strip():
        return default
    try:
        x = float(v)
    except ValueError:
        return default
    return x if x > 0 else None


@dataclass(frozen=True)
class Policy:
    """How a kind of worker is bounded."""

    #: MB of address space a worker may take beyond what it holds once `preload` is imported (RLIMIT_AS)
    memory_headroom_mb: float | None = None
    #: modules imported before the limit is set (their own footprint is not the job's)
    preload: tuple[str, ...] = ()
    #: a worker whose resident memory exceeds this after a job is retired (None: never)
    retire_above_mb: float | None = None
    #: a worker idle this long is stopped (None: kept)
    idle_s: float | None = None


#: idle times set by the editor's settings (treewright.modelIdleMinutes for generate_job); 0: never stopped
_IDLE_OVERRIDES: dict[str, float] = {}


def set_idle(name: str, seconds: float | None) -> None:
    """How long a worker kind may sit idle before it is stopped (None: its default; 0: kept). Applies to
    a running worker too (its policy is updated in place)."""
    with _WORKERS_LOCK:
        if seconds is None:
            _IDLE_OVERRIDES.pop(name, None)
        else:
            _IDLE_OVERRIDES[name] = float(seconds)
        w = _WORKERS.get(name)
        if w is not None:
            w.policy = dataclasses.replace(w.policy, idle_s=policy_for(name).idle_s)


def policy_for(name: str) -> Policy:
    pol = _policy_for(name)
    if name in _IDLE_OVERRIDES:
        pol = dataclasses.replace(pol, idle_s=_IDLE_OVERRIDES[name] or None)
    return pol


def _policy_for(name: str) -> Policy:
    if name == "simulate_job":
        return Policy(memory_headroom_mb=_env_mb("TREEWRIGHT_SIM_MEMORY_MB", 3072),
                      preload=("treewright.lsp.longwork", "treewright.sim.api"),
                      retire_above_mb=_env_mb("TREEWRIGHT_SIM_RETIRE_MB", 768), idle_s=300.0)
    if name == "generate_job":  # a loaded model is why this worker lives on: kept longer, no cap by default
        return Policy(memory_headroom_mb=_env_mb("TREEWRIGHT_GEN_MEMORY_MB", None), idle_s=1800.0)
    return Policy()


def _serve(conn, cancel, parent_pid: int | None = None, policy: dict | None = None) -> None:
    """The worker's loop: one job per message until the pipe closes."""
    die_with_parent(parent_pid)  # first: a server killed now must not leave this process running
    pol = Policy(**(policy or {}))

    # the server's stdout is the LSP stream: nothing the long work prints may land there
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    try:
        os.nice(10)  # background work: the server's own checks get the CPU first
    except (AttributeError, OSError):
        pass
    for m in pol.preload:
        try:
            importlib.import_module(m)
        except Exception:  # noqa: BLE001 - the job will say what is missing
            pass
    limit_mb = None
    if pol.memory_headroom_mb:
        base = vm_mb()
        if base is not None:
            limit_mb = base + pol.memory_headroom_mb
            if not limit_memory(limit_mb):
                limit_mb = None

    def progress(message: str, fraction: float | None = None) -> None:
        try:
            conn.send(("progress", str(message), None if fraction is None else float(fraction)))
        except (BrokenPipeError, OSError):
            pass

    def retire() -> bool:
        rss = rss_mb()
        return pol.retire_above_mb is not None and rss is not None and rss > pol.retire_above_mb

    while True:
        try:
            module, function, args, kwargs = conn.recv()
        except (EOFError, OSError):
            return
        try:
            fn = getattr(importlib.import_module(module), function)
            result = fn(*args, progress=progress, cancel=cancel, **kwargs)
            conn.send(("result", result, retire()))
        except Cancelled:
            conn.send(("cancelled", None, retire()))
        except MemoryError:
            msg = (f"{function} ran out of memory: the worker may use {pol.memory_headroom_mb:.0f} MB beyond its "
                   "modules" if limit_mb else f"{function} ran out of memory")
            try:
                conn.send(("error", msg, "", True))
            except Exception:
                pass
            return  # a process that hit its limit may be in any state: the next job gets a fresh one
        except BaseException as e:  # report everything, the parent decides
            try:
                conn.send(("error", f"{type(e).__name__}: {e}", traceback.format_exc(), retire()))
            except Exception:
                return


class Worker:
    def __init__(self, name: str, policy: Policy | None = None):
        self.name = name
        self.policy = policy if policy is not None else policy_for(name)
        self.proc = None
        self.conn = None
        self.cancel = _CTX.Event()
        self.lock = threading.Lock()
        self.last_used = time.monotonic()
        _ALL.add(self)

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc is not None else None

    def _ensure(self) -> None:
        if self.proc is not None and self.proc.is_alive():
            return
        if self.proc is not None:
            self.stop()
        parent, child = _CTX.Pipe(duplex=True)
        self.proc = _CTX.Process(target=_serve, args=(child, self.cancel, os.getpid(), asdict(self.policy)),
                                 daemon=True, name=f"treewright-{self.name}")
        self.proc.start()
        child.close()
        self.conn = parent
        if self.policy.idle_s:
            _start_reaper()

    def stop_if_idle(self) -> bool:
        """Stop the worker if it has been idle longer than its policy allows (never while a job runs)."""
        idle = self.policy.idle_s
        if not idle or self.proc is None or time.monotonic() - self.last_used < idle:
            return False
        if not self.lock.acquire(blocking=False):
            return False
        try:
            if self.proc is not None and time.monotonic() - self.last_used >= idle:
                self.stop()
                return True
            return False
        finally:
            self.lock.release()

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
            try:
                return self._run(module, function, args, kwargs, progress, cancel, timeout, grace)
            finally:
                self.last_used = time.monotonic()

    def _run(self, module, function, args, kwargs, progress, cancel, timeout, grace) -> Any:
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
                if msg[-1] is True and kind in ("result", "cancelled", "error"):
                    self.stop()  # the worker asked to be retired (memory): the next job starts a fresh one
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
_ALL: "weakref.WeakSet[Worker]" = weakref.WeakSet()  # every worker, for the reaper
_REAPER: threading.Thread | None = None
REAP_EVERY_S = 5.0


def _start_reaper() -> None:
    """One daemon thread that stops idle workers (see Policy.idle_s)."""
    global _REAPER
    with _WORKERS_LOCK:
        if _REAPER is not None and _REAPER.is_alive():
            return

        def reap():
            while True:
                time.sleep(REAP_EVERY_S)
                for w in list(_ALL):
                    try:
                        w.stop_if_idle()
                    except Exception:  # noqa: BLE001 - never let the reaper die
                        pass

        _REAPER = threading.Thread(target=reap, name="treewright-worker-reaper", daemon=True)
        _REAPER.start()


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
