"""The static analyzer's fixes: apply one, or fix-all until nothing (safe) is left."""
from .fixall import PROFILES, FixResult, apply_fix, fix_all

__all__ = ["fix_all", "apply_fix", "FixResult", "PROFILES"]
