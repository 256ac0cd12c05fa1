"""A client of BehaviorTree.CPP's Groot2 publisher (``BT::Groot2Publisher``, the protocol of
``groot2_protocol.h``, version 2; read from BT.CPP 4.8 and 4.10, which speak the same messages).

The publisher binds two ZeroMQ sockets: a REP server on port P (default 1667) and a PUB socket on
P + 1. Every request is a multipart message whose first part is 6 bytes: the protocol (2), the
request type (one character) and a random uint32 id (little-endian); some requests carry a second
part. A reply repeats the 6 bytes and adds the 16-byte UUID of the publisher instance (meant to be new
each time a publisher starts; BT.CPP 4.8 as behaviortreepy builds it gives the same one in every
process, so the client also watches the connection itself: ``peer_lost``), then the payload; a
refused request is answered ``["error", message]``.

- ``T`` full tree: the tree XML (``WriteTreeToXML`` with ``_uid`` on every node);
- ``S`` status: 3 bytes per node, uint16 uid + uint8 status, where 10 + s means "IDLE after s";
- ``B`` blackboard (part 2: instance names joined by ';'): a MessagePack map name -> {key: value};
- ``r`` recording (part 2: "start" | "stop"): "start" answers the publisher's wall clock in
  microseconds; from then on it keeps the last 1000 transitions;
- ``t`` transitions since the last ``t``: 9 bytes each, 6 bytes of microseconds since the recording
  started, uint16 uid, uint8 status;
- hooks (breakpoints): ``I`` insert (part 2: JSON {enabled, uid, mode 0 breakpoint | 1 replace,
  once, desired_status, position 0 pre-tick}), ``R`` remove, ``U`` unlock a breakpoint that was
  reached (JSON {uid, desired_status, position, remove_when_done}; desired_status SKIPPED lets the
  node tick, SUCCESS or FAILURE replace its tick), ``D`` dump, ``A`` remove all, ``X`` disable all.
  BT.CPP calls a pre-tick hook on every tick of a node that has not finished, so a breakpoint on a
  node that stays RUNNING stops the tree again at its next tick (resume with remove=True to go on).
  A reached breakpoint blocks the tree's thread and is announced on the PUB socket as
  [6-byte header of type ``N``, the uid as text]. The publisher disables every hook when no request
  arrived for its heartbeat delay (5 s): a client keeps polling while it holds breakpoints.
"""
from __future__ import annotations

import json
import random
import struct
import threading

from ..bt.status import CODES, from_groot2
from .msgpack import unpackb

PROTOCOL = 2
FULLTREE, STATUS, BLACKBOARD = b"T", b"S", b"B"
HOOK_INSERT, HOOK_REMOVE, BREAKPOINT_REACHED, BREAKPOINT_UNLOCK = b"I", b"R", b"N", b"U"
HOOKS_DUMP, REMOVE_ALL_HOOKS, DISABLE_ALL_HOOKS = b"D", b"A", b"X"
TOGGLE_RECORDING, GET_TRANSITIONS = b"r", b"t"
NAMES = {FULLTREE: "full tree", STATUS: "status", BLACKBOARD: "blackboard", HOOK_INSERT: "insert hook",
         HOOK_REMOVE: "remove hook", BREAKPOINT_UNLOCK: "unlock breakpoint", HOOKS_DUMP: "hooks",
         REMOVE_ALL_HOOKS: "remove all hooks", DISABLE_ALL_HOOKS: "disable hooks",
         TOGGLE_RECORDING: "recording", GET_TRANSITIONS: "transitions"}
DEFAULT_PORT = 1667
REQUEST_HEADER = 6
REPLY_HEADER = 22
#: the publisher keeps at most this many transitions between two ``t`` requests (BT.CPP 4.8 and 4.10)
RECORDING_BUFFER = 1000


class Groot2Error(Exception):
    """The publisher refused a request, or answered something this client cannot read."""


class NoAnswer(Groot2Error):
    """Nothing answered in time: no publisher there, or a process that does not speak ZeroMQ."""


class NotAPublisher(Groot2Error):
    """Something answered, but not with the Groot2 protocol."""


def _zmq():
    try:
        import zmq
    except ImportError:  # pragma: no cover - pyzmq is pinned in server/requirements.txt
        raise Groot2Error("the live monitor needs pyzmq (pip install -r server/requirements.txt)") from None
    return zmq


