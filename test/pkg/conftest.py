"""The package as a user gets it: a wheel built from a copy of the repository, installed into fresh
environments outside it (test_package.py, test_precommit.py)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
#: what building the package reads: the package, its build files and the data folders it carries
SOURCES = ["pyproject.toml", ".pre-commit-hooks.yaml", "server", "schemas", "tasks", "models"]
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "build", "dist", ".pytest_cache")

# the generation engineer's offline tiny model builder (test/gen/tiny.py), reused as is
sys.path.insert(0, str(REPO / "test" / "gen"))

from tiny import build_tiny_model  # noqa: E402


def copy_sources(dest: Path) -> Path:
    """The files a build needs, copied out of the repository (a build writes next to its sources)."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in SOURCES:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=IGNORE)
        else:
            shutil.copy2(src, dest / name)
    return dest


def clean_env(**extra) -> dict:
    """The environment of a user's shell: nothing of this repository's virtualenv or path."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME", "PIP_REQUIRE_VIRTUALENV") and not k.startswith("TREEWRIGHT_")}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if ".venv" not in p)
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    env.setdefault("PIP_CACHE_DIR", str(Path.home() / ".cache" / "pip"))  # the user's download cache, also under another HOME
    env.update(extra)
    return env


def run(cmd, cwd, env=None, timeout=600, check=False) -> subprocess.CompletedProcess:
    p = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env or clean_env(), capture_output=True, text=True,
                       timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(f"{cmd} exited {p.returncode}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


@pytest.fixture(scope="session")
def built(tmp_path_factory) -> dict:
    """The wheel and the sdist, built from a copy of the repository with the test environment's setuptools."""
    root = tmp_path_factory.mktemp("pkg-build")
    src = copy_sources(root / "src")
    dist = root / "dist"
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", dist, src / "server"],
        cwd=root, check=True)
    run([sys.executable, "-c", "import sys; from setuptools import build_meta as b; b.build_sdist(sys.argv[1])", dist],
        cwd=src / "server", check=True)
    (wheel,) = dist.glob("treewright-*.whl")
    (sdist,) = dist.glob("treewright-*.tar.gz")
    return {"wheel": wheel, "sdist": sdist, "src": src, "root": root}


@pytest.fixture(scope="session")
def tiny_model_dir(tmp_path_factory) -> Path:
    return build_tiny_model(tmp_path_factory.mktemp("tiny-pkg") / "tiny-llama")
