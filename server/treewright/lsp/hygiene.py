"""LSP protocol hygiene around pygls 2.1: framing, lifecycle, error replies.

pygls's stdio loop skips what it cannot frame and answers nothing, and its protocol drops messages it
cannot read. Here instead:

- framing is strict (``Content-Length`` and ``\\r\\n`` line ends as the base protocol says); one framing
  error (a header line without ``\\r\\n``, no or a bad ``Content-Length``, a body that is not JSON, the
  end of input inside a message, a body that stops arriving) ends the server with exit code 1, so the
  client, which can no longer be understood, restarts it;
- a request whose params do not fit its method gets -32602 InvalidParams; one that is not a JSON-RPC
  request at all, -32600 InvalidRequest; any request before ``initialize``, -32002 ServerNotInitialized;
  any request after ``shutdown``, -32600 InvalidRequest;
- ``exit`` ends the process with 0 after ``shutdown``, else 1 (as does the end of input);
- an error reply carries a short message only; the traceback goes to the log (stderr).
"""
from __future__ import annotations

import asyncio
import json
import logging
import os
import threading
import time
from typing import Any, BinaryIO

from lsprotocol import types as lsp
from pygls.exceptions import JsonRpcException
from pygls.protocol import LanguageServerProtocol
from pygls.protocol.json_rpc import JsonRPCProtocol
from pygls.protocol.language_server import lsp_method

log = logging.getLogger("treewright.lsp.hygiene")

PARSE_ERROR = -32700
INVALID_REQUEST = -32600
INVALID_PARAMS = -32602
SERVER_NOT_INITIALIZED = -32002
#: the longest message an error reply carries
MAX_ERROR_MESSAGE = 300
#: the largest message body accepted (a 20 MB document, JSON-escaped, fits)
MAX_BODY = 256 * 1024 * 1024
MAX_HEADER_LINE = 1024
MAX_HEADERS = 16


def body_timeout_s() -> float:
    """Seconds a message body may stall before the stream counts as broken (a Content-Length larger than
    what was sent). TREEWRIGHT_LSP_BODY_TIMEOUT_S overrides the default 30."""
    try:
        v = float(os.environ.get("TREEWRIGHT_LSP_BODY_TIMEOUT_S", "30"))
        return v if v > 0 else 30.0
    except ValueError:
        return 30.0


class FramingError(Exception):
    """The byte stream is not LSP base protocol any more: nothing after this can be read reliably."""


def short(message: Any) -> str:
    """One line, at most MAX_ERROR_MESSAGE characters."""
    text = str(message or "").strip().splitlines()
    line = text[0] if text else "error"
    return line if len(line) <= MAX_ERROR_MESSAGE else line[:MAX_ERROR_MESSAGE - 3] + "..."


class HygieneProtocol(LanguageServerProtocol):
    """The lifecycle rules and clean error replies (see the module docstring)."""

    def __init__(self, server, converter):
        super().__init__(server, converter)
        self.initialize_received = False
        self.exit_code: int | None = None
        #: set by serve(): called with the exit code instead of sys.exit inside the event loop
        self.on_exit = None

    # -- lifecycle ---------------------------------------------------------------------------
    def handle_message(self, message):
        method = getattr(message, "method", None)
        is_request = method is not None and hasattr(message, "id")
        if method == lsp.EXIT:
            return super().handle_message(message)
        if self._shutdown:
            if is_request:
                self.send_error(message.id, INVALID_REQUEST, f"the server is shut down: {method} is not served")
            return None
        if not self.initialize_received:
            if method == lsp.INITIALIZE:
                self.initialize_received = True
            elif is_request:
                self.send_error(message.id, SERVER_NOT_INITIALIZED,
                                f"the server is not initialized: send initialize before {method}")
                return None
            elif method is not None:
                return None  # notifications before initialize are dropped (exit is handled above)
        return super().handle_message(message)

    @lsp_method(lsp.EXIT)
    def lsp_exit(self, *args):
        if (user_handler := self.fm.features.get(lsp.EXIT)) is not None:
            yield user_handler, args, None
        self.exit_code = 0 if self._shutdown else 1
        if self.on_exit is not None:
            self.on_exit(self.exit_code)
            return
        import sys

        sys.exit(self.exit_code)

    # -- replies -----------------------------------------------------------------------------
    def send_error(self, msg_id, code: int, message: str) -> None:
        self._send_response(msg_id, error=lsp.ResponseError(code=code, message=short(message)))

    def _send_response(self, msg_id, result=None, error=None):
        if error is not None:
            data = getattr(error, "data", None)
            if data is not None:
                log.warning("error reply to %s: %s (details in the log above)", msg_id, short(error.message))
            error = lsp.ResponseError(code=error.code, message=short(error.message))
        return super()._send_response(msg_id, result, error)


