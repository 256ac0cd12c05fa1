"""A MessagePack decoder for what the Groot2 publisher sends (its blackboard dump is
``nlohmann::json::to_msgpack``): nil, booleans, integers, floats, strings, arrays, maps (binary and
extension values become {"bin": hex} and {"ext": type, "data": hex}, so the result is JSON).
Small enough to keep here instead of one more pinned package; malformed input is a ValueError."""
from __future__ import annotations

import struct

_MAX_DEPTH = 200


def unpackb(data: bytes):
    value, pos = _read(memoryview(data), 0, 0)
    if pos != len(data):
        raise ValueError(f"msgpack: {len(data) - pos} bytes after the value")
    return value


def _need(buf, pos: int, n: int) -> None:
    if pos + n > len(buf):
        raise ValueError("msgpack: the data ends inside a value")


def _read(buf, pos: int, depth: int):
    if depth > _MAX_DEPTH:
        raise ValueError("msgpack: nested too deep")
    _need(buf, pos, 1)
    b = buf[pos]
    pos += 1
    if b <= 0x7F:
        return b, pos
    if b >= 0xE0:
        return b - 0x100, pos
    if 0xA0 <= b <= 0xBF:
        return _str(buf, pos, b & 0x1F)
    if 0x90 <= b <= 0x9F:
        return _array(buf, pos, b & 0x0F, depth)
    if 0x80 <= b <= 0x8F:
        return _map(buf, pos, b & 0x0F, depth)
    if b == 0xC0:
        return None, pos
    if b == 0xC2:
        return False, pos
    if b == 0xC3:
        return True, pos
    fixed = {0xCC: ">B", 0xCD: ">H", 0xCE: ">I", 0xCF: ">Q", 0xD0: ">b", 0xD1: ">h", 0xD2: ">i", 0xD3: ">q",
             0xCA: ">f", 0xCB: ">d"}
    if b in fixed:
        fmt = fixed[b]
        n = struct.calcsize(fmt)
        _need(buf, pos, n)
        return struct.unpack_from(fmt, buf, pos)[0], pos + n
    sized = {0xD9: (1, "s"), 0xDA: (2, "s"), 0xDB: (4, "s"), 0xC4: (1, "b"), 0xC5: (2, "b"), 0xC6: (4, "b"),
             0xDC: (2, "a"), 0xDD: (4, "a"), 0xDE: (2, "m"), 0xDF: (4, "m")}
    if b in sized:
        width, kind = sized[b]
        _need(buf, pos, width)
        n = int.from_bytes(buf[pos:pos + width], "big")
        pos += width
        if kind == "s":
            return _str(buf, pos, n)
        if kind == "b":
            _need(buf, pos, n)
            return {"bin": bytes(buf[pos:pos + n]).hex()}, pos + n
        if kind == "a":
            return _array(buf, pos, n, depth)
        return _map(buf, pos, n, depth)
    if b in (0xD4, 0xD5, 0xD6, 0xD7, 0xD8, 0xC7, 0xC8, 0xC9):  # ext types: kept as (type, bytes)
        if b >= 0xD4:
            n = 1 << (b - 0xD4)
        else:
            width = 1 << (b - 0xC7)
            _need(buf, pos, width)
            n = int.from_bytes(buf[pos:pos + width], "big")
            pos += width
        _need(buf, pos, 1 + n)
        return {"ext": struct.unpack_from(">b", buf, pos)[0], "data": bytes(buf[pos + 1:pos + 1 + n]).hex()}, pos + 1 + n
    raise ValueError(f"msgpack: byte 0x{b:02x} starts no value")


def _str(buf, pos: int, n: int):
    _need(buf, pos, n)
    return bytes(buf[pos:pos + n]).decode("utf-8", "replace"), pos + n


def _array(buf, pos: int, n: int, depth: int):
    out = []
    for _ in range(n):
        v, pos = _read(buf, pos, depth + 1)
        out.append(v)
    return out, pos


def _map(buf, pos: int, n: int, depth: int):
    out = {}
    for _ in range(n):
        k, pos = _read(buf, pos, depth + 1)
        v, pos = _read(buf, pos, depth + 1)
        out[k if isinstance(k, (str, int, float, bool)) or k is None else str(k)] = v
    return out, pos
