"""Worker processes are bounded: they die with their parent (the language server's workers and the
evaluation's process pool), a runaway job meets a memory limit, and workers holding much memory
or left idle are stopped."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from treewright.lsp import jobs
from treewright.lsp.jobs import JobError, Policy, Worker

HERE = Path(__file__).resolve().parent
SERVER = HERE.parents[1] / "server"


def running(pid: int) -> bool:
    """Alive and not a zombie (a reparented child may wait for a reaper that never comes)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False


def wait_for(cond, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.05)
    return cond()


def parent_then_kill(tmp_path, body: str) -> int:
    """Run `body` in a parent process that starts a worker sleeping 60 s; kill the parent with SIGKILL
    once the worker runs; return the worker's pid."""
    pid_file = tmp_path / "worker.pid"
    script = tmp_path / "parent.py"
    script.write_text(textwrap.dedent(f"""
        import os, sys, time
        sys.path[:0] = [{str(HERE)!r}, {str(SERVER)!r}]
        PID_FILE = {str(pid_file)!r}


        def main():
    """) + textwrap.indent(textwrap.dedent(body), "    ") + '\n\nif __name__ == "__main__":\n    main()\n')
    parent = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        assert wait_for(lambda: pid_file.exists() or parent.poll() is not None, 60)
        assert pid_file.exists(), parent.stderr.read().decode() if parent.poll() is not None else "no worker"
        child = int(pid_file.read_text())
        assert running(child)
    finally:
        parent.send_signal(signal.SIGKILL)
        parent.wait(10)
    return child


def test_a_busy_server_worker_dies_with_the_server(tmp_path):
    child = parent_then_kill(tmp_path, """
        from treewright.lsp.jobs import Worker, Policy
        import threading
        w = Worker("sleeper", Policy())
        threading.Thread(target=w.run, args=("worker_jobs", "sleep_job", (60, PID_FILE)), daemon=True).start()
        time.sleep(120)
    """)
    assert wait_for(lambda: not running(child), 5), "the worker outlived its server"


def test_an_eval_pool_worker_dies_with_the_evaluation(tmp_path):
    child = parent_then_kill(tmp_path, """
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor
        from treewright.eval.runner import _init_worker
        import worker_jobs
        with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn"), initializer=_init_worker,
                                 initargs=(None, os.getpid(), True)) as pool:
            pool.submit(worker_jobs.sleep_job, 60, PID_FILE).result()
    """)
    assert wait_for(lambda: not running(child), 5), "the pool worker outlived the evaluation"


def test_a_runaway_job_meets_the_memory_limit_and_the_next_job_gets_a_fresh_worker():
    w = Worker("alloc", Policy(memory_headroom_mb=256))
    try:
        first = w.run("worker_jobs", "pid_job")
        with pytest.raises(JobError, match="ran out of memory: the worker may use 256 MB"):
            w.run("worker_jobs", "alloc_job", (4096,))
        assert w.proc is None  # retired
        assert w.run("worker_jobs", "alloc_job", (16,)) == 16 * 1024 * 1024  # within the limit: fine
        assert w.run("worker_jobs", "pid_job") != first
    finally:
        w.stop()


def test_the_simulate_worker_has_a_memory_limit_by_default():
    pol = jobs.policy_for("simulate_job")
    assert pol.memory_headroom_mb and pol.retire_above_mb and pol.idle_s
    assert "treewright.sim.api" in pol.preload


def test_a_worker_holding_much_memory_is_retired_after_its_job():
    w = Worker("big", Policy(retire_above_mb=1))
    try:
        first = w.run("worker_jobs", "pid_job")
        assert w.proc is None
        assert w.run("worker_jobs", "pid_job") != first
    finally:
        w.stop()


def test_an_idle_worker_is_stopped():
    w = Worker("idle", Policy(idle_s=30))
    try:
        w.run("worker_jobs", "pid_job")
        pid = w.pid
        assert not w.stop_if_idle() and w.proc is not None  # not idle long enough
        assert jobs._REAPER is not None and jobs._REAPER.is_alive()
        w.last_used -= 60
        assert w.stop_if_idle()
        assert w.proc is None and wait_for(lambda: not running(pid), 5)
    finally:
        w.stop()


def test_the_model_idle_setting_sets_how_long_the_generation_worker_keeps_its_model():
    """treewright.modelIdleMinutes: checked like the other settings, applied to the generate worker's
    policy (also to a worker already running), 0 keeps the model loaded."""
    from treewright.lsp.settings import check_settings

    ok, problems = check_settings({"modelIdleMinutes": 5})
    assert ok["modelIdleMinutes"] == 5 and not problems
    bad, problems = check_settings({"modelIdleMinutes": -1})
    assert "modelIdleMinutes" not in bad and "0 or more" in problems[0]
    assert jobs.policy_for("generate_job").idle_s == 1800.0  # the default: 30 minutes
    try:
        jobs.set_idle("generate_job", 300)
        assert jobs.policy_for("generate_job").idle_s == 300
        jobs.set_idle("generate_job", 0)
        assert jobs.policy_for("generate_job").idle_s is None  # kept
        w = jobs.worker("generate_job")
        jobs.set_idle("generate_job", 60)
        assert w.policy.idle_s == 60
        w.last_used -= 120
        w.run("worker_jobs", "pid_job")  # a job resets the idle clock
        assert not w.stop_if_idle()
        w.last_used -= 120
        assert w.stop_if_idle() and w.proc is None
    finally:
        jobs.set_idle("generate_job", None)
        jobs.stop_all()
    assert jobs.policy_for("generate_job").idle_s == 1800.0
