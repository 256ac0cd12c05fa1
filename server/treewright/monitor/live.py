"""Following a running tree: a ``Monitor`` polls one Groot2 publisher in a thread of its own and
reports what it sees as events (plain dicts) to a callback, so neither a terminal nor the language
server's event loop ever waits on the network.

It asks for the tree and the status of every node, starts the publisher's recording and then fetches
the recorded transitions every ``poll_interval`` (BT.CPP's own order and timestamps, not samples of
the status), the blackboard when asked, and breakpoints as they are reached. When the publisher stops
answering it says so and retries; when the connection dropped and a publisher answers again, or one
with another instance UUID answers (the robot restarted, or the process built another tree), it reads
the tree again and says whether it changed.

Events (``kind``):
- ``connected``: {endpoint, uuid, graph, state: {uid: {status, last}}, breakpoints (the uids the publisher
  holds a breakpoint for), changed (a different tree than before), reconnect (not the first contact)}
- ``transitions``: {items: [Transition.to_dict()]} in BT.CPP's order
- ``blackboard``: {data: {instance: {key: value}}}
- ``breakpoint``: {uid, name}: the tree stopped before this node; ``resume`` lets it go on
- ``disconnected``: {message}; ``note``: {message}; ``error``: {message} (a command failed); ``stopped``
"""
from __future__ import annotations

import queue
import threading
import time
from concurrent.futures import Future
from typing import Callable

from ..bt.status import name_of
from .groot2 import RECORDING_BUFFER, BreakpointListener, Groot2Client, Groot2Error, NoAnswer, NotAPublisher
from .livetree import LiveTree, TreeXmlError
from .timeline import TransitionBuilder

Event = dict


