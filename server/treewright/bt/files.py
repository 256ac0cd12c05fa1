"""Reading the files a document names (``<include>``, palettes): regular files only, size-capped, cached.

A path in a document or a setting may name anything: a FIFO (open() would wait for a writer forever),
a device, a socket, a directory, a 2 GB log. :func:`read_regular` reads only regular files, never blocks
(``O_NONBLOCK``, and the type is checked again on the open descriptor), and refuses files over
:data:`MAX_FILE_BYTES`; every refusal is an :class:`OSError` whose ``strerror`` says why in words.

:class:`FileCache` keeps what was made of a file (its parsed summary, a palette's models, or the error
it raised) keyed by (real path, mtime_ns, size, inode): a file that did not change is not read again,
so an editor that re-checks on every keystroke does not re-read 64 included files each time.
"""
from __future__ import annotations

import errno
import os
import stat
import threading
from collections import OrderedDict
from typing import Any, Callable

from .parse import MAX_BYTES

#: the most bytes read from one included or palette file (the checker's own limit)
MAX_FILE_BYTES = MAX_BYTES

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"))


def _kind(mode: int) -> str:
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def _not_regular(path: str, mode: int) -> OSError:
    return OSError(errno.EINVAL, f"it is {_kind(mode)}, not a regular file; Treewright reads only regular files", path)


def _too_large(path: str, size: int, limit: int) -> OSError:
    return OSError(errno.EFBIG, f"it is {size / 2 ** 20:.1f} MiB, more than the {limit // 2 ** 20} MiB Treewright reads",
                   path)


def file_key(path: str) -> tuple:
    """(real path, mtime_ns, size, inode) of a regular file; raises OSError (with a clear strerror) for
    anything else."""
    st = os.stat(path)
    if not stat.S_ISREG(st.st_mode):
        raise _not_regular(path, st.st_mode)
    return (path, st.st_mtime_ns, st.st_size, st.st_ino)


def read_regular(path: str, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a regular file of at most limit bytes. Never blocks on a FIFO or device."""
    st = os.stat(path)
    if not stat.S_ISREG(st.st_mode):
        raise _not_regular(path, st.st_mode)
    if st.st_size > limit:
        raise _too_large(path, st.st_size, limit)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_NOCTTY", 0)
    fd = os.open(path, flags)
    try:
        st = os.fstat(fd)  # the path may have been swapped for something else since the stat
        if not stat.S_ISREG(st.st_mode):
            raise _not_regular(path, st.st_mode)
        chunks, total = [], 0
        while True:
            chunk = os.read(fd, min(1 << 20, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > limit:  # grew while we read
                raise _too_large(path, total, limit)
        return b"".join(chunks)
    finally:
        os.close(fd)


class FileCache:
    """What `make(path)` returned for a file (or the exception it raised), until the file changes.

    Thread-safe; at most `entries` files are kept (least recently used ones go first)."""

    def __init__(self, entries: int = 1024):
        self.entries = entries
        self._lock = threading.Lock()
        self._data: OrderedDict[tuple, tuple[tuple, bool, Any]] = OrderedDict()
        self.reads = 0  # how many times make() ran (tests, benchmarks)

    def get(self, path: str, make: Callable[[str], Any], tag: Any = None) -> Any:
        """make(path), cached under the file's current key. OSError from stat is raised, not cached."""
        key = file_key(path)
        slot = (path, tag)
        with self._lock:
            hit = self._data.get(slot)
            if hit is not None and hit[0] == key:
                self._data.move_to_end(slot)
                ok, value = hit[1], hit[2]
                if ok:
                    return value
                raise value.with_traceback(None)
        self.reads += 1
        try:
            value, ok = make(path), True
        except Exception as e:  # cached too: a broken file is not re-parsed on every keystroke
            value, ok = e, False
        with self._lock:
            self._data[slot] = (key, ok, value)
            self._data.move_to_end(slot)
            while len(self._data) > self.entries:
                self._data.popitem(last=False)
        if ok:
            return value
        raise value

    def clear(self) -> None:
        with self._lock:
            self._data.clear()


#: included files and palette files, shared by check, fix and the language server
FILES = FileCache(1024)
