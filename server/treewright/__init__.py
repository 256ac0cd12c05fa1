"""Treewright: tools for BehaviorTree.CPP XML (validate, fix, generate, simulate)."""
from pathlib import Path

__version__ = "0.1.0"

#: Repository root (holds schemas/, tasks/, models/). Overridable for installed copies.
import os as _os

ROOT = Path(_os.environ.get("TREEWRIGHT_ROOT", Path(__file__).resolve().parents[2]))
SCHEMAS = ROOT / "schemas"
TASKS = ROOT / "tasks"
MODELS = ROOT / "models"
