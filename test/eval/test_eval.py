"""`treewright eval` end to end on a tiny random model built offline: real generation (transformers,
xgrammar), real validator, real BehaviorTree.CPP loader, real PyBullet simulation (one seed)."""
import json
import os
from pathlib import Path

import pytest

from treewright import cli
from treewright.bt.palette import Palette
from treewright.check import check_text
from treewright.check.diagnostic import Severity
from treewright.eval.cells import Cell, CellStore, plan
from treewright.eval.judge import btcpp_applicability, judge_btcpp
from treewright.eval.report import build_report
from treewright.eval.runner import EvalOptions, run_eval
from treewright.sim.api import simulate
from treewright.taskdir import task_palette

TASKS = ["t1-navigation", "t5-exploration"]  # ports on MoveTo / a port-less palette (BT.CPP can judge)
MODES = ["raw", "constrained"]


def options(out, models, **kw):
    # small grammar bounds so that even a random model closes its tree within the token budget
    base = dict(out_dir=str(out), models=[str(m) for m in models], tasks=list(TASKS), shots=[0], modes=list(MODES),
                seeds=[0], sim_seeds=[1], max_new_tokens=160, max_depth=2, max_children=2, max_value_chars=4,
                max_ws=1)
    base.update(kw)
    return EvalOptions(**base)


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory, tiny_model_dir, broken_model_dir):
    out = tmp_path_factory.mktemp("eval")
    summary = run_eval(options(out, [tiny_model_dir, broken_model_dir]), progress=False)
    rep = build_report(out)
    return out, summary, rep


def _cell_files(out: Path) -> dict[str, dict]:
    return {p.stem: json.loads(p.read_text()) for p in sorted((out / "cells").glob("*.json"))}


def test_cells_are_written_with_their_trees(evaluated):
    out, summary, _ = evaluated
    files = _cell_files(out)
    assert summary["planned"] == summary["ran"] == 2 * len(TASKS) * len(MODES) == len(files)
    good = [r for r in files.values() if r["status"] == "done"]
    assert len(good) == len(TASKS) * len(MODES)
    for r in good:
        tree = (out / "cells" / r["tree_file"]).read_text()
        assert r["tree_file"] == r["key"] + ".xml"
        assert (out / "cells" / r["raw_file"]).is_file()
        # the syntax verdict is the validator's on the stored tree
        _doc, diags = check_text(tree, Palette.from_files([task_palette(r["cell"]["task"])]))
        assert r["syntax"]["validator"]["ok"] == (not [d for d in diags if d.severity == Severity.ERROR])
        for step in ("decode_s", "validate_s", "btcpp_s", "simulate_s"):
            assert r["timing"][step] >= 0.0
        assert r["generation"]["new_tokens"] > 0
    # raw = unconstrained answer, judged as given: the random model's text is not a tree
    assert all(not r["syntax"]["validator"]["ok"] for r in good if r["cell"]["mode"] == "raw")
    # constrained decoding that ran to its end gives valid trees, and the simulator really ran them
    cons = [r for r in good if r["cell"]["mode"] == "constrained" and r["generation"]["stop"] == ["eos"]]
    assert cons
    assert all(r["syntax"]["validator"]["ok"] for r in cons)
    assert all(not r["simulation"]["invalid"] and r["simulation"]["seeds_run"] == 1 for r in cons)


def test_failing_cells_are_recorded_not_fatal(evaluated, broken_model_dir):
    out, summary, rep = evaluated
    bad = [r for r in _cell_files(out).values() if r["status"] != "done"]
    assert len(bad) == summary["failed"] == len(TASKS) * len(MODES)
    assert all(r["cell"]["model"] == str(broken_model_dir) for r in bad)
    # the model's weights are garbage: the error says so, the traceback is kept, no tree
    assert all(r["error"].startswith("generation failed:") and "safetensor" in r["error"].lower()
               and r["traceback"] and r["tree_file"] is None for r in bad), bad[0]["error"]
    assert rep["counts"]["failed"] == len(bad)
    md = (out / "report.md").read_text()
    assert "Failed cells" in md and bad[0]["key"] in md


def test_second_run_does_no_work_and_retry_failed_redoes_only_failures(evaluated, tiny_model_dir, broken_model_dir):
    out, _, _ = evaluated
    before = {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()}
    again = run_eval(options(out, [tiny_model_dir, broken_model_dir]), progress=False)
    assert again["ran"] == 0 and again["skipped"] == again["planned"] == 2 * len(TASKS) * len(MODES)
    assert {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()} == before
    retry = run_eval(options(out, [tiny_model_dir, broken_model_dir], retry_failed=True), progress=False)
    assert retry["ran"] == retry["failed"] == len(TASKS) * len(MODES)  # the broken model still fails
    after = {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()}
    changed = {n for n in after if after[n] != before.get(n)}
    broken = Cell(str(broken_model_dir), "x", 0, "raw", 0).model_label
    assert changed and all(n.startswith(broken + "__") for n in changed)


