"""`treewright monitor` and `treewright replay`: a running tree's status changes, or a log's, in a terminal."""
from __future__ import annotations

import json
import sys
import threading
import time

from ..errors import UsageError
from ..monitor import ReplayError, open_replay

_FORMAT = ("Each status change is one line: time (s), [uid], node name (its name attribute, else its ID), "
           "previous -> new status (BehaviorTree.CPP's names: IDLE RUNNING SUCCESS FAILURE SKIPPED). With --json, "
           "one JSON object per line with keys t, uid, name, status, previous.")


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "monitor", help="print the status changes of a running BehaviorTree.CPP tree (Groot2 publisher)",
        description="Connect to the Groot2 publisher of a running BehaviorTree.CPP 4 tree (BT::Groot2Publisher, "
                    "ZeroMQ, port P for requests and P+1 for breakpoints) and print every node's status changes "
                    "as BT.CPP records them, until --duration runs out or Ctrl-C. No node limit. When the "
                    "publisher stops answering the monitor says so on stderr and reconnects when it is back (a new "
                    "tree is announced). " + _FORMAT + " Exit 0; 2 when nothing answered the first time.")
    p.add_argument("--host", default="localhost", help="the robot's host name or address (default localhost)")
    p.add_argument("--port", type=int, default=1667, help="the publisher's port (default 1667, BT.CPP's default)")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="stop after S seconds (default: run until interrupted)")
    p.add_argument("--timeout", type=float, default=3.0, metavar="S",
                   help="seconds to wait for the publisher's first answer (default 3)")
    p.add_argument("--blackboard", action="store_true", help="also print the blackboards (every 0.5 s, when changed)")
    p.add_argument("--json", action="store_true", help="one JSON object per status change (t, uid, name, status, previous)")
    p.set_defaults(func=run_monitor)

    r = subparsers.add_parser(
        "replay", help="print the status changes of a .btlog (BT.CPP FileLogger2) or a simulation report.json",
        description="Read a log written by BehaviorTree.CPP's FileLogger2 (.btlog, the file Groot2 replays) or a "
                    "Treewright simulation report (report.json from `treewright simulate --report DIR`) and print "
                    "its status changes in time order. " + _FORMAT + " A log cut inside its last transition keeps "
                    "the complete ones (a note on stderr). Exit 0; 2 when the file is not such a log or is damaged.")
    r.add_argument("file", metavar="FILE", help="a .btlog or a report.json")
    r.add_argument("--seed", type=int, default=None,
                   help="report.json: the seed to replay (default: the first that failed, else the first)")
    r.add_argument("--json", action="store_true", help="one JSON object per status change (t, uid, name, status, previous)")
    r.set_defaults(func=run_replay)


def _line(item: dict, as_json: bool) -> str:
    if as_json:
        return json.dumps(item, separators=(",", ":"))
    return f"{item['t']:10.3f}s  [{item['uid']:>3}] {item['name']:<24} {item['previous']:>7} -> {item['status']}"


def run_replay(args) -> int:
    try:
        tl = open_replay(args.file, args.seed)
    except ReplayError as e:
        raise UsageError(str(e)) from None
    for n in tl.notes:
        print(f"treewright replay: note: {n}", file=sys.stderr)
    out = sys.stdout  # a closed pipe (`| head`) is treewright.cli.main's to handle, as for every command
    for x in tl.transitions:
        out.write(_line(x.to_dict(), args.json) + "\n")
    out.flush()
    return 0


def run_monitor(args) -> int:
    from ..monitor.live import Groot2Error, Monitor  # the Groot2 client (ZeroMQ) loads for `monitor` only

    if not 0 < args.port < 65535:
        raise UsageError(f"--port must be between 1 and 65534 (the publisher also uses port + 1), not {args.port}")
    done = threading.Event()
    last_bb: list = [None]

    def on_event(ev: dict) -> None:
        k = ev["kind"]
        try:
            if k == "transitions":
                for item in ev["items"]:
                    sys.stdout.write(_line(item, args.json) + "\n")
                sys.stdout.flush()
            elif k == "connected":
                n = len(ev["state"])
                what = "a new tree" if ev["changed"] else ("the same tree" if ev["reconnect"] else "tree")
                print(f"treewright monitor: connected to {ev['endpoint']}: {what}, {n} nodes", file=sys.stderr)
            elif k == "blackboard":
                if ev["data"] != last_bb[0]:
                    last_bb[0] = ev["data"]
                    if args.json:
                        print(json.dumps({"blackboard": ev["data"]}, separators=(",", ":")), flush=True)
                    else:
                        print(f"blackboard: {json.dumps(ev['data'])}", flush=True)
            elif k in ("disconnected", "note"):
                print(f"treewright monitor: {ev['message']}", file=sys.stderr)
            elif k == "breakpoint":
                print(f"treewright monitor: the tree stopped at a breakpoint before [{ev['uid']}] {ev['name']}",
                      file=sys.stderr)
            elif k == "stopped":
                done.set()
        except BrokenPipeError:
            done.set()

    mon = Monitor(args.host, args.port, on_event, timeout=args.timeout, blackboard=args.blackboard)
    try:
        mon.connect()
    except Groot2Error as e:
        mon.stop()
        raise UsageError(str(e)) from None
    mon.start()
    try:
        end = None if args.duration is None else time.monotonic() + max(0.0, args.duration)
        while not done.is_set():
            left = None if end is None else end - time.monotonic()
            if left is not None and left <= 0:
                break
            done.wait(0.2 if left is None else min(0.2, left))
    finally:
        mon.stop()
    return 0
