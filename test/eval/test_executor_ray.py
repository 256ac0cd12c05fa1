"""`treewright eval --executor ray`: the cells as Ray tasks on a local Ray instance started for the run,
with the tiny offline model: cell files as the local executor writes them, one model load per Ray worker."""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

from treewright.eval.rayexec import Executor, parse_executor

ARGS = ["--tasks", "t1-navigation,t5-exploration", "--shots", "0", "--modes", "raw,constrained", "--sim-seeds", "1",
        "--max-new-tokens", "120", "--max-depth", "2", "--max-children", "2", "-q"]


def _eval(tmp_path, *args, **env_extra):
    # HOME: Ray keeps its authentication token in ~/.ray; a test leaves the user's own alone
    env = dict(os.environ, HF_HUB_OFFLINE="1", TOKENIZERS_PARALLELISM="false", HOME=str(tmp_path / "home"), **env_extra)
    p = subprocess.Popen([sys.executable, "-m", "treewright", "eval", *map(str, args)], cwd=tmp_path, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out, err = p.communicate(timeout=600)
    return p.pid, p.returncode, out, err


def test_cells_run_as_ray_tasks_and_resume_locally(tmp_path, tiny_model_dir):
    driver, rc, out, err = _eval(tmp_path, "--executor", "ray", "--workers", "1", "--model", tiny_model_dir, *ARGS, "-o", "ev")
    assert rc == 0, out + err
    assert "4 cell(s) run (0 failed)" in out and "Traceback" not in err
    cells = [json.loads(p.read_text()) for p in sorted((tmp_path / "ev" / "cells").glob("*.json"))]
    assert len(cells) == 4 and all(c["status"] == "done" for c in cells)
    for c in cells:  # the tree and the model's answer beside each record, as a local run writes them
        assert (tmp_path / "ev" / "cells" / c["tree_file"]).is_file() and (tmp_path / "ev" / "cells" / c["raw_file"]).is_file()
        assert c["syntax"]["validator"]["ok"] in (True, False) and "passed" in c["simulation"]
    pids = {c["pid"] for c in cells}
    assert len(pids) == 1 and driver not in pids  # one Ray worker process ran both groups
    loads = sorted(c["timing"]["model_load_s"] for c in cells)
    assert loads[-1] > 5 * max(loads[-2], 0.01)  # the model was loaded once, then kept for the second group
    report = (tmp_path / "ev" / "report.md").read_text()
    assert "--executor ray" in report or "--executor ray" in (tmp_path / "ev" / "report.json").read_text()

    # the same cells under the local executor: nothing left to do (same files, same fingerprints)
    _, rc, out, err = _eval(tmp_path, "--model", tiny_model_dir, *ARGS, "-o", "ev")
    assert rc == 0 and "0 cell(s) run (0 failed), 4 already done" in out, out + err


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_cells_run_on_a_ray_cluster_at_an_address(tmp_path, tiny_model_dir):
    """`ray start --head` on the loopback address (its own process group, ended by its id), then
    `--executor ray=127.0.0.1:PORT` connects to it."""
    port = _free_port()
    temp = tempfile.mkdtemp(prefix="tw-ray-", dir="/tmp")  # short: Ray's socket paths live under it
    ray_cli = [sys.executable, "-c", "from ray.scripts.scripts import main; main()"]
    env = dict(os.environ, RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER="0", RAY_USAGE_STATS_ENABLED="0", RAY_AUTH_MODE="token",
               HOME=str(tmp_path / "home"))
    subprocess.run([*ray_cli, "get-auth-token", "--generate"], env=env, capture_output=True, check=True, timeout=120)
    assert (tmp_path / "home" / ".ray" / "auth_token").is_file()  # the cluster and its clients share this token
    head = subprocess.Popen([*ray_cli, "start", "--head",
                             "--block", f"--port={port}", "--node-ip-address=127.0.0.1", "--num-cpus=1",
                             "--include-dashboard=false", "--disable-usage-stats", f"--temp-dir={temp}"],
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while True:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            assert head.poll() is None and time.monotonic() < deadline, "ray start --head did not come up"
            time.sleep(0.5)
        driver, rc, out, err = _eval(tmp_path, "--executor", f"ray=127.0.0.1:{port}", "--model", tiny_model_dir,
                                     "--tasks", "t5-exploration", "--shots", "0", "--modes", "constrained",
                                     "--sim-seeds", "1", "--max-new-tokens", "120", "--max-depth", "2",
                                     "--max-children", "2", "-q", "-o", "ev", RAY_AUTH_MODE="token")
        assert rc == 0 and "1 cell(s) run (0 failed)" in out, out + err
        (cell,) = [json.loads(p.read_text()) for p in (tmp_path / "ev" / "cells").glob("*.json")]
        assert cell["status"] == "done" and cell["pid"] != driver
    finally:
        os.killpg(head.pid, signal.SIGTERM)  # the head and the Ray processes it started, nothing else
        try:
            head.wait(timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(head.pid, signal.SIGKILL)
            head.wait(timeout=30)
        shutil.rmtree(temp, ignore_errors=True)


def test_executor_option(tmp_path):
    assert parse_executor("local") == Executor() and parse_executor("ray") == Executor("ray")
    assert parse_executor("ray=127.0.0.1:6379") == Executor("ray", "127.0.0.1:6379")
    assert str(parse_executor("ray=auto")) == "ray=auto"
    _, rc, _, err = _eval(tmp_path, "--executor", "spark", "-o", "ev")
    assert rc == 2 and err.strip() == "treewright eval: unknown executor 'spark': give local, ray or ray=ADDRESS"
    _, rc, _, err = _eval(tmp_path, "--executor", "ray=", "-o", "ev")
    assert rc == 2 and "ray=ADDRESS needs an address" in err
