"""Task 5: a Husky explores a walled room with seeded obstacles. A ring of range rays (PyBullet ray
tests, like a 2D lidar) maps the cells it sees; the exploration is complete when enough of the
free area has been seen."""
from __future__ import annotations

import math

import numpy as np

from .base import World
from .nav import DiffDrive, GoTo, GridPlanner, add_walls
from .skill import SkillError, SkillLeaf, factory


class GenerateNextDestination(SkillLeaf):
    def begin(self):
        w = self.world
        d = w.best_frontier()
        if d is None:
            w.destination = None
            return False, f"no reachable frontier left ({w.coverage():.0%} mapped)"
        w.destination = d
        w.log("destination", at=[round(d[0], 2), round(d[1], 2)])
        return True, f"next destination ({d[0]:.2f}, {d[1]:.2f})"


class MoveToDestination(SkillLeaf):
    def begin(self):
        w = self.world
        if w.destination is None:
            raise SkillError("no destination: call GenerateNextDestination first")
        x, y = w.destination
        return GoTo(w.base, w.planner, x, y, tol=0.35, label=f"destination ({x:.2f}, {y:.2f})")

    def finished(self, ok, reason):
        if ok:
            self.world.log("arrived_destination", at=list(self.world.destination))
        self.world.destination = None

    def halted(self):
        self.world.base.stop()


class CheckForExplorationComplete(SkillLeaf):
    kind = "condition"
    sync = True  # a ConditionNode: evaluated on every tick, never RUNNING

    def begin(self):
        w = self.world
        c = w.coverage()
        ok = c >= w.complete_fraction
        return ok, f"{c:.0%} of the free area mapped" + (" (complete)" if ok else "")


class ExplorationWorld(World):
    kind = "exploration"

    def build(self):
        prm = self.params
        self.room = tuple(prm.get("room", (0, 0, 8, 8)))
        self.cell = float(prm.get("cell_m", 0.5))
        self.range = float(prm.get("sensor_range_m", 2.5))
        self.complete_fraction = float(prm.get("complete_fraction", 0.9))
        x0, y0, x1, y1 = self.room
        add_walls(self, self.room)
        sx, sy, syaw = prm.get("start", (1.0, 1.0, 0.0))
        placed, tries = 0, 0
        while placed < int(prm.get("obstacles_per_seed", 3)) and tries < 200:
            tries += 1
            hx, hy = self.rng.uniform(0.3, 0.8), self.rng.uniform(0.3, 0.8)
            cx, cy = self.rng.uniform(x0 + 1.8, x1 - 1.8), self.rng.uniform(y0 + 1.8, y1 - 1.8)
            if math.hypot(cx - sx, cy - sy) < 2.0 or any(o.contains(cx, cy, max(hx, hy) + 1.6)
                                                       for o in self.obstacles if o.kind == "obstacle"):
                continue
            self.add_box(f"obstacle {placed + 1}", cx, cy, hx, hy, 0.4)
            placed += 1
        self.base = DiffDrive(self, sx, sy, syaw + self.rng.uniform(-0.5, 0.5))
        self.planner = GridPlanner(self.room)
        self.nx = int(round((x1 - x0) / self.cell))
        self.ny = int(round((y1 - y0) / self.cell))
        cx = x0 + (np.arange(self.nx) + 0.5) * self.cell
        cy = y0 + (np.arange(self.ny) + 0.5) * self.cell
        self.centres = [(float(a), float(b)) for a in cx for b in cy]
        self.free = np.ones((self.nx, self.ny), dtype=bool)
        for i, a in enumerate(cx):
            for j, b in enumerate(cy):
                if any(o.contains(a, b) for o in self.obstacles if o.kind == "obstacle"):
                    self.free[i, j] = False
        self.seen = np.zeros_like(self.free)
        self.destination = None
        self.next_scan = 0.0
        self.n_rays = 48
        self.scan()

    def scan(self) -> None:
        x, y, yaw = self.base.pose()
        z = 0.3
        starts, ends = [], []
        for k in range(self.n_rays):
            a = yaw + 2 * math.pi * k / self.n_rays
            starts.append([x + 0.55 * math.cos(a), y + 0.55 * math.sin(a), z])
            ends.append([x + self.range * math.cos(a), y + self.range * math.sin(a), z])
        hits = self.p.rayTestBatch(starts, ends)
        x0, y0, _, _ = self.room
        self.mark(x, y)
        for (s, e, h) in zip(starts, ends, hits):
            frac = h[2] if h[0] >= 0 else 1.0
            length = 0.55 + (self.range - 0.55) * frac
            a = math.atan2(e[1] - y, e[0] - x)
            d = 0.0
            while d <= length + 0.2:
                self.mark(x + d * math.cos(a), y + d * math.sin(a))
                d += self.cell / 2

    def mark(self, px, py):
        x0, y0, _, _ = self.room
        i, j = int((px - x0) / self.cell), int((py - y0) / self.cell)
        if 0 <= i < self.nx and 0 <= j < self.ny:
            self.seen[i, j] = True

    def on_step(self):
        if self.time >= self.next_scan:
            self.scan()
            self.next_scan = self.time + 0.5

    def coverage(self) -> float:
        return float((self.seen & self.free).sum() / max(1, self.free.sum()))

    def best_frontier(self):
        """The reachable cell that sees the most unmapped free cells per metre of travel."""
        unseen = np.argwhere(self.free & ~self.seen)
        if len(unseen) == 0:
            return None
        x0, y0, _, _ = self.room
        pts = np.column_stack([x0 + (unseen[:, 0] + 0.5) * self.cell, y0 + (unseen[:, 1] + 0.5) * self.cell])
        rx, ry, _ = self.base.pose()
        scored = []
        for (cx, cy) in self.centres:
            if not self.planner.free(self.obstacles, cx, cy):
                continue
            gain = int((np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) <= self.range * 0.7).sum())
            if gain:
                scored.append((gain / (1.0 + math.hypot(cx - rx, cy - ry)), cx, cy))
        scored.sort(reverse=True)
        for _, x, y in scored[:10]:  # the best few that the planner can reach
            if self.planner.plan(self.obstacles, (rx, ry), (x, y)) is not None:
                return (x, y)
        return None

    def leaves(self):
        return {"GenerateNextDestination": factory(self, GenerateNextDestination),
                "MoveToDestination": factory(self, MoveToDestination),
                "CheckForExplorationComplete": factory(self, CheckForExplorationComplete)}

    def base_xy(self):
        return self.base.pose()[:2]

    def final_state(self):
        x, y, yaw = self.base.pose()
        return {"robot": {"x": round(x, 3), "y": round(y, 3), "yaw": round(yaw, 3)},
                "coverage": round(self.coverage(), 3), "destinations": len(self.events_of("destination")),
                "unmapped_cells": int((self.free & ~self.seen).sum())}

    def camera_view(self):
        x0, y0, x1, y1 = self.room
        return [(x0 + x1) / 2, y0 - 4, 9], [(x0 + x1) / 2, (y0 + y1) / 2, 0], 320, 240
