"""The pre-commit hook (.pre-commit-hooks.yaml, id treewright-check) run by the real pre-commit on a
sample repository: pre-commit installs the hook repository into its own environment (core install only,
real packages from the index), checks the trees with the repository's palette, skips ROS manifests,
fails a commit that adds a broken tree and lets the fixed one through."""
import importlib.util
import sys

import pytest

from conftest import REPO, clean_env, copy_sources, run

NAV2 = REPO / "test" / "data" / "nav2"
GIT = ["git", "-c", "user.name=Treewright Test", "-c", "user.email=test@example.invalid", "-c", "init.defaultBranch=main",
       "-c", "commit.gpgsign=false"]
NAVIGATE = (NAV2 / "navigate_to_pose_w_replanning_and_recovery.xml").read_text()
TYPO = NAVIGATE.replace("<ComputePathToPose ", "<ComputePathToPos ")  # a Nav2 node misspelled
PACKAGE_XML = """<?xml version="1.0"?>
<package format="3"><name>my_robot_bt</name><version>0.1.0</version><description>trees</description>
<maintainer email="a@example.invalid">A</maintainer><license>Apache-2.0</license></package>
"""


def _git(cwd, *args, **kw):
    return run([*GIT, *args], cwd=cwd, **kw)


@pytest.fixture(scope="module")
def repos(tmp_path_factory):
    root = tmp_path_factory.mktemp("precommit")
    hook = copy_sources(root / "treewright")
    _git(hook, "init", "-q", check=True)
    _git(hook, "add", ".", check=True)
    _git(hook, "commit", "-q", "-m", "treewright", check=True)
    rev = _git(hook, "rev-parse", "HEAD", check=True).stdout.strip()

    sample = root / "my_robot_bt"
    (sample / "behavior_trees").mkdir(parents=True)
    (sample / "config").mkdir()
    (sample / "config" / "nav2_tree_nodes.xml").write_bytes((NAV2 / "nav2_tree_nodes.xml").read_bytes())
    (sample / "behavior_trees" / "navigate.xml").write_bytes(
        (NAV2 / "navigate_to_pose_w_replanning_and_recovery.xml").read_bytes())
    (sample / "package.xml").write_text(PACKAGE_XML)  # XML, but no tree: excluded by the hook
    (sample / "README.md").write_text("# my robot's trees\n")
    (sample / ".pre-commit-config.yaml").write_text(
        f"repos:\n  - repo: {hook}\n    rev: {rev}\n    hooks:\n      - id: treewright-check\n"
        "        args: [--palette, config/nav2_tree_nodes.xml]\n")
    _git(sample, "init", "-q", check=True)
    _git(sample, "add", ".", check=True)
    env = clean_env(PRE_COMMIT_HOME=str(root / "pre-commit-home"), HOME=str(root / "home"))
    return {"root": root, "sample": sample, "env": env}


def _pre_commit(repos, *args):
    return run([sys.executable, "-m", "pre_commit", *args], cwd=repos["sample"], env=repos["env"], timeout=900)


def test_hook_checks_the_trees_with_the_palette(repos):
    p = _pre_commit(repos, "run", "--all-files", "--verbose")
    out = p.stdout + p.stderr
    assert p.returncode == 0, out
    assert "treewright check (BehaviorTree.CPP trees)" in out and "Passed" in out
    assert "navigate.xml:27:40: warning BT104" in out  # it ran on the tree, with the Nav2 palette (no BT030)
    assert "package.xml" not in out and "BT010" not in out

    # the hook's environment is the core install: treewright and lxml, no model, no simulator
    (py,) = (repos["root"] / "pre-commit-home").glob("repo*/py_env-*/bin/python")
    probe = "import importlib.util as u, treewright, lxml; print(sorted(m for m in ('torch', 'pybullet', 'numpy', 'transformers') if u.find_spec(m)))"
    assert run([py, "-c", probe], cwd=repos["root"], env=repos["env"], check=True).stdout.strip() == "[]"


def test_a_commit_with_a_broken_tree_is_refused_until_fixed(repos):
    sample = repos["sample"]
    assert _pre_commit(repos, "install").returncode == 0
    _git(sample, "commit", "-q", "-m", "trees", env=repos["env"], check=True)
    assert TYPO != NAVIGATE
    (sample / "behavior_trees" / "patrol.xml").write_text(TYPO)
    _git(sample, "add", "behavior_trees/patrol.xml", check=True)
    p = _git(sample, "commit", "-m", "patrol", env=repos["env"])
    out = p.stdout + p.stderr
    assert p.returncode != 0 and "Failed" in out
    assert ("behavior_trees/patrol.xml:27:16: error BT030: Node not recognized: ComputePathToPos. It is neither a "
            "built-in of BehaviorTree.CPP 4 nor in the palette (81 nodes loaded). Did you mean ComputePathToPose") in out
    assert "navigate.xml" not in out  # only the staged file is checked

    (tw,) = (repos["root"] / "pre-commit-home").glob("repo*/py_env-*/bin/treewright")  # the hook's own install
    p = run([tw, "fix", "--palette", "config/nav2_tree_nodes.xml", "--write", "behavior_trees/patrol.xml"], cwd=sample,
            env=repos["env"])
    assert p.returncode == 0 and "fixed BT030: Rename to ComputePathToPose" in p.stderr
    assert (sample / "behavior_trees" / "patrol.xml").read_text() == NAVIGATE
    _git(sample, "add", "behavior_trees/patrol.xml", check=True)
    p = _git(sample, "commit", "-m", "patrol, fixed", env=repos["env"])
    assert p.returncode == 0, p.stdout + p.stderr
    assert "Passed" in p.stdout + p.stderr