# ---- the stdio loop ---------------------------------------------------------------------------

def read_message(stream: BinaryIO, progress=None) -> bytes | None:
    """One framed message body; None at the end of input between messages. Raises FramingError."""
    length = None
    for n in range(MAX_HEADERS + 1):
        line = stream.readline(MAX_HEADER_LINE + 1)
        if not line:
            if n == 0:
                return None
            raise FramingError("the input ended inside a message header")
        if n == MAX_HEADERS or len(line) > MAX_HEADER_LINE:
            raise FramingError("message header too long")
        if not line.endswith(b"\r\n"):
            raise FramingError(f"header line not ended by \\r\\n: {line[:60]!r}")
        if line == b"\r\n":
            if n == 0:
                raise FramingError("empty message header")
            break
        name, sep, value = line[:-2].partition(b":")
        if not sep or not name.strip():
            raise FramingError(f"malformed header line: {line[:60]!r}")
        if name.strip().lower() == b"content-length":
            v = value.strip()
            if not v.isdigit():
                raise FramingError(f"bad Content-Length: {v[:30]!r}")
            length = int(v)
            if length > MAX_BODY:
                raise FramingError(f"Content-Length {length} is over the limit of {MAX_BODY} bytes")
    if length is None:
        raise FramingError("message without Content-Length")
    if progress is not None:
        progress()  # the body is due now: from here a stall counts
    chunks, got = [], 0
    read = getattr(stream, "read1", stream.read)
    while got < length:
        chunk = read(min(length - got, 1 << 16))
        if not chunk:
            raise FramingError(f"the input ended inside a message body ({got} of {length} bytes)")
        chunks.append(chunk)
        got += len(chunk)
        if progress is not None:
            progress()
    return b"".join(chunks)


class _Writer:
    """Thread-safe writes to stdout; a client that went away stops the server."""

    def __init__(self, stdout: BinaryIO, on_broken):
        self._out = stdout
        self._lock = threading.Lock()
        self._on_broken = on_broken

    def write(self, data: bytes) -> None:
        with self._lock:
            try:
                self._out.write(data)
                self._out.flush()
            except (BrokenPipeError, OSError, ValueError) as e:
                self._on_broken(e)

    def close(self) -> None:
        try:
            self._out.flush()
        except (OSError, ValueError):
            pass


