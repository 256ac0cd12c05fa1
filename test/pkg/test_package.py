"""`pip install` of the built wheel into a fresh environment outside the repository: the CLI and the
server work from an empty folder, with the package's own data. The core install is real (lxml, pygls,
lsprotocol, pyzmq from the package index, at the versions of server/requirements.txt); for simulate and
generate, the fresh environment then also sees the heavy packages of the test environment (a path
file), as `pip install 'treewright[all]'` would provide them, without downloading torch again."""
import json
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest
from lxml import etree

from conftest import REPO, clean_env, run

BROKEN = REPO / "examples" / "broken-navigation.xml"


def _heavy_site_packages() -> Path:
    """The site-packages folder of the test environment that holds torch and pybullet."""
    import importlib.util

    spec = importlib.util.find_spec("torch")
    return Path(spec.submodule_search_locations[0]).parent


@pytest.fixture(scope="module")
def fresh(built, tmp_path_factory):
    """A new virtualenv with the wheel installed (core only) and an empty working folder."""
    root = tmp_path_factory.mktemp("fresh")
    venv = root / "venv"
    run([sys.executable, "-m", "venv", venv], cwd=root, check=True)
    p = run([venv / "bin" / "pip", "install", "-q", built["wheel"], "-c", REPO / "server" / "requirements.txt"],
            cwd=root, timeout=900, check=True)
    work = root / "work"
    work.mkdir()
    env = clean_env(TREEWRIGHT_CACHE=str(root / "cache"), HF_HUB_OFFLINE="1", HOME=str(root / "home"))
    return {"venv": venv, "bin": venv / "bin" / "treewright", "work": work, "env": env, "pip": p}


def tw(fresh, *args, **kw):
    return run([fresh["bin"], *args], cwd=fresh["work"], env=fresh["env"], **kw)


def test_wheel_carries_the_data_and_the_sdist_too(built):
    names = set(zipfile.ZipFile(built["wheel"]).namelist())
    for f in ["treewright/data/schemas/builtins-v4.json", "treewright/data/schemas/builtins-v3.json",
              "treewright/data/schemas/task.schema.json", "treewright/data/models/embedded.json",
              "treewright/data/models/embedded-adapter/adapter_model.safetensors",
              "treewright/data/models/embedded-adapter/adapter_config.json",
              "treewright/data/models/embedded-mix-adapter/adapter_model.safetensors",
              "treewright/data/models/embedded-mix-adapter/adapter_config.json",
              "treewright/eval/paper_figures.json", "treewright/sim/worlds/nav.py"]:
        assert f in names, f
    tasks = sorted(p.name for p in (REPO / "tasks").iterdir() if (p / "task.json").is_file())
    assert len(tasks) == 9
    for t in tasks:
        for f in ("task.json", "palette.xml", "reference.xml"):
            assert f"treewright/data/tasks/{t}/{f}" in names
    assert not any(n.startswith("treewright/data/models/data/") for n in names)  # training data stays out
    meta = next(n for n in names if n.endswith(".dist-info/METADATA"))
    text = zipfile.ZipFile(built["wheel"]).read(meta).decode()
    for extra in ("gen", "sim", "ray", "all"):
        assert f"Provides-Extra: {extra}" in text
    assert "Requires-Dist: lxml" in text and "Requires-Dist: torch" in text and 'extra == "gen"' in text
    # a wheel built from the sdist (no repository around it) carries the same files
    with tarfile.open(built["sdist"]) as tf:
        tf.extractall(built["root"] / "sdist", filter="data")
    (unpacked,) = (built["root"] / "sdist").iterdir()
    out = built["root"] / "from-sdist"
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", out, unpacked],
        cwd=built["root"], check=True)
    (again,) = out.glob("*.whl")
    assert {n for n in zipfile.ZipFile(again).namelist() if "/data/" in n} == {n for n in names if "/data/" in n}


def test_core_install_is_light_and_works_from_an_empty_folder(fresh):
    pip_list = run([fresh["venv"] / "bin" / "pip", "list", "--format", "json"], cwd=fresh["work"], env=fresh["env"], check=True)
    installed = {d["name"].lower() for d in json.loads(pip_list.stdout)}
    assert {"treewright", "lxml", "pygls", "lsprotocol", "pyzmq"} <= installed
    assert not installed & {"torch", "pybullet", "numpy", "transformers", "ray"}

    p = tw(fresh, "--version")
    assert p.returncode == 0 and p.stdout.strip() == "treewright 0.1.0"
    where = run([fresh["venv"] / "bin" / "python", "-c", "import treewright; print(treewright.__file__); print(treewright.ROOT)"],
                cwd=fresh["work"], env=fresh["env"], check=True).stdout.split()
    assert str(fresh["venv"]) in where[0] and where[1].endswith("site-packages/treewright/data")

    work = fresh["work"]
    (work / "tree.xml").write_bytes(BROKEN.read_bytes())
    p = tw(fresh, "check", "--task", "t1-navigation", "tree.xml")
    assert p.returncode == 1, p.stderr
    assert "tree.xml:7:8: error BT030" in p.stdout and "Did you mean MoveTo?" in p.stdout
    assert "Traceback" not in p.stderr
    p = tw(fresh, "check", "--task", "t1-navigation", "--format", "sarif", "tree.xml")
    assert p.returncode == 1 and json.loads(p.stdout)["version"] == "2.1.0"

    p = tw(fresh, "fix", "--task", "t1-navigation", "-o", "fixed.xml", "tree.xml")
    assert (work / "fixed.xml").is_file() and "fixed BT030: Rename to MoveTo" in p.stderr
    assert tw(fresh, "check", "--task", "t1-navigation", "fixed.xml").stdout.count("BT030") == 0

    p = tw(fresh, "schema", "--task", "t1-navigation", "-o", "bt.xsd")
    assert p.returncode == 0, p.stderr
    schema = etree.XMLSchema(etree.parse(str(work / "bt.xsd")))
    ref = etree.parse(str(REPO / "tasks" / "t1-navigation" / "reference.xml"))
    assert schema.validate(ref), schema.error_log

    # the language server starts and answers `initialize` (the editor's first request)
    body = json.dumps({"jsonrpc": "2.0", "id": 1, "method": "initialize",
                       "params": {"processId": None, "rootUri": None, "capabilities": {}}})
    msg = f"Content-Length: {len(body)}\r\n\r\n{body}"
    exit_msg = json.dumps({"jsonrpc": "2.0", "method": "exit"})
    msg += f"Content-Length: {len(exit_msg)}\r\n\r\n{exit_msg}"
    import subprocess

    srv = subprocess.run([str(fresh["bin"]), "serve"], input=msg, capture_output=True, text=True, timeout=60,
                         cwd=work, env=fresh["env"])
    assert '"capabilities"' in srv.stdout and '"id": 1' in srv.stdout.replace('"id":1', '"id": 1'), srv.stderr[-2000:]


