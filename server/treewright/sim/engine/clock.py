"""Simulated time: Timeout, Delay and Sleep never look at wall time."""
from __future__ import annotations

import heapq
from typing import Callable

#: two simulated times this close are the same time (a deadline reached up to rounding is reached)
TIME_EPS = 1e-9


class Clock:
    """Simulated time in seconds, with timers (BT.CPP's TimerQueue on simulated time).

    ``call_at(t, fn)`` runs ``fn()`` when ``advance`` passes ``t`` (with ``now`` set to
    ``t`` while it runs), in time order; ``cancel(handle)`` drops a timer."""

    def __init__(self, now: float = 0.0):
        self.now = float(now)
        self._timers: list[tuple[float, int, Callable[[], None]]] = []
        self._cancelled: set[int] = set()
        self._next = 0

    def call_at(self, t: float, fn: Callable[[], None]) -> int:
        self._next += 1
        heapq.heappush(self._timers, (float(t), self._next, fn))
        return self._next

    def cancel(self, handle: int | None) -> None:
        if handle is not None:
            self._cancelled.add(handle)

    def advance(self, dt: float) -> None:
        if dt < 0:
            raise ValueError("time cannot go backwards")
        target = self.now + dt
        timers = self._timers
        while timers and timers[0][0] <= target + TIME_EPS:
            t, handle, fn = heapq.heappop(timers)
            if handle in self._cancelled:
                self._cancelled.discard(handle)
                continue
            self.now = max(self.now, min(t, target))
            fn()
        self.now = target

    def __repr__(self):
        return f"Clock({self.now})"
