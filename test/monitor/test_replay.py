"""Replay: BT.CPP's own FileLogger2 .btlog (written by behaviortreepy's BehaviorTree.CPP 4.8), damaged and
foreign logs, and Treewright's simulation trace."""
from __future__ import annotations

import json
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from treewright.monitor import ReplayError, open_replay
from treewright.monitor.btlog import MAGIC, BtlogError, parse_btlog, read_btlog
from treewright.monitor.livetree import LiveTree, attach_ranges
from treewright.monitor.msgpack import unpackb
from treewright.monitor.timeline import ReportError, from_report

from conftest import DATA, Runner, free_port_pair

# What BehaviorTree.CPP 4.8 does with data/tree1.xml, transition by transition (uid, previous, status):
# a Sequence resets its children to IDLE when it finishes, a SubTree's own Sequence resets before the
# SubTree reports, BT.CPP's SimpleActionNode (Fail) passes through RUNNING.
TREE1 = [
    (1, "IDLE", "RUNNING"), (2, "IDLE", "SUCCESS"), (3, "IDLE", "RUNNING"), (3, "RUNNING", "SUCCESS"),
    (4, "IDLE", "RUNNING"), (5, "IDLE", "RUNNING"), (6, "IDLE", "SUCCESS"), (7, "IDLE", "RUNNING"),
    (7, "RUNNING", "SUCCESS"), (6, "SUCCESS", "IDLE"), (7, "SUCCESS", "IDLE"), (5, "RUNNING", "SUCCESS"),
    (5, "SUCCESS", "IDLE"), (4, "RUNNING", "SUCCESS"), (8, "IDLE", "RUNNING"), (9, "IDLE", "RUNNING"),
    (9, "RUNNING", "FAILURE"), (10, "IDLE", "RUNNING"), (10, "RUNNING", "SUCCESS"), (9, "FAILURE", "IDLE"),
    (10, "SUCCESS", "IDLE"), (8, "RUNNING", "SUCCESS"), (2, "SUCCESS", "IDLE"), (3, "SUCCESS", "IDLE"),
    (4, "SUCCESS", "IDLE"), (8, "SUCCESS", "IDLE"), (1, "RUNNING", "SUCCESS"), (1, "SUCCESS", "IDLE"),
]
NAMES = {1: "seq", 2: "Script", 3: "w1", 4: "sub1", 5: "Sequence", 6: "Script", 7: "Work", 8: "Fallback", 9: "Fail",
         10: "Work"}


@pytest.fixture(scope="module")
def real_log(tmp_path_factory) -> Path:
    """A .btlog written by BT.CPP's FileLogger2 for one run of data/tree1.xml."""

    # BT.CPP 4.8's logger can still write a block twice (its race, see bt_runner's "run"; replay's handling
    # of that is tested on its own below): the tests that compare exact bytes take a run without it.
    for attempt in range(5):
        log = tmp_path_factory.mktemp("btlog") / "run.btlog"
        r = Runner(DATA / "tree1.xml", free_port_pair(), log)
        try:
            assert r.send("run", "done") == "done SUCCESS"
        finally:
            r.stop()
        if not read_btlog(log).notes:
            return log
    raise AssertionError(f"BT.CPP's FileLogger2 wrote a block twice in 5 runs out of 5: {read_btlog(log).notes}")


def test_replay_of_a_real_btlog_gives_btcpps_transitions_in_order(real_log):
    tl = read_btlog(real_log)
    assert [(x.uid, x.previous, x.status) for x in tl.transitions] == TREE1
    assert [x.name for x in tl.transitions][:4] == ["seq", "Script", "w1", "w1"]
    assert {u: n.name for u, n in tl.tree.nodes.items()} == NAMES
    ts = [x.t for x in tl.transitions]
    assert ts == sorted(ts) and 0 <= ts[0] < 5 and ts[-1] - ts[0] < 30
    assert tl.start_epoch > 1.6e9 and not tl.notes
    # the tree the log carries: the SubTree's instance, categories from the log's TreeNodesModel
    assert tl.tree.nodes[4].category == "SubTree" and tl.tree.nodes[4].subtree == "sub1"
    assert tl.tree.nodes[5].tree_id == "Sub" and tl.tree.nodes[5].instance == "sub1"
    assert tl.tree.nodes[3].category == "Action" and tl.tree.nodes[8].category == "Control"
    # the state at a time cursor: after the run every node is IDLE, the completed ones faded with their result
    end = tl.state_at(ts[-1])
    assert end[1] == {"status": "IDLE", "last": "SUCCESS"} and end[9] == {"status": "IDLE", "last": "FAILURE"}
    mid = tl.state_at(tl.transitions[3].t)
    assert mid[3]["status"] in ("SUCCESS", "IDLE") and mid[1]["status"] == "RUNNING"


