"""Issue 15, parts 1, 3 and 8: never lose a file, never answer with a traceback.

- every file the product writes goes through treewright.atomic (temporary file, fsync, rename, mode kept):
  a write that fails part-way leaves the original intact;
- hostile scripts (deep nesting, long chains, huge literals) and XML declarations naming no text encoding
  are findings (BT107, BT001) with positions, in check, fix and simulate;
- writing the output can fail (closed pipe, full device, missing folder): a clear line, never a traceback.
"""
import errno
import os
import re
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import treewright
from treewright import atomic
from treewright.bt import source
from treewright.bt.palette import Palette
from treewright.bt.parse import MAX_BYTES, parse_xml
from treewright.check import check_source, check_text
from treewright.cli import main
from treewright.bt.script import MAX_NESTING, ScriptError, ScriptSyntaxError, parse_script

SERVER = Path(treewright.__file__).resolve().parent
BAD = ('<root BTCPP_format="4" main_tree_to_execute="M">\n  <BehaviorTree ID="M">\n    <Sequence>\n'
       '      <moveTo x="1" y="2"/>\n    </Sequence>\n  </BehaviorTree>\n</root>\n')
PALETTE = ('<root BTCPP_format="4"><TreeNodesModel><Action ID="MoveTo"><input_port name="x" type="double"/>'
           '<input_port name="y" type="double"/></Action></TreeNodesModel></root>')
#: where a Script's code starts in script_doc(): line 1, this column (1-based)
CODE_COLUMN = len('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Script code="') + 1


def script_doc(code: str) -> str:
    return (f'<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Script code="{code}"/>'
            "</BehaviorTree></root>\n")


def tw(*args, **kw):
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    return subprocess.run([sys.executable, "-m", "treewright", *args], capture_output=True, timeout=120, env=env, **kw)


@pytest.fixture
def bad(tmp_path):
    f = tmp_path / "bad.xml"
    f.write_text(BAD)
    pal = tmp_path / "pal.xml"
    pal.write_text(PALETTE)
    return f, pal


def leftovers(folder: Path, keep: set[str]) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name not in keep)


# --- 1. atomic writes ---------------------------------------------------------------------------------

