"""The server and the extension speak from one list of names: server/treewright/lsp/protocol.py and
extension/src/protocol.ts hold the same command IDs, notification and reply shapes (field for field,
optional where NotRequired), package.json contributes the extension's own commands, and neither side
writes a command ID anywhere else."""
import json
import re
import typing
from pathlib import Path

import pytest

from treewright.lsp import protocol as P

REPO = Path(__file__).resolve().parents[2]
TS = (REPO / "extension" / "src" / "protocol.ts").read_text(encoding="utf-8")


def ts_const_object(name: str) -> dict[str, str]:
    m = re.search(r"export const " + name + r" = \{(.*?)\n\} as const;", TS, re.S)
    assert m, f"protocol.ts has no `export const {name} = {{...}} as const`"
    return dict(re.findall(r'^\s+(\w+): "([^"]*)",', m.group(1), re.M))


def ts_interfaces() -> dict[str, dict[str, bool]]:
    """interface name -> {field: optional}; a field typed `?: undefined` (a discriminant's absence) is left out."""
    out = {}
    for name, body in re.findall(r"export interface (\w+) \{\n(.*?)\n\}", TS, re.S):
        fields = {}
        for f, opt, ty in re.findall(r"^  (\w+|\"[^\"]+\")(\?)?: (.*?);$", body, re.M):
            if opt and ty.strip() == "undefined":
                continue
            fields[f.strip('"')] = bool(opt)
        out[name] = fields
    return out


def py_fields(td) -> dict[str, bool]:
    hints = typing.get_type_hints(td)
    return {f: f in td.__optional_keys__ for f in hints}


def test_server_command_ids_match():
    assert ts_const_object("ServerCommand") == P.SERVER_COMMANDS
    m = re.search(r'export const MonitorNotification = "([^"]+)";', TS)
    assert m and m.group(1) == P.MONITOR_NOTIFICATION


def test_the_server_registers_exactly_these_commands():
    from treewright.lsp.handlers import create_server

    server = create_server()
    assert set(server.protocol.fm.commands) == set(P.SERVER_COMMANDS.values())


@pytest.mark.parametrize("name", sorted(P.SHAPES))
def test_reply_and_argument_shapes_match(name):
    ts = ts_interfaces()
    assert name in ts, f"protocol.ts has no interface {name}"
    assert ts[name] == py_fields(P.SHAPES[name]), name


def test_every_interface_of_the_server_side_has_its_typeddict():
    ts = ts_interfaces()
    extension_only = {"ServerArgs", "ServerReplies"}  # command ID -> shape maps, not shapes themselves
    assert set(ts) - extension_only == set(P.SHAPES)
    # the maps name every command
    for name in extension_only:
        body = re.search(r"export interface " + name + r" \{\n(.*?)\n\}", TS, re.S).group(1)
        assert set(re.findall(r'^  "([^"]+)":', body, re.M)) == set(P.SERVER_COMMANDS.values()), name


def test_the_reply_shapes_are_what_the_code_builds():
    from treewright.gen.api import GenerationResult
    from treewright.sim.report import SeedResult, SimulationReport

    seed = SeedResult(seed=1, passed=True, reason="", checks=[], status="SUCCESS", timed_out=False, sim_time=1.0,
                      wall_time=1.0, ticks=1, scenario={})
    assert set(seed.to_dict()) == set(py_fields(P.SeedReport))
    rep = SimulationReport("t", "T", True, [seed], 10.0)
    assert set(rep.to_dict()) == set(py_fields(P.SimulationReport))
    res = GenerationResult("<root/>", True, [], [], "", {}, [], {}, {})
    # features.generate drops the prompt and the attempts' details, adds the description and the count
    reply = {k for k in res.to_dict() if k not in ("prompt", "attempts")} | {"description", "attempts"}
    assert reply == set(py_fields(P.GenerateResult))


def test_extension_commands_are_package_json_commands():
    pkg = json.loads((REPO / "package.json").read_text(encoding="utf-8"))
    contributed = {c["command"] for c in pkg["contributes"]["commands"]}
    assert set(ts_const_object("Command").values()) == contributed


def test_no_command_id_is_written_outside_the_protocol_modules():
    ids = set(P.SERVER_COMMANDS.values()) | set(ts_const_object("Command").values()) | {P.MONITOR_NOTIFICATION}
    pattern = re.compile("|".join(re.escape(f'"{i}"') for i in sorted(ids, key=len, reverse=True)))
    hits = []
    for p in sorted((REPO / "server" / "treewright" / "lsp").rglob("*.py")) + sorted((REPO / "extension" / "src").glob("*.ts")):
        if p.name in ("protocol.py", "protocol.ts"):
            continue
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1):
            if pattern.search(line):
                hits.append(f"{p.relative_to(REPO)}:{n}: {line.strip()}")
    assert hits == []
