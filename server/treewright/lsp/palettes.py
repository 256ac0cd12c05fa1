"""The palette each document sees: the setting treewright.palettes, expanded per workspace folder, and the
palette of the document's task (its treewright-task comment), resolved by ``bt.palette.resolve`` once per set
of file versions. Read and filled from the event loop, check threads and feature threads."""
from __future__ import annotations

import asyncio
import os
import stat
import threading

from pygls.uris import to_fs_path

from .. import ide
from ..bt.palette import Palette
from ..bt.palette import resolve as resolve_palette
from ..taskdir import task_palette
from .settings import MAX_PALETTE_BYTES, btcpp_version, expand_palette_globs


class Palettes:
    def __init__(self, server):
        self.server = server
        self._lock = threading.Lock()  # the two caches below
        self._palettes: dict[tuple, tuple[Palette, list[str]]] = {}
        #: workspace folder -> (palette files, notes): treewright.palettes expanded once per settings change or
        #: file event, never per check
        self._palette_sets: dict[str, tuple[list[str], list[str]]] = {}
        self._palette_gen = 0  # bumped when the settings change: an expansion of older settings is not kept

    def folder_for(self, uri: str) -> str | None:
        ws = self.server.workspace
        path = to_fs_path(uri) or ""
        best = None
        for f in ws.folders.values():
            fp = to_fs_path(f.uri) or ""
            if fp and (path == fp or path.startswith(fp.rstrip(os.sep) + os.sep)) and (best is None or len(fp) > len(best)):
                best = fp
        if best is None and ws.root_path:
            best = ws.root_path
        return best

    def _palette_base(self, uri: str) -> str:
        return self.folder_for(uri) or (os.path.dirname(to_fs_path(uri) or "") or os.getcwd())

    def _expand(self, base: str) -> tuple[list[str], list[str]]:
        return expand_palette_globs(list(self.server.settings.get("palettes") or []), base)

    def palette_set(self, uri: str) -> tuple[list[str], list[str]]:
        """(files, notes) of treewright.palettes for uri's workspace folder: expanded when the settings or the
        files change (refresh), here only for a folder not seen before."""
        base = self._palette_base(uri)
        with self._lock:
            hit = self._palette_sets.get(base)
            gen = self._palette_gen
        if hit is None:
            hit = self._expand(base)
            with self._lock:
                if gen == self._palette_gen:
                    self._palette_sets.setdefault(base, hit)
        return hit

    def files(self, uri: str) -> list[str]:
        return list(self.palette_set(uri)[0])

    def paths(self) -> set[str]:
        """The real paths of every palette file of every folder's treewright.palettes."""
        with self._lock:
            return {os.path.realpath(f) for files, _ in self._palette_sets.values() for f in files}

    def forget(self) -> None:
        """The settings changed: expand and resolve everything again."""
        with self._lock:
            self._palette_sets.clear()
            self._palettes.clear()
            self._palette_gen += 1

    async def refresh(self) -> bool:
        """Expand treewright.palettes again for every workspace folder (in a thread, bounded in time and count);
        True when some folder's files changed."""
        ws = self.server.workspace
        bases = {to_fs_path(f.uri) for f in ws.folders.values()} - {None, ""}
        if ws.root_path:
            bases.add(ws.root_path)
        with self._lock:
            bases |= set(self._palette_sets)
            old = dict(self._palette_sets)
            gen = self._palette_gen
        new = {}
        for base in sorted(bases):  # the default executor: not behind editor features or checks
            new[base] = await asyncio.get_running_loop().run_in_executor(None, self._expand, base)
        with self._lock:
            if gen != self._palette_gen:
                return False  # the settings changed meanwhile: their own refresh counts
            self._palette_sets = new
        return any(old.get(b, ([], []))[0] != v[0] for b, v in new.items())

    def palette_for(self, uri: str, text: str) -> Palette:
        """The palette a document sees (treewright.palettes, its task's palette); see palette_and_notes."""
        return self.palette_and_notes(uri, text)[0]

    def palette_and_notes(self, uri: str, text: str) -> tuple[Palette, list[str]]:
        """(the palette a document sees: treewright.palettes and its task's palette; its problems, one note
        each), made once per set of file versions (bt.palette.resolve). Never raises: a file that cannot be
        used is one of the notes."""
        files, notes = self.palette_set(uri)
        files = list(files)
        task = ide.task_comment(text)
        if task:
            try:
                tp = task_palette(task)
                if tp.is_file():
                    files.append(str(tp))
            except Exception:  # an unknown task is the task comment's business, not the palette's
                pass
        key, total, skipped = [], 0, []
        for f in files:
            try:
                st = os.stat(f)
                size = st.st_size if stat.S_ISREG(st.st_mode) else 0
                if total + size > MAX_PALETTE_BYTES:
                    skipped.append(f)
                    continue
                total += size
                key.append((f, st.st_mtime_ns, st.st_size, st.st_ino))
            except OSError:
                key.append((f, None))
        key.append(tuple(notes))
        version = btcpp_version(self.server.settings)
        key.append(version)
        key = tuple(key)
        with self._lock:
            hit = self._palettes.get(key)
        if hit is not None:
            return hit
        errors = list(notes)
        if skipped:
            errors.append(f"Palette files over {MAX_PALETTE_BYTES // 2 ** 20} MB in all: {len(skipped)} not loaded "
                          f"({', '.join(os.path.basename(s) for s in skipped[:3])}{', ...' if len(skipped) > 3 else ''}).")
        pal, warnings = resolve_palette([item[0] for item in key[:-2]], "4", version, strict=False)
        errors.extend(w[:1].upper() + w[1:] for w in warnings)  # "Palette not loaded: ...", "Palette FILE: ..."
        with self._lock:
            if len(self._palettes) > 32:
                self._palettes.clear()
            self._palettes[key] = (pal, errors)
        return pal, errors
