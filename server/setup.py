"""Build step of the treewright package: its data goes inside it.

The repository's top-level schemas/, tasks/ and models/ are the source of truth (the layout every tool and
test of the repository reads). When a wheel is built, the files of DATA are copied from there into
treewright/data/ of the package, where an installed treewright finds them (treewright/__init__.py). An
sdist carries them in the same place, so a wheel built from the sdist has them too. Everything else about
the package (name, dependencies, extras, the `treewright` command) is in pyproject.toml.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.sdist import sdist

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
IN_PACKAGE = Path("treewright") / "data"

#: top-level folder -> the files of it the package carries (glob patterns, relative to the folder)
DATA = {
    "schemas": ["*.json"],  # built-in node tables (validator, completion, XSD writer, grammar) and the task schema
    "tasks": ["README.md", "*/*.json", "*/*.xml", "*/*.md"],  # the nine tasks: text, palette, example, reference
    # model configs, the shipped adapters (the embedded model's own and its mix adapter)
    "models": ["*.json", "embedded-adapter/*.json", "embedded-adapter/*.safetensors",
               "embedded-mix-adapter/*.json", "embedded-mix-adapter/*.safetensors"],
}


def data_files(source_root: Path) -> list[tuple[Path, Path]]:
    """(source file, path inside treewright/data/) for every packaged data file under ``source_root``."""
    out = []
    for folder, patterns in DATA.items():
        base = source_root / folder
        for pattern in patterns:
            for f in sorted(base.glob(pattern)):
                if f.is_file():
                    out.append((f, Path(folder) / f.relative_to(base)))
    return out


def _source_root() -> Path:
    """The repository (a checkout) or the package's own data folder (an unpacked sdist)."""
    if (REPO / "schemas").is_dir() and (REPO / "tasks").is_dir():
        return REPO
    return HERE / IN_PACKAGE


def _copy_data(target: Path) -> None:
    files = data_files(_source_root())
    if not any(rel.parts[0] == "schemas" for _, rel in files):
        raise SystemExit(f"treewright build: no data found (looked for schemas/, tasks/, models/ in {REPO})")
    for src, rel in files:
        dst = target / rel
        if src.resolve() == dst.resolve():
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dst)


class BuildWithData(build_py):
    def run(self):
        super().run()
        if not self.editable_mode:  # an editable install reads the repository's folders directly
            _copy_data(Path(self.build_lib) / IN_PACKAGE)


class SdistWithData(sdist):
    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        _copy_data(Path(base_dir) / IN_PACKAGE)


setup(cmdclass={"build_py": BuildWithData, "sdist": SdistWithData})
