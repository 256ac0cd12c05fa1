"""Treewright: tools for BehaviorTree.CPP XML (validate, fix, generate, simulate).

Where the data is (the built-in node tables in schemas/, the tasks in tasks/, the model configs and the
shipped adapter in models/):
- an installed package (a wheel): inside the package, in treewright/data/, copied there from the
  repository's top-level folders when the wheel is built (server/setup.py);
- a development checkout: the repository's own schemas/, tasks/ and models/ (the source of truth);
- TREEWRIGHT_ROOT, when set, names another folder holding schemas/, tasks/ and models/.
"""
import os as _os
from pathlib import Path

__version__ = "0.1.0"

_PACKAGE = Path(__file__).resolve().parent
#: the data folder a built package carries (absent in a development checkout)
PACKAGE_DATA = _PACKAGE / "data"


def _root() -> Path:
    if _os.environ.get("TREEWRIGHT_ROOT"):
        return Path(_os.environ["TREEWRIGHT_ROOT"])
    if (PACKAGE_DATA / "schemas").is_dir():
        return PACKAGE_DATA
    return _PACKAGE.parents[1]  # server/treewright -> the repository


#: the folder holding schemas/, tasks/ and models/ (the repository root in a development checkout)
ROOT = _root()
SCHEMAS = ROOT / "schemas"
TASKS = ROOT / "tasks"
MODELS = ROOT / "models"
