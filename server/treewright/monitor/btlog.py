"""BehaviorTree.CPP's FileLogger2 log (``.btlog``, what Groot2 replays), read from the format its
writer produces (``bt_file_logger_v2.cpp``, BT.CPP 4.x):

- the 18 bytes ``BTCPP4-FileLogger2`` and one byte, the format version (1);
- a little-endian int32 N, then N bytes: the tree XML (``WriteTreeToXML`` with ``_uid`` metadata);
- a little-endian int64: the wall-clock time of the first transition's origin, microseconds since 1970;
- then 9 bytes per transition: 6 bytes of microseconds since that origin (little-endian), a uint16
  node uid, a uint8 NodeStatus (0 IDLE, 1 RUNNING, 2 SUCCESS, 3 FAILURE, 4 SKIPPED).

A log that ends inside a transition (the writer was still running, or the file was cut) keeps its
complete transitions and says how many bytes it left out; records written a second time (BT.CPP 4.8's
writer thread and ``flush()`` share the file stream without a lock: a block of records appears again,
its times going back) are left out and counted in a note; anything else that does not fit is a
``BtlogError`` whose message says where the file stops making sense.
"""
from __future__ import annotations

import struct
from pathlib import Path

from ..bt.files import read_regular
from ..bt.status import name_of
from .livetree import LiveTree, TreeXmlError
from .timeline import Timeline, TransitionBuilder

MAGIC = b"BTCPP4-FileLogger2"
VERSION = 1
RECORD = 9
#: the largest log read (9 bytes per transition: about 28 million transitions; each one is kept in memory)
MAX_BYTES = 256 * 1024**2


class BtlogError(ValueError):
    """A file that is not a FileLogger2 log or is damaged; the message says what and where."""


def is_btlog(head: bytes) -> bool:
    return head.startswith(MAGIC)


def parse_btlog(data: bytes, name: str = "the log") -> Timeline:
    if not data.startswith(MAGIC):
        hint = ""
        if data.startswith(b"\x00") or b"BTCPP" not in data[:64]:
            hint = (" (Groot 1's .fbl logs and BT.CPP 3's FileLogger are another format; write a .btlog with "
                    "BT::FileLogger2 of BehaviorTree.CPP 4)")
        raise BtlogError(f"{name} is not a BehaviorTree.CPP FileLogger2 log: it does not start with "
                         f"\"{MAGIC.decode()}\"{hint}")
    pos = len(MAGIC)
    if len(data) < pos + 1 + 4:
        raise BtlogError(f"{name} is truncated: it ends in its header ({len(data)} bytes)")
    version = data[pos]
    if version != VERSION:
        raise BtlogError(f"{name} is FileLogger2 format version {version}; Treewright reads version {VERSION} "
                         "(BehaviorTree.CPP 4.x)")
    (size,) = struct.unpack_from("<i", data, pos + 1)
    pos += 5
    if size <= 0:
        raise BtlogError(f"{name} is damaged: its tree XML has length {size}")
    if len(data) < pos + size:
        raise BtlogError(f"{name} is truncated: it ends inside the tree XML ({len(data) - pos} of {size} bytes)")
    try:
        xml = data[pos:pos + size].decode("utf-8")
    except UnicodeDecodeError as e:
        raise BtlogError(f"{name} is damaged: its tree XML is not UTF-8 (byte {pos + e.start})") from None
    pos += size
    try:
        tree = LiveTree.from_xml(xml)
    except TreeXmlError as e:
        raise BtlogError(f"{name}: {e}") from None
    if len(data) < pos + 8:
        raise BtlogError(f"{name} is truncated: it ends before the time of its first transition")
    (first_usec,) = struct.unpack_from("<q", data, pos)
    pos += 8
    body = len(data) - pos
    whole = body - body % RECORD
    notes = []
    if body % RECORD:
        notes.append(f"the log ends inside a transition: its last {body % RECORD} bytes are left out "
                     "(the logger was still writing, or the file was cut)")
    records: list[tuple[int, int, int]] = []  # (usec, uid, status code), a repeated block left out
    repeated = 0
    copy_at: int | None = None  # in a repeated block: the index of the record the next one would repeat
    back = 0  # records whose time goes back and that repeat nothing
    for off in range(pos, pos + whole, RECORD):
        usec = int.from_bytes(data[off:off + 6], "little")
        uid, code = struct.unpack_from("<HB", data, off + 6)
        k = (off - pos) // RECORD
        try:
            name_of(code)
        except ValueError:
            raise BtlogError(f"{name} is damaged: transition {k + 1} (byte {off}) has status code {code}") from None
        if uid not in tree.nodes:
            raise BtlogError(f"{name} is damaged: transition {k + 1} (byte {off}) names node uid {uid}, which its "
                             f"tree does not have (uids {min(tree.nodes)}-{max(tree.nodes)})")
        rec = (usec, uid, code)
        if copy_at is not None:
            if copy_at < len(records) and records[copy_at] == rec:
                copy_at += 1
                repeated += 1
                continue
            copy_at = None
        if records and usec < records[-1][0]:
            j = _repeats(records, rec)
            if j is not None:
                copy_at, repeated = j + 1, repeated + 1
                continue
            back += 1
        records.append(rec)
    if repeated:
        notes.append(f"{repeated} transition{'s' if repeated != 1 else ''} the logger wrote a second time (the same "
                     "records again, their times going back, as BT.CPP 4.8's FileLogger2 does when flush() runs "
                     "while its writer thread writes) are left out")
    if back:
        notes.append(f"the times of {back} transition{'s' if back != 1 else ''} go back; they are kept in the "
                     "log's order")
    b = TransitionBuilder(tree)
    out = [b.add(usec / 1e6, uid, name_of(code)) for usec, uid, code in records]
    return Timeline(tree, out, "btlog", first_usec / 1e6, notes)


#: how far back a record whose time goes back is looked for among the ones already read
_REPEAT_WINDOW = 4096


def _repeats(records: list[tuple[int, int, int]], rec: tuple[int, int, int]) -> int | None:
    """The index of the latest record equal to ``rec`` (same time, node and status) among those at or
    after its time, within the last _REPEAT_WINDOW records; None when it repeats none."""
    stop = max(-1, len(records) - 1 - _REPEAT_WINDOW)
    for j in range(len(records) - 1, stop, -1):
        if records[j][0] < rec[0]:
            return None
        if records[j] == rec:
            return j
    return None


def read_btlog(path: str | Path) -> Timeline:
    try:
        data = read_regular(str(path), MAX_BYTES)
    except OSError as e:
        raise BtlogError(f"cannot read {path}: {e.strerror or e}") from None
    return parse_btlog(data, str(path))