def test_changed_settings_recompute_stale_cells(tmp_path, tiny_model_dir):
    opts = options(tmp_path, [tiny_model_dir], tasks=["t5-exploration"], modes=["constrained"])
    assert run_eval(opts, progress=False)["ran"] == 1
    assert run_eval(opts, progress=False)["ran"] == 0
    opts2 = options(tmp_path, [tiny_model_dir], tasks=["t5-exploration"], modes=["constrained"], max_new_tokens=150)
    assert run_eval(opts2, progress=False)["ran"] == 1  # another token budget: not the same cell result


def test_report_numbers_recompute_from_the_cells(evaluated):
    out, _, _ = evaluated
    rep = json.loads((out / "report.json").read_text())
    files = list(_cell_files(out).values())
    assert rep["counts"]["planned"] == len(files) and rep["counts"]["done"] == sum(r["status"] == "done" for r in files)
    for label in rep["models"]:
        mine = [r for r in files if r["key"].split("__")[0] == label]
        assert mine
        for mode in MODES:
            cs = [r for r in mine if r["cell"]["mode"] == mode and r["cell"]["shots"] == 0]
            ok = sum(1 for r in cs if r["status"] == "done" and r["syntax"]["validator"]["ok"])
            got = rep["syntax"][label]["0"][mode]
            assert (got["ok"], got["n"]) == (ok, len(cs))
            assert got["pct"] == round(100.0 * ok / len(cs), 1)
            for t in TASKS:
                ct = [r for r in cs if r["cell"]["task"] == t]
                v = rep["validation"][label][t]["0"][mode]
                assert v["passed"] == sum(1 for r in ct if r["status"] == "done" and r["simulation"]["passed"])
                assert v["n"] == len(ct) and v["cells"] == [r["key"] for r in ct]
                tm = rep["time"][label][t]["0"][mode]
                dec = [r["timing"]["decode_s"] for r in ct if r["timing"].get("decode_s") is not None]
                assert tm["decode_s"] == (round(sum(dec) / len(dec), 2) if dec else None)
            judged = [r for r in cs if r["status"] == "done" and r["syntax"]["btcpp"]["status"] in ("ok", "error")]
            b = rep["btcpp"][label]["0"][mode]
            assert b["judged"] == len(judged)
            assert b["loaded"] == sum(r["syntax"]["btcpp"]["status"] == "ok" for r in judged)
    # the markdown shows those numbers
    md = (out / "report.md").read_text()
    lab = next(label for label in rep["models"] if rep["syntax"][label]["0"]["constrained"]["ok"])
    s = rep["syntax"][lab]["0"]["constrained"]
    assert f"{s['pct']:g}% ({s['ok']}/{s['n']})" in md
    assert "paper LlamaChat" in md and "88.9%" in md  # the paper's figures, labelled
    assert (out / "chart.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_report_only_rebuilds_the_same_report(evaluated, capsys):
    out, _, _ = evaluated
    old = json.loads((out / "report.json").read_text())
    (out / "report.md").unlink()
    (out / "chart.png").unlink()
    assert cli.main(["eval", "--report-only", "-o", str(out)]) == 0
    new = json.loads((out / "report.json").read_text())
    for k in ("counts", "syntax", "btcpp", "validation", "time", "validation_totals"):
        assert new[k] == old[k]
    assert new["meta"] == old["meta"]
    assert (out / "report.md").is_file() and (out / "chart.png").is_file()
    assert "cells done" in capsys.readouterr().out


def test_cell_verdict_is_the_simulators_on_the_stored_tree(evaluated):
    out, _, _ = evaluated
    store = CellStore(out)
    checked = 0
    for rec in store.records():
        if rec["status"] != "done":
            continue
        tree = store.tree(rec)
        rep = simulate(tree, rec["cell"]["task"], seeds=[1])
        assert rec["simulation"]["passed"] == rep.passed
        assert rec["simulation"]["reason"] == rep.reason
        assert rec["simulation"]["invalid"] == rep.invalid
        checked += 1
    assert checked == len(TASKS) * len(MODES)


def test_btcpp_judge_only_where_it_can_judge():
    pal = Palette.from_files([task_palette("t1-navigation")])
    with_ports = ('<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><MoveTo x="1" y="2"/></Sequence>'
                  '</BehaviorTree></root>')
    assert "carries ports" in btcpp_applicability(with_ports, pal)
    r = judge_btcpp(with_ports, pal)
    assert r["status"] == "n/a" and r["ok"] is None
    # built-in ports are BT.CPP's own: judged
    ok = ('<root BTCPP_format="4"><BehaviorTree ID="M"><RetryUntilSuccessful num_attempts="2"><MoveTo/>'
          '</RetryUntilSuccessful></BehaviorTree></root>')
    assert judge_btcpp(ok, pal)["status"] == "ok"
    bad = '<root BTCPP_format="4"><BehaviorTree ID="M"><Inverter><MoveTo/><MoveTo/></Inverter></BehaviorTree></root>'
    r = judge_btcpp(bad, pal)
    assert r["status"] == "error" and "Inverter" in r["message"]
    assert judge_btcpp('<root BTCPP_format="4"><BehaviorTree ID="M"><Fly/></BehaviorTree></root>', pal)["status"] == "error"


def test_plan_and_bad_requests(tmp_path, tiny_model_dir, capsys):
    cells = plan(["embedded"], ["t1-navigation", "t2-priority-navigation"], [0, 1],
                 ["repair", "raw", "fixed", "constrained"], [0, 7])
    assert len(cells) == 2 * 2 * 4 * 2 and len({c.key for c in cells}) == len(cells)
    assert cells[0].key == "embedded__t1-navigation__0shot__raw__seed0"
    for argv, msg in [
        (["--tasks", "t42-nothing"], "unknown task"),
        (["--modes", "raw,magic"], "unknown mode"),
        (["--shots", "2"], "--shots"),
        (["--model", str(tmp_path / "no-such-model")], "neither a model config"),
        (["--sim-seeds", "a,b"], "--sim-seeds"),
    ]:
        base = ["eval", "-q", "-o", str(tmp_path / "o"), "--model", str(tiny_model_dir)]
        assert cli.main(base + argv) == 2, argv
        assert msg in capsys.readouterr().err, argv
    assert cli.main(["eval", "--report-only", "-o", str(tmp_path / "empty")]) == 2
    assert "nothing to report" in capsys.readouterr().err


def test_workers_run_cells_in_processes(tmp_path, tiny_model_dir):
    opts = options(tmp_path, [tiny_model_dir], modes=["constrained"], workers=2)
    s = run_eval(opts, progress=False)
    assert s["ran"] == len(TASKS) and s["failed"] == 0
    pids = {r["pid"] for r in CellStore(tmp_path).records()}
    assert len(pids) == 2 and os.getpid() not in pids  # one group per worker process


def test_portable_job_files_resume_in_the_driver(tmp_path, tiny_model_dir):
    """The contract for outside schedulers: a group run elsewhere returns its cell files; the driver
    writes them and a local run then has nothing left to do."""
    from dataclasses import asdict

    from treewright.eval.runner import groups_of, run_cells_portable

    opts = options(tmp_path / "driver", [tiny_model_dir], tasks=["t5-exploration"], modes=["constrained"])
    cells = plan(opts.models, opts.tasks, opts.shots, opts.modes, opts.seeds)
    (group,) = groups_of(cells)
    files = run_cells_portable([c.to_dict() for c in group], asdict(opts))
    assert set(files) == {cells[0].key + ext for ext in (".json", ".xml", ".raw.txt")}
    CellStore(opts.out_dir).import_files(files)
    assert run_eval(opts, progress=False)["ran"] == 0
    rep = build_report(opts.out_dir)
    assert rep["counts"]["done"] == rep["counts"]["planned"] == 1


def test_interrupt_keeps_finished_cells_and_rerun_resumes(tmp_path, tiny_model_dir):
    """Ctrl-C (SIGINT) on a running `treewright eval`: exit 130, the finished cells are kept and
    reported as a partial report, and the rerun computes only the rest."""
    import signal
    import subprocess
    import sys
    import time

    from treewright import ROOT

    out = tmp_path / "o"
    argv = [sys.executable, "-m", "treewright", "eval", "-q", "--model", str(tiny_model_dir), "--tasks",
            ",".join(TASKS), "--shots", "0,1", "--modes", "constrained", "--sim-seeds", "1", "--max-new-tokens", "160",
            "--max-depth", "2", "--max-children", "2", "--seed", "0", "--seed", "1", "-o", str(out)]
    planned = 2 * 2 * len(TASKS)  # tasks x shots x seeds: enough that the interrupt lands while cells remain
    # a clean environment and signal state for the child: nothing an earlier test left in this process
    # (variables, an ignored or blocked SIGINT) may change how the evaluation takes Ctrl-C
    keep = ("PATH", "HOME", "TREEWRIGHT_CACHE", "HF_HUB_OFFLINE", "TMPDIR", "LANG")
    env = {k: os.environ[k] for k in keep if k in os.environ} | {"PYTHONPATH": str(ROOT / "server")}

    def fresh_signals():
        signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT])
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    p = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=fresh_signals)
    deadline = time.time() + 120
    while time.time() < deadline and not list((out / "cells").glob("*.json")) and p.poll() is None:
        time.sleep(0.2)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    done = list((out / "cells").glob("*.json"))
    assert 1 <= len(done) < planned
    md = (out / "report.md").read_text()
    assert f"PARTIAL: {len(done)} of {planned} planned cells done" in md
    p2 = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=300)
    assert p2.returncode == 0, p2.stderr
    assert f"{planned - len(done)} cell(s) run (0 failed), {len(done)} already done" in p2.stdout
    assert f"complete: {planned} of {planned} planned cells done" in (out / "report.md").read_text()