class Groot2Client:
    """Request/reply with one publisher. Not thread-safe: one thread uses one client (the lock only
    keeps a ``close`` from another thread safe)."""

    def __init__(self, host: str = "localhost", port: int = DEFAULT_PORT, timeout: float = 2.0):
        zmq = _zmq()
        self.host, self.port, self.timeout = host, int(port), float(timeout)
        self.endpoint = f"tcp://{host}:{self.port}"
        self._ctx = zmq.Context()
        self._sock = None
        self._events = None  # the socket's connection events (zmq_socket_monitor)
        self._lost = False
        self._lock = threading.Lock()
        self.uuid: str | None = None  # of the last reply: changes when the publisher restarts

    # ---- transport ---------------------------------------------------------------------------
    def _socket(self):
        zmq = _zmq()
        if self._sock is None:
            s = self._ctx.socket(zmq.REQ)
            s.setsockopt(zmq.LINGER, 0)
            s.setsockopt(zmq.SNDTIMEO, int(self.timeout * 1000))
            # connection events tell a restarted publisher from a running one: the instance UUID of
            # BT.CPP 4.8 as built in behaviortreepy is the same in every process (a deterministic
            # std::random_device), so a new process with the same tree would otherwise go unnoticed
            self._events = s.get_monitor_socket(zmq.EVENT_CONNECTED | zmq.EVENT_DISCONNECTED)
            s.connect(self.endpoint)
            self._sock = s
        return self._sock

    def _drop_socket(self) -> None:
        if self._sock is not None:
            try:
                self._sock.disable_monitor()
            except Exception:  # noqa: BLE001 - the socket is going away either way
                pass
            if self._events is not None:
                self._events.close(linger=0)
                self._events = None
            self._sock.close(linger=0)
            self._sock = None
        self._lost = False

    def peer_lost(self) -> bool:
        """Whether the connection to the publisher dropped since the last call (its process ended or
        restarted; ZeroMQ reconnects by itself). A new socket starts with none."""
        zmq = _zmq()
        with self._lock:
            if self._events is None:
                return False
            from zmq.utils.monitor import parse_monitor_message

            while self._events.poll(0, zmq.POLLIN):
                ev = parse_monitor_message(self._events.recv_multipart())
                if ev["event"] == zmq.EVENT_DISCONNECTED:
                    self._lost = True
            lost, self._lost = self._lost, False
            return lost

    def request(self, kind: bytes, payload: bytes | None = None, timeout: float | None = None) -> list[bytes]:
        """Send one request and return the reply's payload parts; sets ``uuid``. Raises NoAnswer after
        ``timeout`` seconds (the socket is then rebuilt, so the next request starts clean)."""
        zmq = _zmq()
        wait = self.timeout if timeout is None else float(timeout)
        with self._lock:
            if self._ctx is None:
                raise Groot2Error("the client is closed")
            s = self._socket()
            rid = random.getrandbits(32)
            parts = [struct.pack("<BcI", PROTOCOL, kind, rid)] + ([payload] if payload is not None else [])
            try:
                s.send_multipart(parts)
            except zmq.Again:
                self._drop_socket()
                raise NoAnswer(self._no_answer(wait)) from None
            if not s.poll(int(wait * 1000), zmq.POLLIN):
                self._drop_socket()
                raise NoAnswer(self._no_answer(wait))
            reply = s.recv_multipart()
        name = NAMES.get(kind, kind.decode("latin-1"))
        if reply and reply[0] == b"error":
            msg = reply[1].decode("utf-8", "replace") if len(reply) > 1 else "no reason given"
            raise Groot2Error(f"the publisher at {self.endpoint} refused the {name} request: {msg}")
        head = reply[0] if reply else b""
        if len(head) != REPLY_HEADER:
            raise NotAPublisher(self._not_publisher(f"its reply starts with {len(head)} bytes, not the {REPLY_HEADER} of a "
                                                    "Groot2 reply header"))
        proto, rkind, rrid = struct.unpack_from("<BcI", head)
        if proto != PROTOCOL or rkind != kind or rrid != rid:
            raise NotAPublisher(self._not_publisher(
                f"its reply header says protocol {proto}, request {rkind!r}, id {rrid} (asked: protocol {PROTOCOL}, "
                f"{kind!r}, id {rid})"))
        self.uuid = head[6:22].hex()
        return reply[1:]

    def _no_answer(self, wait: float) -> str:
        return (f"no Groot2 publisher answered at {self.endpoint} within {wait:g} s: is a BehaviorTree.CPP tree "
                f"running there with a Groot2Publisher on port {self.port} (BT::Groot2Publisher publisher(tree, "
                f"{self.port}))? Check the host, the port and any firewall between.")

    def _not_publisher(self, why: str) -> str:
        return f"{self.endpoint} answered, but it is not a BehaviorTree.CPP Groot2 publisher: {why}"

    def close(self) -> None:
        with self._lock:
            self._drop_socket()
            if self._ctx is not None:
                self._ctx.term()
                self._ctx = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # ---- requests ----------------------------------------------------------------------------
    def _one(self, parts: list[bytes], what: str) -> bytes:
        if not parts:
            raise NotAPublisher(self._not_publisher(f"its {what} reply has no payload"))
        return parts[0]

    def full_tree(self) -> str:
        xml = self._one(self.request(FULLTREE), "full tree")
        return xml.decode("utf-8", "replace")

    def status(self) -> dict[int, tuple[str, str | None]]:
        """{uid: (status, last result of a node gone IDLE)}."""
        data = self._one(self.request(STATUS), "status")
        if len(data) % 3:
            raise NotAPublisher(self._not_publisher(f"its status reply has {len(data)} bytes, not 3 per node"))
        out = {}
        for off in range(0, len(data), 3):
            uid, code = struct.unpack_from("<HB", data, off)
            try:
                out[uid] = from_groot2(code)
            except ValueError:
                raise NotAPublisher(self._not_publisher(f"node {uid} has status code {code}")) from None
        return out

    def blackboard(self, names: list[str]) -> dict:
        """{instance name: {key: value}} for the names the publisher knows (others are left out)."""
        data = self._one(self.request(BLACKBOARD, ";".join(names).encode()), "blackboard")
        try:
            out = unpackb(data) if data else {}
        except ValueError as e:
            raise Groot2Error(f"the blackboard reply of {self.endpoint} cannot be read: {e}") from None
        return out if isinstance(out, dict) else {}

    def start_recording(self) -> int:
        """Start (or restart) the publisher's recording; the publisher's wall clock in microseconds."""
        parts = self.request(TOGGLE_RECORDING, b"start")
        try:
            return int(self._one(parts, "recording").decode())
        except ValueError:
            raise NotAPublisher(self._not_publisher("its recording reply is not a time")) from None

    def stop_recording(self) -> None:
        self.request(TOGGLE_RECORDING, b"stop")

    def transitions(self) -> list[tuple[int, int, int]]:
        """[(microseconds since the recording started, uid, status code)] since the last call."""
        data = self._one(self.request(GET_TRANSITIONS), "transitions")
        if len(data) % 9:
            raise NotAPublisher(self._not_publisher(f"its transitions reply has {len(data)} bytes, not 9 per transition"))
        out = []
        for off in range(0, len(data), 9):
            usec = int.from_bytes(data[off:off + 6], "little")
            uid, code = struct.unpack_from("<HB", data, off + 6)
            out.append((usec, uid, code))
        return out

    # ---- hooks (breakpoints) -----------------------------------------------------------------
    def set_breakpoint(self, uid: int, once: bool = False) -> None:
        """Stop before node ``uid`` ticks, until ``resume``."""
        self._hook(uid, 0, "SKIPPED", once)

    def set_replacement(self, uid: int, status: str, once: bool = False) -> None:
        """Node ``uid`` returns ``status`` (SUCCESS or FAILURE) instead of ticking, without stopping."""
        self._hook(uid, 1, _result(status), once)

    def _hook(self, uid: int, mode: int, status: str, once: bool) -> None:
        hook = {"enabled": True, "uid": int(uid), "mode": mode, "once": bool(once), "desired_status": status,
                "position": 0}
        self.request(HOOK_INSERT, json.dumps(hook).encode())

    def resume(self, uid: int, status: str = "SKIPPED", remove: bool = False) -> None:
        """Release the breakpoint reached at ``uid``: SKIPPED lets the node tick as usual, SUCCESS or
        FAILURE returns that result without ticking it; ``remove`` drops the breakpoint too."""
        status = "SKIPPED" if status in ("SKIPPED", "CONTINUE", "") else _result(status)
        body = {"uid": int(uid), "desired_status": status, "position": 0, "remove_when_done": bool(remove)}
        self.request(BREAKPOINT_UNLOCK, json.dumps(body).encode())

    def remove_hook(self, uid: int) -> None:
        self.request(HOOK_REMOVE, json.dumps({"uid": int(uid), "position": 0}).encode())

    def remove_all_hooks(self) -> None:
        self.request(REMOVE_ALL_HOOKS)

    def hooks(self) -> list[dict]:
        data = self._one(self.request(HOOKS_DUMP), "hooks")
        try:
            out = json.loads(data.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            raise NotAPublisher(self._not_publisher("its hooks reply is not JSON")) from None
        return out if isinstance(out, list) else []


def _result(status: str) -> str:
    s = str(status).upper()
    if s not in ("SUCCESS", "FAILURE") or s not in CODES:
        raise ValueError(f"a breakpoint can return SUCCESS or FAILURE, not {status!r}")
    return s


class BreakpointListener:
    """The publisher's PUB socket (port + 1): the uids of breakpoints as they are reached."""

    def __init__(self, host: str = "localhost", port: int = DEFAULT_PORT):
        zmq = _zmq()
        self._ctx = zmq.Context()
        self._sock = self._ctx.socket(zmq.SUB)
        self._sock.setsockopt(zmq.LINGER, 0)
        self._sock.setsockopt(zmq.SUBSCRIBE, b"")
        self._sock.connect(f"tcp://{host}:{int(port) + 1}")

    def poll(self, timeout: float = 0.0) -> list[int]:
        zmq = _zmq()
        out = []
        wait = int(timeout * 1000)
        while self._sock.poll(wait, zmq.POLLIN):
            parts = self._sock.recv_multipart()
            wait = 0
            if len(parts) >= 2 and len(parts[0]) == REQUEST_HEADER and parts[0][1:2] == BREAKPOINT_REACHED:
                try:
                    out.append(int(parts[1].decode()))
                except ValueError:
                    pass
        return out

    def close(self) -> None:
        self._sock.close(linger=0)
        self._ctx.term()
