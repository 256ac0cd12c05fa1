"""Helpers of the monitor tests: free port pairs and a real BehaviorTree.CPP process (bt_runner.py)."""
from __future__ import annotations

import os
import random
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

HERE = Path(__file__).parent
DATA = HERE / "data"


def free_port_pair() -> int:
    """A port P with P and P + 1 free (the publisher binds both)."""
    for _ in range(200):
        p = random.randrange(20000, 60000)
        socks = []
        try:
            for q in (p, p + 1):
                s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
                s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                s.bind(("0.0.0.0", q))
                socks.append(s)
            return p
        except OSError:
            continue
        finally:
            for s in socks:
                s.close()
    raise RuntimeError("no free port pair")


class Runner:
    """bt_runner.py in a subprocess; ``send`` a command and wait for the answer line."""

    def __init__(self, tree: Path, port: int, log: Path | str = "-"):
        self.port = port
        self.proc = subprocess.Popen([sys.executable, "-u", str(HERE / "bt_runner.py"), str(tree), str(port), str(log)],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                     text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        self.expect("ready")

    def expect(self, prefix: str, timeout: float = 20.0) -> str:
        result: list[str] = []

        def read():
            for line in self.proc.stdout:
                if line.startswith(prefix):
                    result.append(line.strip())
                    return

        t = threading.Thread(target=read, daemon=True)
        t.start()
        t.join(timeout)
        if not result:
            raise AssertionError(f"bt_runner did not say {prefix!r} within {timeout} s")
        return result[0]

    def send(self, cmd: str, answer: str | None = None, timeout: float = 20.0) -> str | None:
        self.proc.stdin.write(cmd + "\n")
        self.proc.stdin.flush()
        return self.expect(answer, timeout) if answer else None

    def stop(self) -> None:
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write("quit\n")
                self.proc.stdin.flush()
                self.proc.wait(10)
            except (BrokenPipeError, OSError, subprocess.TimeoutExpired):
                self.proc.kill()
                self.proc.wait(5)

    def kill(self) -> None:
        self.proc.kill()
        self.proc.wait(5)


@pytest.fixture
def port() -> int:
    return free_port_pair()


@pytest.fixture
def runner_factory():
    made: list[Runner] = []

    def make(tree: Path, port: int, log: Path | str = "-") -> Runner:
        r = Runner(tree, port, log)
        made.append(r)
        return r

    yield make
    for r in made:
        r.stop()


def wait_for(pred, timeout: float = 10.0, step: float = 0.02):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        v = pred()
        if v:
            return v
        time.sleep(step)
    return pred()