def test_fix_write_that_fails_at_fsync_leaves_the_original_intact(bad, monkeypatch, capsys):
    f, pal = bad

    def full(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    assert main(["fix", "--palette", str(pal), "--write", str(f)]) == 2
    assert f.read_text() == BAD
    err = capsys.readouterr().err
    assert f"treewright fix: cannot write {f}: No space left on device" in err
    assert leftovers(f.parent, {"bad.xml", "pal.xml"}) == []  # no temporary file left behind


def test_a_write_that_fails_half_way_keeps_the_original_and_leaves_no_temporary_file(tmp_path, monkeypatch):
    f = tmp_path / "keep.txt"
    f.write_bytes(b"original contents\n" * 100)
    real_fdopen = os.fdopen

    class HalfThenFull:
        def __init__(self, fh):
            self.fh = fh

        def write(self, data):
            self.fh.write(data[: len(data) // 2])
            self.fh.flush()
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

        def __getattr__(self, name):
            return getattr(self.fh, name)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.fh.close()

    monkeypatch.setattr(os, "fdopen", lambda *a, **k: HalfThenFull(real_fdopen(*a, **k)))
    with pytest.raises(OSError) as e:
        atomic.write_bytes(f, b"new" * 10_000)
    assert e.value.errno == errno.ENOSPC
    assert f.read_bytes() == b"original contents\n" * 100
    assert leftovers(tmp_path, {"keep.txt"}) == []


def test_fix_write_under_a_file_size_limit_keeps_the_original(bad):
    """A real partial write: RLIMIT_FSIZE below the file's size makes the kernel refuse the rest (EFBIG)."""
    import resource
    import signal

    f, pal = bad
    big = BAD.replace("<Sequence>\n", "<Sequence>\n" + "      <!-- padding padding padding -->\n" * 200)
    f.write_text(big)

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG instead
        resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))

    r = tw("fix", "--palette", str(pal), "--write", str(f), preexec_fn=limit)
    assert r.returncode == 2, r.stderr
    assert b"cannot write" in r.stderr and b"Traceback" not in r.stderr
    assert f.read_text() == big
    assert leftovers(f.parent, {"bad.xml", "pal.xml"}) == []


@pytest.mark.parametrize("mode", [0o600, 0o640, 0o755])
def test_fix_write_keeps_the_files_mode(bad, mode, capsys):
    f, pal = bad
    f.chmod(mode)
    assert main(["fix", "--palette", str(pal), "--write", str(f)]) == 0
    assert "<MoveTo" in f.read_text()
    assert stat.S_IMODE(f.stat().st_mode) == mode


def test_a_new_file_gets_the_umask_mode_and_a_symlink_stays_a_link(tmp_path):
    old = os.umask(0o022)
    try:
        atomic.write_text(tmp_path / "new.xsd", "x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "new.xsd").stat().st_mode) == 0o644  # not mkstemp's 0o600
    real = tmp_path / "real.xml"
    real.write_text("old")
    link = tmp_path / "link.xml"
    link.symlink_to(real)
    atomic.write_text(link, "new")
    assert link.is_symlink() and real.read_text() == "new"


def test_simulation_and_eval_files_are_written_atomically(tmp_path, monkeypatch):
    from treewright.eval.cells import write_atomic
    from treewright.sim.report import SimulationReport, write_report

    (tmp_path / "report.json").write_text("old report")
    (tmp_path / "cell.json").write_text("old cell")
    monkeypatch.setattr(os, "fsync", lambda fd: (_ for _ in ()).throw(OSError(errno.EDQUOT, "Disk quota exceeded")))
    with pytest.raises(OSError):
        write_report(SimulationReport("t", "t", True, [], 1.0), tmp_path)
    with pytest.raises(OSError):
        write_atomic(tmp_path / "cell.json", "new cell")
    assert (tmp_path / "report.json").read_text() == "old report"
    assert (tmp_path / "cell.json").read_text() == "old cell"
    assert leftovers(tmp_path, {"report.json", "cell.json"}) == []


#: writes that need no temporary file, and why
_ALLOWED_DIRECT = {
    ("gen/train.py", 'open(self.path, "a")'): "the training log is appended to, never truncated",
    ("gen/dataengine.py", ".write_text("): "task files in a TemporaryDirectory, deleted after the run",
}


def test_every_file_the_product_writes_goes_through_the_atomic_helper():
    """No Path.write_text/write_bytes, open(..., 'w'), savefig(path), Image.save(path) or copyfile outside
    treewright/atomic.py: each would truncate the original before writing the new contents."""
    pattern = re.compile(r"\.write_text\(|\.write_bytes\(|\bopen\([^)]*[\"'](?:w|wb|w\+|a)[\"']|\.savefig\((?!fh)|"
                         r"\.save\((?!fh|opt|sched)|shutil\.copyfile|shutil\.copy2?\(")
    found = []
    files = sorted(SERVER.rglob("*.py"))
    assert len(files) > 50
    for p in files:
        rel = p.relative_to(SERVER).as_posix()
        if rel == "atomic.py":
            continue
        for n, line in enumerate(p.read_text().splitlines(), 1):
            if pattern.search(line) and not line.lstrip().startswith("#"):
                if any(rel == f and s in line for (f, s) in _ALLOWED_DIRECT):
                    continue
                if "atomic." in line or "open_for_write" in line or "torch.save" in line:
                    continue
                if rel == "gen/backend.py" and 'open(path, "a")' in line:  # a lock file, never written
                    continue
                if rel == "gen/train.py" and "shutil.copy2(f, tmp" in line:  # into a temporary folder, renamed whole
                    continue
                if rel == "gen/backend.py" and "shutil.copy2(f, work" in line:  # the same (the bf16 copy)
                    continue
                found.append(f"{rel}:{n}: {line.strip()}")
    assert found == []


# --- 3. scripts: bounded, findings not tracebacks ------------------------------------------------------

HOSTILE = {
    "parentheses": "x:=" + "(" * 600 + "1" + ")" * 600,
    "assignments": "a:=" * 1000 + "1",
    "ternaries": "x:=" + "1?1:" * 1000 + "1",
    "unary minus": "x:=" + "-" * 2000 + "1",
    "ternary in parentheses": "x:=" + "(1?" * 300 + "1" + ":1)" * 300,
    "digits": "x:=" + "9" * 5000,
    "hex digits": "x:=0x" + "F" * 5000,
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_hostile_scripts_are_syntax_errors_with_a_position(name):
    code = HOSTILE[name]
    with pytest.raises(ScriptSyntaxError) as e:
        parse_script(code)
    pos = e.value.pos
    assert 0 < pos < len(code)
    if name.startswith("digits") or name.startswith("hex"):
        assert pos == 3 and "does not fit in 64 bits" in str(e.value) and len(str(e.value)) < 200
    else:
        assert "nests too deeply" in str(e.value) and f"more than {MAX_NESTING} levels" in str(e.value)


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_hostile_scripts_are_bt107_at_the_offending_character(name):
    code = HOSTILE[name]
    doc, diags = check_text(script_doc(code))
    (d,) = [d for d in diags if d.code == "BT107"]
    e = pytest.raises(ScriptSyntaxError, parse_script, code).value
    line, col = doc.parsed.index.position(d.span.start)
    assert (line + 1, col + 1) == (1, CODE_COLUMN + e.pos)
    assert len(d.message) < 600  # the script is quoted by its ends, not whole


def test_a_thousand_term_sum_is_a_valid_script_and_evaluates_in_a_loop():
    from treewright.sim.executor import Blackboard

    code = "x:=1" + "+1" * 1000 + "-2*3" * 1000
    bb = Blackboard()
    assert parse_script(code).evaluate(bb) == 1001.0 - 6000.0
    assert [d.code for d in check_text(script_doc(code))[1] if d.code == "BT107"] == []
    assert parse_script("x:=" + "'a' .. " * 999 + "'a'").evaluate(Blackboard()) == "a" * 1000
    assert parse_script("x:= 9223372036854775807").evaluate(Blackboard()) == 2 ** 63 - 1
    with pytest.raises(ScriptSyntaxError):
        parse_script("x:= 9223372036854775808")


def test_nesting_up_to_the_limit_parses_and_evaluates_even_deep_in_the_stack():
    from treewright.sim.executor import Blackboard

    code = "x:=" + "(" * (MAX_NESTING - 3) + "1" + ")" * (MAX_NESTING - 3)
    assert parse_script(code).evaluate(Blackboard()) == 1

    script = parse_script("y:=" + "-" * (MAX_NESTING - 2) + "1")

    def deep(n, f):  # from deep inside a call stack, as a deep tree's tick would
        return deep(n - 1, f) if n else f()

    for f in (lambda: script.evaluate(Blackboard()), lambda: parse_script("z:=" + "!" * (MAX_NESTING - 2) + "1")):
        try:
            deep(sys.getrecursionlimit() - 150, f)
        except ScriptError as e:  # no stack left: a ScriptError (the node fails), never a RecursionError
            assert "nested too deeply" in str(e)


_TOKENS = st.sampled_from(["(", ")", "-", "!", "~", "1", "0x1F", "2.5", "'s'", "x", "@y", ":=", "=", "+=", "+",
                           "*", "/", "..", "&&", "||", "==", "<", "?", ":", ";", "&", "|", "^", " ", "9" * 30])


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_TOKENS, max_size=60), st.integers(0, 1500), st.integers(0, 3))
def test_fuzz_scripts_never_raise_anything_but_script_errors(tokens, repeat, which):
    """Random token soups, some with one token repeated hundreds of times: parsing raises only
    ScriptSyntaxError, evaluating only ScriptError, checking never."""
    from treewright.sim.executor import Blackboard

    rep = ["(", "-", "x:=", "1?1:"][which] * repeat
    code = rep + "".join(tokens)
    try:
        script = parse_script(code)
    except ScriptSyntaxError:
        script = None
    if script is not None:
        try:
            script.evaluate(Blackboard())
        except ScriptError:
            pass
    check_text(script_doc(code.replace("&", "&amp;").replace("<", "&lt;").replace('"', "&quot;")))


def test_hostile_scripts_in_check_fix_and_simulate_are_findings(tmp_path, capsys):
    f = tmp_path / "deep.xml"
    f.write_text("<!-- treewright-task: t1-navigation -->\n" + script_doc(HOSTILE["parentheses"]))
    where = f"{f}:2:{CODE_COLUMN + 102}: error BT107"
    assert main(["check", str(f)]) == 1
    assert where in capsys.readouterr().out
    assert main(["fix", str(f)]) == 1
    assert "left: " + where in capsys.readouterr().err
    assert main(["simulate", str(f)]) == 2
    err = capsys.readouterr().err
    assert where in err and "not simulated" in err


# --- 3. XML declarations naming no text encoding --------------------------------------------------------

def declared(enc: str, body: bytes = b"") -> bytes:
    return (f'<?xml version="1.0" encoding="{enc}"?>\n<root BTCPP_format="4" main_tree_to_execute="M">'
            '<BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>\n').encode() + body


@pytest.mark.parametrize("enc", ["base64", "rot13", "zlib", "hex", "bz2", "uu", "quopri", "idna", "punycode", "undefined"])
def test_a_declaration_naming_no_text_encoding_is_bt001_at_the_name(enc):
    src = source.decode(declared(enc))
    assert src.encoding == "utf-8" and src.text.startswith("<?xml")
    doc, diags = check_source(src)
    (d,) = [d for d in diags if d.code == "BT001"]
    assert (d.span.start, d.span.end) == (30, 30 + len(enc))
    assert d.fixes and d.fixes[0].title == 'Declare encoding="UTF-8"'
    assert [x.code for x in diags if x.severity == 1] == ["BT001"]  # the tree itself still checked: fine


def test_a_file_not_valid_in_its_declared_utf7_is_bt001():
    src = source.decode(declared("utf-7").replace(b"<AlwaysSuccess/>", b'<Script code="x:=1+2"/>'))
    assert src.encoding == "utf-8" and "not valid utf-7" in src.declared


def test_fix_declares_utf8_and_simulate_refuses_like_check(tmp_path, capsys):
    f = tmp_path / "b64.xml"
    f.write_bytes(declared("base64"))
    assert main(["check", str(f)]) == 1
    assert f"{f}:1:31: error BT001" in capsys.readouterr().out
    assert main(["fix", "--write", str(f)]) == 0
    assert 'fixed BT001: Declare encoding="UTF-8"' in capsys.readouterr().err
    assert f.read_bytes().startswith(b'<?xml version="1.0" encoding="UTF-8"?>')
    f.write_bytes(declared("rot13"))
    assert main(["simulate", "--task", "t1-navigation", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:1:31: error BT001" in err and "not simulated" in err


def test_included_and_palette_files_naming_no_text_encoding(tmp_path, capsys):
    inc = tmp_path / "inc.xml"
    inc.write_bytes(b'<?xml version="1.0" encoding="zlib"?>\n<root BTCPP_format="4"><BehaviorTree ID="Sub">'
                    b"<AlwaysSuccess/></BehaviorTree></root>\n")
    main_f = tmp_path / "main.xml"
    main_f.write_text('<root BTCPP_format="4" main_tree_to_execute="M">\n  <include path="inc.xml"/>\n'
                      '  <BehaviorTree ID="M"><SubTree ID="Sub"/></BehaviorTree>\n</root>\n')
    assert main(["check", str(main_f)]) == 0  # the include is read as UTF-8 (its tree counts) and warned about
    out = capsys.readouterr().out
    assert f"{main_f}:2:18: warning BT018" in out and "declare encoding" in out and "zlib" not in out
    pal = tmp_path / "pal.xml"
    pal.write_bytes(b'<?xml version="1.0" encoding="base64"?>\n' + PALETTE.encode())
    assert "MoveTo" in Palette.from_files([str(pal)]).nodes


# --- 8. files declared UTF-7: nothing to fix, nothing rewritten ----------------------------------------

def test_a_utf7_file_with_nothing_to_fix_is_not_rewritten(tmp_path, capsysbinary):
    data = declared("utf-7", b"<!-- a~b\\c -->\n")  # valid UTF-7 that Python would encode differently
    f = tmp_path / "u7.xml"
    f.write_bytes(data)
    os.utime(f, (1_000_000_000, 1_000_000_000))
    assert main(["fix", "--write", str(f)]) == 0
    assert f.read_bytes() == data and f.stat().st_mtime == 1_000_000_000
    assert main(["fix", str(f)]) == 0
    assert capsysbinary.readouterr().out == data


def test_fix_of_a_utf7_file_keeps_the_untouched_bytes(tmp_path, capsysbinary):
    data = declared("utf-7", b"<!-- a~b\\c -->\n").replace(b"<AlwaysSuccess/>", b"<AlwaysSucess/>")
    f = tmp_path / "u7.xml"
    f.write_bytes(data)
    main(["fix", str(f)])
    assert capsysbinary.readouterr().out == data.replace(b"<AlwaysSucess/>", b"<AlwaysSuccess/>")


# --- 3. output that cannot be written ------------------------------------------------------------------

def test_schema_into_a_missing_folder_is_a_clear_error(tmp_path, capsys):
    assert main(["schema", "-o", str(tmp_path / "missing" / "bt.xsd")]) == 2
    err = capsys.readouterr().err
    assert f"treewright schema: cannot write {tmp_path / 'missing' / 'bt.xsd'}: No such file or directory" in err
    assert leftovers(tmp_path, set()) == []


def test_schema_and_fix_into_a_directory_are_a_clear_error(tmp_path, bad, capsys):
    out = tmp_path / "out"
    out.mkdir()
    assert main(["schema", "-o", str(out)]) == 2
    assert f"treewright schema: cannot write {out}: Is a directory" in capsys.readouterr().err
    f, pal = bad
    assert main(["fix", "--palette", str(pal), "-o", str(out), str(f)]) == 2
    assert f"treewright fix: cannot write {out}: Is a directory" in capsys.readouterr().err
    assert leftovers(out, set()) == []


def many_findings(tmp_path) -> Path:
    f = tmp_path / "many.xml"
    f.write_text('<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M"><Sequence>'
                 + '<moveTo x="1"/>' * 600 + "</Sequence></BehaviorTree></root>\n")
    return f


def test_check_into_a_pipe_closed_early_exits_quietly(tmp_path):
    f = many_findings(tmp_path)
    p = subprocess.Popen([sys.executable, "-m", "treewright", "check", str(f)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    first = p.stdout.readline()
    p.stdout.close()  # like `| head -1`
    err = p.stderr.read()
    assert p.wait(timeout=60) == 141
    assert b"BT030" in first and b"Traceback" not in err and b"Exception ignored" not in err


@pytest.mark.parametrize("fmt", ["text", "json"])
def test_check_onto_a_full_device_says_so(tmp_path, fmt):
    f = many_findings(tmp_path)
    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "treewright", "check", "--format", fmt, str(f)], stdout=full,
                           stderr=subprocess.PIPE, timeout=60)
    assert r.returncode == 2
    assert b"treewright check: cannot write to standard output: No space left on device" in r.stderr
    assert b"Traceback" not in r.stderr and b"Exception ignored" not in r.stderr


def test_fix_onto_a_full_device_says_so(bad):
    f, pal = bad
    with open("/dev/full", "w") as full:
        r = subprocess.run([sys.executable, "-m", "treewright", "fix", str(f)], stdout=full, stderr=subprocess.PIPE,
                           timeout=60)
    assert r.returncode == 2 and b"cannot write to standard output" in r.stderr and b"Traceback" not in r.stderr


# --- 8. BT005 says the limit the code applies, in one unit ----------------------------------------------

def test_bt005_names_the_limit_in_mib():
    assert MAX_BYTES == 20 * 2 ** 20
    p = parse_xml("<root>" + " " * MAX_BYTES + "</root>").problem
    assert p.code == "BT005" and "up to 20 MiB (20,971,520 bytes)" in p.message
    assert " MB" not in p.message and "21" not in p.message.split("(")[0]