def test_a_command_without_its_extra_says_which_to_install(fresh):
    work = fresh["work"]
    (work / "ref.xml").write_bytes((REPO / "tasks" / "t1-navigation" / "reference.xml").read_bytes())
    cases = [(["simulate", "--task", "t1-navigation", "ref.xml"], "sim"),
             (["generate", "--task", "t1-navigation", "-o", "g.xml"], "gen"),
             (["eval", "--tasks", "t1", "-o", "ev"], "gen"),
             (["train", "--out", "run"], "gen")]
    for args, extra in cases:
        p = tw(fresh, *args)
        lines = p.stderr.strip().splitlines()
        assert p.returncode == 2 and len(lines) == 1, (args, p.stderr)
        assert f"pip install 'treewright[{extra}]'" in lines[0] and lines[0].startswith(f"treewright {args[0]}: needs the {extra} extra")


def test_simulate_and_generate_with_the_heavy_packages(fresh, tiny_model_dir):
    venv = fresh["venv"]
    purelib = run([venv / "bin" / "python", "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                  cwd=fresh["work"], env=fresh["env"], check=True).stdout.strip()
    Path(purelib, "heavy-extras.pth").write_text(f"import site; site.addsitedir({str(_heavy_site_packages())!r})\n")
    work = fresh["work"]
    (work / "ref.xml").write_bytes((REPO / "tasks" / "t1-navigation" / "reference.xml").read_bytes())

    p = tw(fresh, "simulate", "--task", "t1-navigation", "--report", "rep", "ref.xml")
    assert p.returncode == 0, p.stdout + p.stderr
    assert json.loads((work / "rep" / "report.json").read_text())["passed"] is True
    assert (work / "rep" / "path.png").is_file()

    p = tw(fresh, "generate", "--task", "t1-navigation", "--model", tiny_model_dir, "--samples", "1",
           "--max-depth", "2", "--max-children", "2", "--max-new-tokens", "120", "-o", "gen.xml", "--json", "-q")
    assert p.returncode in (0, 1), p.stderr  # 1: a random model's tree may keep an error; never a crash
    j = json.loads(p.stdout)
    assert j["ok"] == (p.returncode == 0) and (work / "gen.xml").read_text().strip() == j["tree"].strip()
    assert j["tree"].lstrip().startswith("<root") and "MoveTo" in j["prompt"]  # the packaged task's palette

    # the embedded default resolves to the configs and adapter inside the package (nothing is loaded)
    code = ("from treewright.gen.backend import resolve_model; s = resolve_model('embedded'); "
            "print(s.adapter); print(s.mix_adapter)")
    adapter, mix = run([venv / "bin" / "python", "-c", code], cwd=work, env=fresh["env"], check=True).stdout.split()
    assert adapter.endswith("site-packages/treewright/data/models/embedded-adapter")
    assert mix.endswith("site-packages/treewright/data/models/embedded-mix-adapter")


def test_which_extra_a_missing_module_belongs_to():
    from treewright.extras import MissingExtra, install_hint, needed_extra

    assert needed_extra(ModuleNotFoundError("No module named 'pybullet'", name="pybullet")) == ("sim", "pybullet")
    assert needed_extra(ModuleNotFoundError("x", name="torch.nn")) == ("gen", "torch")
    assert needed_extra(ModuleNotFoundError("x", name="ray")) == ("ray", "ray")
    assert needed_extra(ModuleNotFoundError("x", name="numpy")) == ("sim", "numpy")
    assert needed_extra(MissingExtra("gen", "numpy")) == ("gen", "numpy")  # eval asks for gen, which holds sim
    assert needed_extra(ModuleNotFoundError("x", name="lxml")) is None  # core: a broken install, not an extra
    try:
        try:
            raise ModuleNotFoundError("x", name="xgrammar")
        except ModuleNotFoundError as e:
            raise RuntimeError("grammar failed") from e
    except RuntimeError as wrapped:
        assert needed_extra(wrapped) == ("gen", "xgrammar")
    assert install_hint("ray", "ray") == "needs the ray extra (the package 'ray' is not installed): pip install 'treewright[ray]'"
