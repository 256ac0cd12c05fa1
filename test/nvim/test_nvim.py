"""The server under a second real client: headless Neovim (Debian's 0.7.2) receiving diagnostics.

Neovim comes from scripts/e2e's apt step (`apt-get install neovim`); without it this test fails
with that instruction rather than skipping."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from treewright.bt.text import TextIndex
from treewright.check import check_text

HERE = Path(__file__).resolve().parent

TREE = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
      <FlyTo x="1"/>
      <Inverter/>
    </Sequence>
  </BehaviorTree>
</root>
"""


def test_neovim_receives_diagnostics(tmp_path):
    nvim = shutil.which("nvim")
    assert nvim, "nvim not found: install Debian's neovim (bash scripts/e2e --tools-only does, via apt-get)"
    f = tmp_path / "tree.xml"
    f.write_text(TREE)
    env = dict(os.environ, TW_PYTHON=sys.executable, TW_FILE=str(f), TW_ROOT=str(tmp_path),
               TW_DELETE_LINE=str(TREE.splitlines().index('      <FlyTo x="1"/>')),
               XDG_CONFIG_HOME=str(tmp_path / "cfg"), XDG_DATA_HOME=str(tmp_path / "data"),
               XDG_STATE_HOME=str(tmp_path / "state"), XDG_CACHE_HOME=str(tmp_path / "cache"))
    r = subprocess.run([nvim, "--headless", "--clean", "-n", "-c", f"luafile {HERE / 'diagnostics.lua'}"],
                       capture_output=True, text=True, timeout=60, env=env, cwd=tmp_path)
    lines = [ln for ln in (r.stdout + r.stderr).splitlines() if ln.strip()]
    assert r.returncode == 0, lines
    diags = [json.loads(ln) for ln in lines if ln.startswith("{")]
    by_code = {d["code"]: d for d in diags}
    # exactly what the core reports, at the same places (ASCII text: columns agree)
    _, core = check_text(TREE)
    index = TextIndex(TREE)
    assert sorted((d["code"], d["lnum"], d["col"]) for d in diags) == \
        sorted((c.code, *index.position(c.span.start)) for c in core)
    fly = by_code["BT030"]
    assert (fly["lnum"], fly["col"]) == (4, 7) and fly["severity"] == 1 and fly["source"] == "treewright"
    assert "FlyTo" in fly["message"]
    after = next(ln for ln in lines if ln.startswith("AFTER_EDIT"))
    assert after.split()[1] == "true", after
    assert int(after.split()[2]) == len(diags) - 1
