"""The live monitor against real BehaviorTree.CPP 4.8 processes (behaviortreepy's Groot2Publisher over
real ZeroMQ sockets): what it sees is what BT.CPP did (the same run's FileLogger2 log), blackboard,
breakpoints, a tree that changes while connected, a publisher that restarts, and ports that are not
publishers."""
from __future__ import annotations

import json
import socket
import subprocess
import sys
import threading
import time

import pytest
import zmq

from treewright.monitor.btlog import read_btlog
from treewright.monitor.groot2 import Groot2Client, NoAnswer, NotAPublisher
from treewright.monitor.live import Monitor

from conftest import DATA, wait_for
from test_replay import TREE1


class Events:
    def __init__(self):
        self.items: list[dict] = []
        self.lock = threading.Lock()

    def __call__(self, ev):
        with self.lock:
            self.items.append(ev)

    def kind(self, k):
        with self.lock:
            return [e for e in self.items if e["kind"] == k]

    def transitions(self):
        return [t for e in self.kind("transitions") for t in e["items"]]


def monitor(port, **kw) -> tuple[Monitor, Events]:
    ev = Events()
    kw.setdefault("timeout", 2.0)
    kw.setdefault("retry_interval", 0.2)
    m = Monitor("127.0.0.1", port, ev, **kw)
    return m, ev


def test_monitor_sees_what_btcpp_did(port, runner_factory, tmp_path):
    log = tmp_path / "live.btlog"
    r = runner_factory(DATA / "tree1.xml", port, log)
    m, ev = monitor(port)
    first = m.connect()
    m.start()
    try:
        assert first["kind"] == "connected" and not first["reconnect"] and len(first["state"]) == 10
        assert all(s == {"status": "IDLE", "last": None} for s in first["state"].values())
        assert first["graph"]["trees"][0]["children"][0]["name"] == "seq"
        assert r.send("run", "done") == "done SUCCESS"
        assert wait_for(lambda: len(ev.transitions()) >= len(TREE1), 10)
        time.sleep(0.2)
        seen = ev.transitions()
        # what the monitor saw = BT.CPP's own record of the same run (FileLogger2) = BT.CPP's semantics
        assert [(t["uid"], t["previous"], t["status"]) for t in seen] == TREE1
        logged = read_btlog(log).transitions
        assert [(t["uid"], t["previous"], t["status"]) for t in seen] == [(x.uid, x.previous, x.status) for x in logged]
        assert [t["name"] for t in seen][:3] == ["seq", "Script", "w1"]
        ts = [t["t"] for t in seen]
        assert ts == sorted(ts)
        # the durations between BT.CPP's timestamps agree with the log's (same clock, other origin)
        span_live, span_log = ts[-1] - ts[0], logged[-1].t - logged[0].t
        assert abs(span_live - span_log) < 0.005
        # a second run is seen too
        r.send("run", "done")
        assert wait_for(lambda: len(ev.transitions()) >= 2 * len(TREE1), 10)
        assert [(t["uid"], t["previous"], t["status"]) for t in ev.transitions()[len(TREE1):]] == TREE1
    finally:
        m.stop()
    assert ev.kind("stopped")


def test_blackboard(port, runner_factory):
    r = runner_factory(DATA / "tree1.xml", port)
    r.send("run", "done")
    m, ev = monitor(port)
    m.connect()
    m.start()
    try:
        data = m.blackboard().result(5)
        assert data["Main"] == {"x": 1} and data["sub1"] == {"y": 2}
        assert ev.kind("blackboard")[-1]["data"] == data
    finally:
        m.stop()


def test_breakpoint_stops_before_the_node_then_continue_or_force_a_result(port, runner_factory):
    r = runner_factory(DATA / "tree1.xml", port)
    m, ev = monitor(port)
    m.connect()
    m.start()
    try:
        m.set_breakpoint(3).result(5)  # w1
        r.send("run")
        hit = wait_for(lambda: ev.kind("breakpoint"), 10)
        assert hit and hit[0]["uid"] == 3 and hit[0]["name"] == "w1"
        time.sleep(0.3)  # the tree waits: nothing after Script
        assert [(t["uid"], t["status"]) for t in ev.transitions()] == [(1, "RUNNING"), (2, "SUCCESS")]
        m.resume(3, "FAILURE").result(5)  # force a result: w1 is not ticked, returns FAILURE
        assert r.expect("done") == "done FAILURE"
        assert wait_for(lambda: any(t["uid"] == 1 and t["status"] == "FAILURE" for t in ev.transitions()), 10)
        seen = [(t["uid"], t["previous"], t["status"]) for t in ev.transitions()]
        assert seen[2] == (3, "IDLE", "FAILURE") and (3, "IDLE", "RUNNING") not in seen
        # continue: the node ticks as usual (Work: RUNNING); BT.CPP calls the hook again at its next tick
        # while it runs, so the tree stops there again; resume and drop the breakpoint
        n = len(ev.transitions())
        r.send("run")
        assert wait_for(lambda: len(ev.kind("breakpoint")) == 2, 10)
        m.resume(3).result(5)
        assert wait_for(lambda: len(ev.kind("breakpoint")) == 3, 10)
        assert (3, "IDLE", "RUNNING") in [(t["uid"], t["previous"], t["status"]) for t in ev.transitions()[n:]]
        m.resume(3, remove=True).result(5)
        assert r.expect("done") == "done SUCCESS"
        assert wait_for(lambda: any(t["uid"] == 1 and t["status"] == "SUCCESS" for t in ev.transitions()[n:]), 10)
        assert (3, "RUNNING", "SUCCESS") in [(t["uid"], t["previous"], t["status"]) for t in ev.transitions()[n:]]
        assert m.call(m.client.hooks).result(5) == []
        # a breakpoint set and cleared again: the run does not stop
        m.set_breakpoint(3).result(5)
        m.clear_breakpoint(3).result(5)
        assert r.send("run", "done") == "done SUCCESS"
        assert len(ev.kind("breakpoint")) == 3
    finally:
        m.stop()


