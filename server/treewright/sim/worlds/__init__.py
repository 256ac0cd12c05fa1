"""PyBullet worlds of the Treewright tasks (base first: it silences pybullet's import banner)."""
from . import base  # noqa: F401
