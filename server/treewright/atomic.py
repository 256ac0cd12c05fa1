"""Writing files without ever leaving a half-written one: every file Treewright writes goes through here.

The new contents go to a temporary file in the same folder (so the rename below stays on one file
system), which is flushed and fsync'ed; only then does os.replace put it over the original, in one
step. A write that fails (disk full, quota, a file-size limit, an interrupt) leaves the original
file exactly as it was, and no temporary file behind.

- An existing file keeps its permission bits (and, where allowed, its owner and group); a new file
  gets the usual 0o666 less the umask.
- A symbolic link is followed: the file it points to is replaced, the link stays a link.
- A target that exists but is not a regular file (/dev/null, /dev/stdout, a FIFO) is written in place:
  such a file cannot be half-written, and replacing it would be wrong.
- A folder as the target is refused with IsADirectoryError; a missing folder with FileNotFoundError.

Errors are OSError, as open() raises them; callers turn them into their own messages.
"""
from __future__ import annotations

import contextlib
import errno
import os
import secrets
import stat
from typing import IO, Iterator

__all__ = ["write_bytes", "write_text", "open_for_write", "copy_file"]


def _target(path: str | os.PathLike) -> tuple[str, os.stat_result | None]:
    """The path to replace (a symbolic link resolved) and its stat, or None when it does not exist."""
    p = os.fspath(path)
    if os.path.islink(p):
        p = os.path.realpath(p)
    try:
        st = os.stat(p)
    except FileNotFoundError:
        return p, None
    if stat.S_ISDIR(st.st_mode):
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), p)
    return p, st


def _fsync_dir(folder: str) -> None:
    """Make the rename itself durable (best effort: not every file system lets a folder be opened)."""
    try:
        fd = os.open(folder or ".", os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextlib.contextmanager
def open_for_write(path: str | os.PathLike, mode: str = "wb", encoding: str | None = None,
                   newline: str | None = None) -> Iterator[IO]:
    """A file object to write the new contents of ``path`` to ("wb" or "w"); they replace the file
    when the with-block ends without an exception, and are thrown away when it raises."""
    if mode not in ("wb", "w"):
        raise ValueError(f"open_for_write: mode must be 'wb' or 'w', not {mode!r}")
    if mode == "w" and encoding is None:
        encoding = "utf-8"
    target, st = _target(path)
    if st is not None and not stat.S_ISREG(st.st_mode):  # a device or a FIFO: nothing to replace
        with open(target, mode, encoding=encoding, newline=newline) as fh:
            yield fh
        return
    folder, name = os.path.split(target)
    tmp = os.path.join(folder, f".{name}.{secrets.token_hex(4)}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), 0o666)
    try:
        if st is not None:
            os.fchmod(fd, stat.S_IMODE(st.st_mode))
            if hasattr(os, "fchown") and (st.st_uid, st.st_gid) != (os.geteuid(), os.getegid()):
                with contextlib.suppress(OSError):
                    os.fchown(fd, st.st_uid, st.st_gid)
        fh = os.fdopen(fd, mode, encoding=encoding, newline=newline)
    except BaseException:
        os.close(fd)
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    try:
        with fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    _fsync_dir(folder)


def write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Replace the file's contents with ``data``, all or nothing."""
    with open_for_write(path, "wb") as fh:
        fh.write(data)


def write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> None:
    """Replace the file's contents with ``text`` (newlines written as given), all or nothing."""
    write_bytes(path, text.encode(encoding))


def copy_file(src: str | os.PathLike, dst: str | os.PathLike) -> None:
    """Copy a file's bytes to ``dst``, all or nothing."""
    with open(src, "rb") as fin, open_for_write(dst, "wb") as fout:
        while chunk := fin.read(1 << 20):
            fout.write(chunk)

