"""A PEP 517 build backend for the repository root: builds the package in server/.

pre-commit installs a hook repository with `pip install .` at the repository's root; the root
pyproject.toml names this backend, which runs setuptools in server/ (server/pyproject.toml and
server/setup.py: the one description of the package). `pip install ./server` builds the same package.
"""
from __future__ import annotations

import os
from pathlib import Path

from setuptools import build_meta as _setuptools

SERVER = Path(__file__).resolve().parents[1]


def _in_server(hook):
    def run(*args, **kwargs):
        args = [os.path.abspath(a) if i == 0 and isinstance(a, str) else a for i, a in enumerate(args)]
        here = os.getcwd()
        os.chdir(SERVER)
        try:
            return hook(*args, **kwargs)
        finally:
            os.chdir(here)

    run.__name__ = hook.__name__
    return run


get_requires_for_build_wheel = _in_server(_setuptools.get_requires_for_build_wheel)
get_requires_for_build_sdist = _in_server(_setuptools.get_requires_for_build_sdist)
prepare_metadata_for_build_wheel = _in_server(_setuptools.prepare_metadata_for_build_wheel)
build_wheel = _in_server(_setuptools.build_wheel)
build_sdist = _in_server(_setuptools.build_sdist)