def test_replay_cli_prints_json_lines_in_time_order(real_log):
    out = subprocess.run([sys.executable, "-m", "treewright", "replay", "--json", str(real_log)],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    assert [(r["uid"], r["previous"], r["status"]) for r in rows] == TREE1
    assert all(set(r) >= {"t", "uid", "name", "status", "previous"} for r in rows)
    assert rows[2]["name"] == "w1"
    text = subprocess.run([sys.executable, "-m", "treewright", "replay", str(real_log)], capture_output=True,
                          text=True, timeout=60)
    assert text.returncode == 0 and "w1" in text.stdout and "IDLE -> RUNNING" in text.stdout


def test_truncated_log_keeps_complete_transitions_and_says_so(real_log):
    data = real_log.read_bytes()
    tl = parse_btlog(data[:-4])
    assert [(x.uid, x.previous, x.status) for x in tl.transitions] == TREE1[:-1]
    assert tl.notes and "ends inside a transition" in tl.notes[0]
    xml_len = struct.unpack_from("<i", data, len(MAGIC) + 1)[0]
    with pytest.raises(BtlogError, match="truncated: it ends inside the tree XML"):
        parse_btlog(data[:len(MAGIC) + 5 + xml_len // 2])
    with pytest.raises(BtlogError, match="truncated: it ends in its header"):
        parse_btlog(data[:len(MAGIC) + 2])
    with pytest.raises(BtlogError, match="before the time of its first transition"):
        parse_btlog(data[:len(MAGIC) + 5 + xml_len + 3])


def test_a_block_the_logger_wrote_twice_is_left_out(real_log):
    """BT.CPP 4.8's FileLogger2: flush() and the writer thread share the stream without a lock, and a
    block of records can land in the file a second time (seen with bt_runner's `tick` x3 then `run`):
    the same records again, their times going back. Replay keeps BT.CPP's transitions once."""
    data = real_log.read_bytes()
    again = data + data[-10 * 9:]
    tl = parse_btlog(again)
    assert [(x.uid, x.previous, x.status) for x in tl.transitions] == TREE1
    assert len(tl.notes) == 1 and "10 transitions the logger wrote a second time" in tl.notes[0]
    ts = [x.t for x in tl.transitions]
    assert ts == sorted(ts)
    # a repeat in the middle: the records after it are kept
    middle = len(data) - 10 * 9
    tl = parse_btlog(data[:middle] + data[middle - 3 * 9:middle] + data[middle:])
    assert [(x.uid, x.previous, x.status) for x in tl.transitions] == TREE1 and "3 transitions" in tl.notes[0]
    # a record whose time goes back and that repeats nothing is kept where it is, with a note
    first = len(MAGIC) + 5 + struct.unpack_from("<i", data, len(MAGIC) + 1)[0] + 8
    tl = parse_btlog(data[:middle] + data[first:first + 6] + struct.pack("<HB", 3, 1) + data[middle:])
    assert len(tl.transitions) == len(TREE1) + 1 and "go back" in tl.notes[0]


def test_foreign_and_damaged_logs_are_refused_with_a_reason(real_log, tmp_path):
    data = real_log.read_bytes()
    with pytest.raises(BtlogError, match="not a BehaviorTree.CPP FileLogger2 log"):
        parse_btlog(b"\x89PNG\r\n\x1a\n" + bytes(100))
    with pytest.raises(BtlogError, match="format version 7"):
        parse_btlog(MAGIC + b"\x07" + data[len(MAGIC) + 1:])
    body = len(MAGIC) + 5 + struct.unpack_from("<i", data, len(MAGIC) + 1)[0] + 8
    bad_uid = bytearray(data)
    struct.pack_into("<H", bad_uid, body + 6, 999)
    with pytest.raises(BtlogError, match="node uid 999"):
        parse_btlog(bytes(bad_uid))
    bad_status = bytearray(data)
    bad_status[body + 8] = 9
    with pytest.raises(BtlogError, match="status code 9"):
        parse_btlog(bytes(bad_status))
    no_uid = MAGIC + b"\x01" + struct.pack("<i", 46) + b'<root><BehaviorTree ID="A"><X/></BehaviorTree></root>'[:46]
    with pytest.raises(BtlogError):
        parse_btlog(no_uid + bytes(8))
    # open_replay and the CLI: a clear message, exit 2
    junk = tmp_path / "junk.btlog"
    junk.write_bytes(b"hello, world\n" * 10)
    with pytest.raises(ReplayError, match="not a BehaviorTree.CPP FileLogger2 log"):
        open_replay(junk)
    out = subprocess.run([sys.executable, "-m", "treewright", "replay", str(junk)], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 2 and "not a BehaviorTree.CPP FileLogger2 log" in out.stderr
    cut = tmp_path / "cut.btlog"
    cut.write_bytes(data[:-4])
    out = subprocess.run([sys.executable, "-m", "treewright", "replay", "--json", str(cut)], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0 and len(out.stdout.splitlines()) == len(TREE1) - 1
    assert "ends inside a transition" in out.stderr


def test_live_tree_maps_onto_the_open_file(real_log):
    from treewright import ide
    from treewright.bt.palette import Palette

    text = (DATA / "tree1.xml").read_text()
    snap = ide.Snapshot(text, Palette())
    doc = ide.tree_graph(snap)

    def with_ranges(n):  # offsets -> (line) as the LSP layer does with ranges
        s, _ = n.pop("span")
        n["range"] = text.count("\n", 0, s)
        for c in n.get("children", []):
            with_ranges(c)

    for t in doc["trees"]:
        with_ranges(t)
    graph = read_btlog(real_log).tree.graph()
    assert attach_ranges(graph, doc) == 10
    lines = {}

    def collect(n):
        lines[n["uid"]] = n.get("range")
        for c in n["children"]:
            collect(c)

    for t in graph["trees"]:
        for c in t["children"]:
            collect(c)
    src = text.splitlines()
    assert 'name="w1"' in src[lines[3]] and 'SubTree ID="Sub"' in src[lines[4]]
    assert "<Work/>" in src[lines[7]] and lines[7] > lines[4] + 5  # the SubTree's Work, in tree Sub
    assert "<Fail/>" in src[lines[9]]
    # a node whose ID differs from the file's is not mapped
    graph2 = read_btlog(real_log).tree.graph()
    doc2 = json.loads(json.dumps(doc).replace('"Fail"', '"Other"'))
    assert attach_ranges(graph2, doc2) == 9


def test_replay_of_a_simulation_trace_follows_the_executor():
    """A Treewright simulation trace (report.json's seeds[].trace) gives the executor's own status
    changes, in its order, less what a trace does not hold (resets to IDLE)."""
    from treewright.sim.executor import Executor, Status, scripted_leaf

    xml = """<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M">
      <Sequence><Go name="a"/><Fallback><Check/><Go name="b"/></Fallback><Repeat num_cycles="2"><Go name="c"/></Repeat></Sequence>
    </BehaviorTree></root>"""
    leaves = {"Go": scripted_leaf([Status.RUNNING, Status.SUCCESS]), "Check": scripted_leaf([Status.FAILURE])}
    ex = Executor.from_text(xml, leaves)
    ex.run(dt=0.5, max_time=30)
    report = {"seeds": [{"seed": 3, "passed": True, "trace": [e.to_dict() for e in ex.trace], "path": [[0.0, 1, 2], [1.5, 2, 3]]}]}
    tl = from_report(report)
    got = [(x.t, x.uid, x.previous, x.status) for x in tl.transitions]
    truth = [(t, uid, str(p), str(n)) for t, uid, p, n in ex.status_changes if str(n) != "IDLE"]
    by_uid = {}
    for t, uid, p, n in truth:
        by_uid.setdefault(uid, []).append((t, n))
    for uid, seq in by_uid.items():  # each node: the executor's own results, at its times
        assert [(t, s) for t, u, _, s in got if u == uid] == seq
    assert [s for *_, s in got] .count("FAILURE") == 1
    names = [x.name for x in tl.transitions]
    assert names.index("a") < names.index("Check") < names.index("b") < names.index("c")
    assert tl.robot_path == [[0.0, 1.0, 2.0], [1.5, 2.0, 3.0]]
    with pytest.raises(ReportError, match="no \"seeds\""):
        from_report({"task": "x"})
    with pytest.raises(ReportError, match="no seed 9"):
        from_report(report, seed=9)


def test_msgpack_decoder():
    assert unpackb(bytes([0x82, 0xA1, 0x78, 0x01, 0xA1, 0x79, 0x92, 0xCB]) + struct.pack(">d", 1.5) + bytes([0xC3])) == \
        {"x": 1, "y": [1.5, True]}
    assert unpackb(bytes([0xD1, 0xFF, 0x00])) == -256
    with pytest.raises(ValueError):
        unpackb(bytes([0x92, 0x01]))
