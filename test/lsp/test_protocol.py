"""LSP protocol hygiene, byte by byte over the server's stdin/stdout: framing errors end the server with
a nonzero code (so the client restarts it), exit codes follow the spec, every request gets an answer
(InvalidParams, InvalidRequest, ServerNotInitialized), and error replies carry no traceback.
The last test does the same through pytest-lsp's client."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time

from lsprotocol import types as lsp
from pytest_lsp import LanguageClient

from conftest import SERVER

INIT = {"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}, "processId": None}}


def frame(obj) -> bytes:
    body = json.dumps(obj).encode()
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


class Raw:
    """The server as a subprocess, spoken to in raw bytes."""

    def __init__(self, **env):
        self.p = subprocess.Popen(SERVER, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  env={**os.environ, **env})
        self.messages: list[dict] = []
        self._t = threading.Thread(target=self._read, daemon=True)
        self._t.start()

    def _read(self):
        out = self.p.stdout
        while True:
            headers = b""
            while not headers.endswith(b"\r\n\r\n"):
                c = out.read(1)
                if not c:
                    return
                headers += c
            n = int(headers.split(b"Content-Length:")[1].split(b"\r\n")[0])
            self.messages.append(json.loads(out.read(n)))

    def send(self, data) -> None:
        self.p.stdin.write(data if isinstance(data, bytes) else frame(data))
        self.p.stdin.flush()

    def reply(self, msg_id, timeout: float = 20.0) -> dict:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for m in self.messages:
                if m.get("id") == msg_id and "method" not in m:
                    return m
            time.sleep(0.01)
        raise AssertionError(f"no reply to {msg_id}; got {self.messages}")

    def initialize(self) -> None:
        self.send(INIT)
        assert "result" in self.reply(1)
        self.send({"jsonrpc": "2.0", "method": "initialized", "params": {}})

    def wait(self, timeout: float = 20.0) -> int:
        try:
            return self.p.wait(timeout)
        finally:
            if self.p.poll() is None:
                self.p.kill()

    def stderr(self) -> str:
        return self.p.stderr.read().decode(errors="replace")


def test_exit_after_shutdown_is_0_and_without_it_1():
    s = Raw()
    s.initialize()
    s.send({"jsonrpc": "2.0", "id": 2, "method": "shutdown"})
    assert s.reply(2)["result"] is None
    s.send({"jsonrpc": "2.0", "method": "exit"})
    assert s.wait() == 0
    s = Raw()
    s.initialize()
    s.send({"jsonrpc": "2.0", "method": "exit"})
    assert s.wait() == 1


def test_the_end_of_input_without_exit_ends_the_server_with_1():
    s = Raw()
    s.initialize()
    s.p.stdin.close()
    assert s.wait() == 1


def test_lf_only_headers_end_the_server_nonzero():
    s = Raw()
    body = json.dumps(INIT).encode()
    s.send(b"Content-Length: %d\n\n" % len(body) + body)
    assert s.wait() == 1
    assert "\\r\\n" in s.stderr()


def test_a_content_length_too_short_ends_the_server_nonzero():
    s = Raw()
    s.initialize()
    body = json.dumps({"jsonrpc": "2.0", "id": 2, "method": "shutdown"}).encode()
    s.send(b"Content-Length: %d\r\n\r\n" % (len(body) - 5) + body)
    assert s.wait() == 1
    assert [m["error"]["code"] for m in s.messages if "error" in m] == [-32700]


def test_a_content_length_too_long_ends_the_server_nonzero():
    s = Raw(TREEWRIGHT_LSP_BODY_TIMEOUT_S="1")
    s.initialize()
    body = json.dumps({"jsonrpc": "2.0", "id": 2, "method": "shutdown"}).encode()
    t0 = time.monotonic()
    s.send(b"Content-Length: %d\r\n\r\n" % (len(body) + 40) + body)  # then nothing more comes
    assert s.wait() == 1
    assert time.monotonic() - t0 < 10
    assert "stopped arriving" in s.stderr()


def test_garbage_headers_end_the_server_nonzero():
    s = Raw()
    s.send(b"hello\r\n\r\n")
    assert s.wait() == 1


def test_what_counts_as_a_framing_error():
    import io

    import pytest

    from treewright.lsp.hygiene import FramingError, read_message

    good = frame(INIT)
    assert read_message(io.BytesIO(good)) == good.split(b"\r\n\r\n", 1)[1]
    assert read_message(io.BytesIO(b"Content-Type: application/vscode-jsonrpc; charset=utf-8\r\n" + good))
    assert read_message(io.BytesIO(b"")) is None  # the end of input between messages
    for junk in (b"hello\r\n\r\n", b"Content-Length: ten\r\n\r\n", b"\r\n", b"Content-Type: x\r\n\r\n{}",
                 b"Content-Length: 10\n\n0123456789", b"Content-Length: 10\r\n\r\n0123", b"Content-Length: 10\r\n",
                 b"Content-Length: -1\r\n\r\n", b"Content-Length: 999999999999\r\n\r\n", b"X" * 5000 + b"\r\n"):
        with pytest.raises(FramingError):
            read_message(io.BytesIO(junk))


def test_requests_before_initialize_get_server_not_initialized():
    s = Raw()
    s.send({"jsonrpc": "2.0", "id": 7, "method": "workspace/executeCommand",
            "params": {"command": "treewright.server.tasks", "arguments": []}})
    r = s.reply(7)
    assert r["error"]["code"] == -32002 and "result" not in r
    s.initialize()  # and the server goes on normally
    s.send({"jsonrpc": "2.0", "id": 8, "method": "shutdown"})
    assert "result" in s.reply(8)
    s.send({"jsonrpc": "2.0", "method": "exit"})
    assert s.wait() == 0


def test_invalid_params_and_invalid_requests_are_answered():
    s = Raw()
    s.initialize()
    s.send({"jsonrpc": "2.0", "id": 2, "method": "textDocument/hover",
            "params": {"textDocument": {"uri": 5}, "position": {"line": "x"}}})
    r = s.reply(2)
    assert r["error"]["code"] == -32602 and "textDocument/hover" in r["error"]["message"]
    s.send({"jsonrpc": "1.0", "id": 3, "method": "shutdown"})
    assert s.reply(3)["error"]["code"] == -32600
    s.send({"jsonrpc": "2.0", "id": 4, "method": "textDocument/definition", "params": 12})
    assert s.reply(4)["error"]["code"] == -32602
    s.send({"jsonrpc": "2.0", "id": 5, "method": "shutdown"})  # still serving
    assert "result" in s.reply(5)
    s.send({"jsonrpc": "2.0", "method": "exit"})
    assert s.wait() == 0


def test_requests_after_shutdown_get_invalid_request():
    s = Raw()
    s.initialize()
    s.send({"jsonrpc": "2.0", "id": 2, "method": "shutdown"})
    s.reply(2)
    s.send({"jsonrpc": "2.0", "id": 3, "method": "textDocument/hover",
            "params": {"textDocument": {"uri": "file:///a.xml"}, "position": {"line": 0, "character": 0}}})
    assert s.reply(3)["error"]["code"] == -32600
    s.send({"jsonrpc": "2.0", "method": "exit"})
    assert s.wait() == 0


def test_error_replies_carry_no_traceback_but_the_log_does():
    s = Raw()
    s.initialize()
    s.send({"jsonrpc": "2.0", "id": 2, "method": "workspace/executeCommand",
            "params": {"command": "treewright.server.treeGraph", "arguments": [{}]}})
    err = s.reply(2)["error"]
    assert err["code"] == -32603
    assert err["message"] == "ValueError: treeGraph needs {uri}"
    assert "data" not in err or not err["data"]
    s.send({"jsonrpc": "2.0", "method": "exit"})
    s.wait()
    assert "Traceback" in s.stderr()


async def test_through_a_real_client_errors_are_short_and_the_server_keeps_serving(client: LanguageClient):
    try:
        await client.workspace_execute_command_async(lsp.ExecuteCommandParams("treewright.server.treeGraph", [{}]))
    except Exception as e:  # the client raises the server's error reply
        text = str(e)
    else:
        raise AssertionError("no error")
    assert "treeGraph needs {uri}" in text and "Traceback" not in text and "File \"" not in text
    tasks = await client.workspace_execute_command_async(lsp.ExecuteCommandParams("treewright.server.tasks", [{}]))
    assert tasks is not None
