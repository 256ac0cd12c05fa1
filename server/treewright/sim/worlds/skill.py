"""Leaves backed by the world: an async action starts a Motion and reports RUNNING while the physics
steps; its outcome (SUCCESS/FAILURE and why) comes from what happened in the world."""
from __future__ import annotations

from typing import Callable

from ...bt.status import Status
from ..engine.leaves import Leaf
from .base import PHYS_DT, Motion, World


def _port(ctx, name: str, default=None):
    try:
        v = ctx.get_input(name)
    except Exception:  # executor raises when a port is missing or unconvertible
        return default
    return default if v is None else v


class SkillLeaf(Leaf):
    """Base of every task leaf. Subclasses implement begin() -> Motion | (ok, reason)."""

    #: "action" (may take time) or "condition" (answers within the tick)
    kind = "action"

    def __init__(self, world: World, info, ctx):
        super().__init__(info, ctx)
        self.world = world
        self.motion: Motion | None = None
        self.started_at = 0.0

    # helpers ------------------------------------------------------------------------------
    def port(self, name: str, default=None):
        return _port(self.ctx, name, default)

    def begin(self):
        raise NotImplementedError

    def finished(self, ok: bool, reason: str) -> None:
        """Hook after the outcome is known (world bookkeeping)."""

    # Leaf protocol --------------------------------------------------------------------------
    def _done(self, ok: bool, reason: str):
        S = Status
        self.finished(ok, reason)
        if self.sync:  # a condition ticked over and over: log only when its answer changes
            if getattr(self, "_last", None) == (ok, reason):
                return S.SUCCESS if ok else S.FAILURE
            self._last = (ok, reason)
        self.world.log("leaf", node=self.info.name or self.info.type, type=self.info.type,
                       line=self.info.line, status="SUCCESS" if ok else "FAILURE",
                       reason=reason, started=round(self.started_at, 3))
        return S.SUCCESS if ok else S.FAILURE

    def on_start(self):
        with self.world.acting_as(self.info.path):
            return self._start()

    def _start(self):
        S = Status
        self.started_at = self.world.time
        try:
            r = self.begin()
        except SkillError as e:
            return self._done(False, str(e))
        if isinstance(r, Motion):
            self.motion = self.world.start(r)
            return self._running() if r.status != "RUNNING" else S.RUNNING
        ok, reason = r
        return self._done(bool(ok), reason)

    def on_running(self):
        with self.world.acting_as(self.info.path):
            return self._running()

    def _running(self):
        S = Status
        m = self.motion
        if m is None:
            return self._done(False, "no motion")
        if m.status == "RUNNING":
            return S.RUNNING
        self.motion = None
        return self._done(m.status == "SUCCESS", m.reason)

    def on_halted(self) -> None:
        if self.motion is not None:
            self.world.stop(self.motion)
            self.world.log("leaf", node=self.info.name or self.info.type, type=self.info.type,
                           line=self.info.line, status="HALTED", reason="halted by the tree",
                           started=round(self.started_at, 3))
            self.motion = None
            self.halted()

    def halted(self) -> None:
        """Hook after a halt (e.g. stop the wheels)."""


class SkillError(Exception):
    """A skill refuses to start (bad input or impossible in the world's state): FAILURE with this reason."""


class Wait(Motion):
    """Takes a fixed amount of simulated time, then ends with a precomputed outcome."""

    def __init__(self, name: str, duration: float, ok: bool | Callable[[], tuple[bool, str]] = True, reason: str = ""):
        super().__init__(name)
        self.duration = duration
        self.elapsed = 0.0
        self.outcome = ok
        self.why = reason

    def update(self, world: World) -> None:
        self.elapsed += PHYS_DT
        if self.elapsed >= self.duration:
            if callable(self.outcome):
                ok, why = self.outcome()
            else:
                ok, why = self.outcome, self.why
            self.finish(ok, why)


class Chain(Motion):
    """Runs motions one after the other; fails at the first failure."""

    def __init__(self, name: str, parts: list):
        super().__init__(name)
        self.parts = list(parts)
        self.current: Motion | None = None
        self.last_reason = "done"

    def update(self, world: World) -> None:
        while True:
            if self.current is None:
                if not self.parts:
                    self.finish(True, self.last_reason)
                    return
                nxt = self.parts.pop(0)
                if callable(nxt) and not isinstance(nxt, Motion):
                    res = nxt()  # an instant step: returns None (ok), a Motion, or (ok, reason)
                    if isinstance(res, Motion):
                        self.current = res
                    elif isinstance(res, tuple):
                        if not res[0]:
                            self.finish(False, res[1])
                            return
                        self.last_reason = res[1]
                    continue
                self.current = nxt
            self.current.update(world)
            if self.current.status == "RUNNING":
                return
            if self.current.status == "FAILURE":
                self.finish(False, self.current.reason)
                return
            self.last_reason = self.current.reason
            self.current = None

    def cancel(self, world: World) -> None:
        if self.current is not None:
            self.current.cancel(world)
        super().cancel(world)


def factory(world: World, cls) -> Callable:
    return lambda info, ctx: cls(world, info, ctx)