class Monitor:
    def __init__(self, host: str, port: int, on_event: Callable[[Event], None], *, timeout: float = 2.0,
                 poll_interval: float = 0.05, retry_interval: float = 1.0, blackboard_interval: float = 0.5,
                 blackboard: bool = False):
        self.host, self.port = host, int(port)
        self.endpoint = f"tcp://{host}:{self.port}"
        self.on_event = on_event
        self.timeout, self.poll_interval, self.retry_interval = timeout, poll_interval, retry_interval
        self.blackboard_interval = blackboard_interval
        self.want_blackboard = blackboard
        self.client = Groot2Client(host, port, timeout)
        self.listener: BreakpointListener | None = None
        self.tree: LiveTree | None = None
        self.uuid: str | None = None
        self.builder: TransitionBuilder | None = None
        self.connected = False
        self._t0_usec: int | None = None  # publisher clock at the first recording start: t = 0
        self._rec_usec = 0  # publisher clock at the current recording start
        self._stop = threading.Event()
        self._commands: queue.Queue = queue.Queue()
        self._thread: threading.Thread | None = None
        self._last_bb = 0.0
        self._breakpoints: set[int] = set()

    # ---- life cycle --------------------------------------------------------------------------
    def connect(self) -> Event:
        """First contact, in the calling thread: raises NoAnswer (nothing answered within the timeout)
        or NotAPublisher / Groot2Error with a message that says what answered instead. Returns the
        ``connected`` event (also sent to the callback)."""
        ev = self._contact(reconnect=False)
        self.on_event(ev)
        return ev

    def start(self) -> "Monitor":
        """Follow the publisher in a daemon thread (after ``connect``)."""
        self._thread = threading.Thread(target=self._loop, name=f"treewright-monitor-{self.port}", daemon=True)
        self._thread.start()
        return self

    def stop(self, wait: float = 3.0) -> None:
        self._stop.set()
        t = self._thread
        if t is not None and t is not threading.current_thread():
            t.join(wait)
        if t is None or not t.is_alive():
            self._close()

    def _close(self) -> None:
        if self.connected and self._breakpoints:
            try:  # a tree left waiting at a breakpoint would wait until the publisher's heartbeat runs out
                self.client.remove_all_hooks()
            except Groot2Error:
                pass
        try:
            self.client.stop_recording() if self.connected else None
        except Groot2Error:
            pass
        self.client.close()
        if self.listener is not None:
            self.listener.close()
            self.listener = None

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    # ---- commands (any thread; run in the monitor's thread) -----------------------------------
    def call(self, fn: Callable[[], object]) -> Future:
        fut: Future = Future()
        if not self.running:
            fut.set_exception(Groot2Error("the monitor is not running"))
        else:
            self._commands.put((fn, fut))
        return fut

    def set_breakpoint(self, uid: int) -> Future:
        def do():
            self.client.set_breakpoint(uid)
            self._breakpoints.add(uid)
        return self.call(do)

    def clear_breakpoint(self, uid: int) -> Future:
        def do():
            self._breakpoints.discard(uid)
            self.client.remove_hook(uid)
        return self.call(do)

    def resume(self, uid: int, status: str = "SKIPPED", remove: bool = False) -> Future:
        """Let the tree go on from the breakpoint at ``uid``: SKIPPED ticks the node, SUCCESS or
        FAILURE returns that instead; ``remove`` drops the breakpoint too."""
        def do():
            self.client.resume(uid, status, remove)
            if remove:
                self._breakpoints.discard(uid)
        return self.call(do)

    def blackboard(self) -> Future:
        return self.call(self._blackboard)

    # ---- the loop ----------------------------------------------------------------------------
    def _contact(self, reconnect: bool) -> Event:
        xml = self.client.full_tree()
        uuid = self.client.uuid
        try:
            tree = LiveTree.from_xml(xml)
        except TreeXmlError as e:
            raise NotAPublisher(f"{self.endpoint} sent a tree that cannot be read: {e}") from None
        changed = self.tree is not None and tree.xml != self.tree.xml
        self.client.peer_lost()  # what dropped before this contact is seen now
        status = self.client.status()
        rec = self.client.start_recording()
        if self._t0_usec is None:
            self._t0_usec = rec
        self._rec_usec = rec
        self.tree, self.uuid = tree, uuid
        self.builder = TransitionBuilder(tree, {u: s for u, (s, _) in status.items()})
        if self.listener is None:
            self.listener = BreakpointListener(self.host, self.port)
        self.connected = True
        self._breakpoints = {h.get("uid") for h in self._hooks() if isinstance(h, dict)}
        state = {u: {"status": s, "last": last} for u, (s, last) in status.items()}
        return {"kind": "connected", "endpoint": self.endpoint, "uuid": uuid, "graph": tree.graph(), "state": state,
                "breakpoints": sorted(u for u in self._breakpoints if isinstance(u, int)),
                "changed": changed, "reconnect": reconnect, "t": self._now()}

    def _hooks(self) -> list:
        try:
            return self.client.hooks()
        except Groot2Error:
            return []

    def _now(self) -> float:
        return (time.time() * 1e6 - (self._t0_usec or time.time() * 1e6)) / 1e6

    def _blackboard(self) -> dict:
        data = self.client.blackboard(self.tree.blackboard_names()) if self.tree else {}
        self.on_event({"kind": "blackboard", "data": data})
        return data

    def _loop(self) -> None:
        try:
            while not self._stop.is_set():
                if not self.connected:
                    if self._stop.wait(self.retry_interval):
                        break
                    try:
                        self.on_event(self._contact(reconnect=True))
                    except NoAnswer:
                        continue
                    except Groot2Error as e:
                        self.on_event({"kind": "note", "message": str(e)})
                        continue
                self._run_commands()
                try:
                    self._poll()
                except NoAnswer as e:
                    self.connected = False
                    self.on_event({"kind": "disconnected", "message": f"{e} Retrying every {self.retry_interval:g} s."})
                except Groot2Error as e:
                    self.on_event({"kind": "note", "message": str(e)})
                self._stop.wait(self.poll_interval)
        finally:
            self._close()
            self.on_event({"kind": "stopped"})

    def _run_commands(self) -> None:
        while True:
            try:
                fn, fut = self._commands.get_nowait()
            except queue.Empty:
                return
            try:
                fut.set_result(fn())
            except Exception as e:  # the caller gets it; the loop goes on
                fut.set_exception(e)

    def _poll(self) -> None:
        raw = self.client.transitions()
        if self.client.uuid != self.uuid or self.client.peer_lost():  # another publisher instance answers
            self.on_event(self._contact(reconnect=True))
            return
        if raw:
            items = []
            for usec, uid, code in raw:
                try:
                    status = name_of(code)
                    tr = self.builder.add((self._rec_usec + usec - self._t0_usec) / 1e6, uid, status)
                except (KeyError, ValueError):
                    continue
                items.append(tr.to_dict())
            self.on_event({"kind": "transitions", "items": items})
            if len(raw) >= RECORDING_BUFFER:
                self.on_event({"kind": "note", "message": (
                    f"the publisher keeps {RECORDING_BUFFER} transitions between two polls and had that many: "
                    "older ones may be missing (the tree changes faster than the monitor polls)")})
        if self.listener is not None:
            for uid in self.listener.poll(0):
                self.on_event({"kind": "breakpoint", "uid": uid, "name": self.tree.name_of(uid) if self.tree else str(uid)})
        if self.want_blackboard and time.monotonic() - self._last_bb >= self.blackboard_interval:
            self._last_bb = time.monotonic()
            self._blackboard()