def serve(server, stdin: BinaryIO, stdout: BinaryIO) -> int:
    """Run the language server over stdio until exit, the end of input or a framing error; the exit code."""
    proto: HygieneProtocol = server.protocol
    result: dict[str, int] = {}

    async def main() -> int:
        loop = asyncio.get_running_loop()
        done: asyncio.Future = loop.create_future()

        def finish(code: int) -> None:
            if not done.done():
                done.set_result(code)

        def finish_threadsafe(code: int) -> None:
            loop.call_soon_threadsafe(finish, code)

        def broken(e) -> None:
            log.error("cannot write to the client (%s): stopping", e)
            finish_threadsafe(1)

        proto.set_writer(_Writer(stdout, broken))
        proto.on_exit = finish
        server._stop_event = threading.Event()
        reading = {"since": None}  # when the body being read last made progress

        def dispatch(body: bytes) -> None:
            try:
                handle_body(proto, body)
            except FramingError as e:
                log.error("LSP stream broken: %s; exiting so the client restarts the server", e)
                finish(1)
            except Exception:  # noqa: BLE001 - one bad message must not stop the loop
                log.exception("unable to handle a message")

        def reader() -> None:
            def progress():
                reading["since"] = time.monotonic()

            try:
                while not done.done():
                    reading["since"] = None
                    body = read_message(stdin, progress)
                    reading["since"] = None
                    if body is None:
                        log.info("end of input: exiting")
                        finish_threadsafe(0 if proto._shutdown else 1)
                        return
                    loop.call_soon_threadsafe(dispatch, body)
            except FramingError as e:
                log.error("LSP stream broken: %s; exiting so the client restarts the server", e)
                finish_threadsafe(1)
            except Exception as e:  # noqa: BLE001 - stdin itself failed
                log.error("cannot read from the client (%s): exiting", e)
                finish_threadsafe(1)

        def stalled_body_watch() -> None:
            limit = body_timeout_s()
            while not done.done():
                time.sleep(min(1.0, limit / 4))
                since = reading["since"]
                if since is not None and time.monotonic() - since > limit:
                    log.error("a message body stopped arriving for %.0f s (a wrong Content-Length?): exiting", limit)
                    finish_threadsafe(1)
                    return

        threading.Thread(target=reader, name="treewright-lsp-reader", daemon=True).start()
        threading.Thread(target=stalled_body_watch, name="treewright-lsp-stall", daemon=True).start()
        return await done

    try:
        result["code"] = asyncio.run(main())
    except KeyboardInterrupt:
        result["code"] = 130
    return result.get("code", 1)


def handle_body(proto: HygieneProtocol, body: bytes) -> None:
    """Decode one message and hand it to the protocol, answering what pygls would leave unanswered."""
    try:
        raw = json.loads(body)
    except (ValueError, UnicodeDecodeError) as e:
        proto.send_error(None, PARSE_ERROR, f"the message is not JSON: {e}")
        raise FramingError(f"a message body is not JSON ({e})") from None
    if not isinstance(raw, dict):
        proto.send_error(None, INVALID_REQUEST, "a message must be a JSON object (batches are not part of LSP)")
        return
    msg_id = raw.get("id")
    method = raw.get("method")
    has_id = "id" in raw and (isinstance(msg_id, (int, str)) and not isinstance(msg_id, bool))
    if raw.get("jsonrpc") != JsonRPCProtocol.VERSION or (method is not None and not isinstance(method, str)) or (
            "id" in raw and not has_id):
        if has_id and method is not None:
            proto.send_error(msg_id, INVALID_REQUEST, 'not a JSON-RPC 2.0 request (it needs "jsonrpc": "2.0", '
                                                      'a string "method" and an integer or string "id")')
        else:
            log.warning("ignoring a message that is not JSON-RPC 2.0: %.200s", body)
        return
    try:
        message = proto.structure_message(raw)
    except JsonRpcException as e:
        if has_id and method is not None:
            detail = e.__cause__ if e.__cause__ is not None else e
            proto.send_error(msg_id, INVALID_PARAMS, f"invalid params for {method}: {_summary(detail)}")
        else:
            log.warning("ignoring a notification with invalid params: %s", method)
        return
    proto.handle_message(message)


def _summary(exc: BaseException) -> str:
    """A short reason from a cattrs validation error (its leaves), else the exception's text."""
    leaves = []

    def walk(e):
        subs = getattr(e, "exceptions", None)
        if subs:
            for s in subs:
                walk(s)
        else:
            note = "; ".join(str(n) for n in getattr(e, "__notes__", []) if n)
            leaves.append(f"{note}: {type(e).__name__}: {e}" if note else f"{type(e).__name__}: {e}")

    walk(exc)
    return short("; ".join(leaves[:3]) or str(exc))