def test_connected_says_which_breakpoints_the_publisher_holds(port, runner_factory):
    """The editor marks these nodes again after a reconnect (and none after the monitor removed them)."""
    runner_factory(DATA / "tree1.xml", port)
    m, _ = monitor(port)
    assert m.connect()["breakpoints"] == []
    m.start()
    try:
        m.set_breakpoint(3).result(5)
        m.set_breakpoint(9).result(5)
        other, _ = monitor(port)
        assert other.connect()["breakpoints"] == [3, 9]
        other.client.close()
        other.listener.close()
        m.clear_breakpoint(9).result(5)
    finally:
        m.stop()  # removes the monitor's breakpoints from the publisher
    again, _ = monitor(port)
    try:
        assert again.connect()["breakpoints"] == []
    finally:
        again.stop()


def test_tree_that_changes_while_connected(port, runner_factory):
    r = runner_factory(DATA / "tree1.xml", port)
    m, ev = monitor(port)
    m.connect()
    m.start()
    try:
        assert r.send(f"swap {DATA / 'tree2.xml'}", "swapped")
        new = wait_for(lambda: [e for e in ev.kind("connected") if e["reconnect"]], 15)
        assert new and new[-1]["changed"] and len(new[-1]["state"]) == 3
        assert new[-1]["graph"]["trees"][0]["children"][0]["name"] == "other"
        assert r.send("run", "done") == "done SUCCESS"
        assert wait_for(lambda: any(t["name"] == "second" and t["status"] == "SUCCESS" for t in ev.transitions()), 10)
        assert [t["name"] for t in ev.transitions()][:3] == ["other", "first", "first"]
    finally:
        m.stop()


def test_reconnects_when_the_publisher_restarts(port, runner_factory):
    r = runner_factory(DATA / "tree1.xml", port)
    m, ev = monitor(port, timeout=0.5)
    m.connect()
    m.start()
    try:
        r.kill()
        gone = wait_for(lambda: ev.kind("disconnected"), 10)
        assert gone and "no Groot2 publisher answered" in gone[0]["message"]
        r2 = runner_factory(DATA / "tree1.xml", port)
        back = wait_for(lambda: [e for e in ev.kind("connected") if e["reconnect"]], 15)
        assert back and not back[-1]["changed"]
        r2.send("run", "done")
        assert wait_for(lambda: len(ev.transitions()) >= len(TREE1), 10)
    finally:
        m.stop()


def test_nothing_listening_times_out_with_a_clear_message(port):
    t0 = time.monotonic()
    with Groot2Client("127.0.0.1", port, timeout=0.5) as c, pytest.raises(NoAnswer) as e:
        c.full_tree()
    assert time.monotonic() - t0 < 3
    assert "no Groot2 publisher answered at tcp://127.0.0.1:" in str(e.value) and "Groot2Publisher" in str(e.value)
    out = subprocess.run([sys.executable, "-m", "treewright", "monitor", "--port", str(port), "--timeout", "0.5"],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "no Groot2 publisher answered" in out.stderr


def test_a_tcp_server_that_is_not_zeromq_times_out(port):
    srv = socket.socket()
    srv.bind(("127.0.0.1", port))
    srv.listen()
    conns = []
    stop = threading.Event()

    def serve():  # accepts and sends an HTTP answer, as a web server on the wrong port would
        srv.settimeout(0.1)
        while not stop.is_set():
            try:
                c, _ = srv.accept()
                c.sendall(b"HTTP/1.1 400 Bad Request\r\n\r\n")
                conns.append(c)
            except OSError:
                pass

    t = threading.Thread(target=serve, daemon=True)
    t.start()
    try:
        with Groot2Client("127.0.0.1", port, timeout=0.5) as c, pytest.raises(NoAnswer):
            c.status()
    finally:
        stop.set()
        t.join(2)
        for c in conns:
            c.close()
        srv.close()


def test_a_zeromq_server_that_is_not_a_publisher(port):
    ctx = zmq.Context()
    rep = ctx.socket(zmq.REP)
    rep.bind(f"tcp://127.0.0.1:{port}")

    def answer():
        if rep.poll(5000):
            rep.recv_multipart()
            rep.send_multipart([b"hello", b"world"])

    t = threading.Thread(target=answer, daemon=True)
    t.start()
    try:
        with Groot2Client("127.0.0.1", port, timeout=2) as c, pytest.raises(NotAPublisher) as e:
            c.full_tree()
        assert "not a BehaviorTree.CPP Groot2 publisher" in str(e.value)
    finally:
        t.join(5)
        rep.close(0)
        ctx.term()


def test_monitor_cli_prints_json_lines(port, runner_factory):
    r = runner_factory(DATA / "tree1.xml", port)
    proc = subprocess.Popen([sys.executable, "-m", "treewright", "monitor", "--host", "127.0.0.1", "--port", str(port),
                             "--duration", "6", "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # wait until it is connected (it says so on stderr), then run the tree
        line = proc.stderr.readline()
        assert "connected to tcp://127.0.0.1" in line
        r.send("run", "done")
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err
    rows = [json.loads(s) for s in out.splitlines()]
    assert [(x["uid"], x["previous"], x["status"]) for x in rows] == TREE1
    assert all(set(x) >= {"t", "uid", "name", "status", "previous"} for x in rows)
