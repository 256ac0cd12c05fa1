"""Tasks 1-3: a Husky in a walled yard with seeded obstacles between the task's locations.
Task 3 adds a blocker that makes one location unreachable (from the start, or once the robot comes
near it)."""
from __future__ import annotations

import math

from .base import World
from .nav import DiffDrive, GoTo, GridPlanner, add_walls
from .skill import SkillError, SkillLeaf, factory


def _xy(leaf: SkillLeaf) -> tuple[float, float]:
    vals = []
    for name in ("x", "y"):
        try:
            v = leaf.ctx.get_input(name)
        except Exception as e:  # PortError: missing or not convertible to double
            raise SkillError(f"port {name}: {e}") from None
        try:
            vals.append(float(v))
        except (TypeError, ValueError):
            raise SkillError(f"port {name} must be a number (got {v!r})") from None
    return vals[0], vals[1]


class MoveTo(SkillLeaf):
    goal = None

    def begin(self):
        self.goal = None
        x, y = _xy(self)
        self.goal = (x, y)
        self.world.log("move_start", goal=[x, y])
        return GoTo(self.world.base, self.world.planner, x, y, tol=self.world.tol)

    def finished(self, ok, reason):
        if self.goal is None:  # bad ports: refused before moving
            return
        if ok:
            px, py, _ = self.world.base.pose()
            self.world.log("arrived", goal=list(self.goal), pos=[round(px, 3), round(py, 3)])
        else:
            self.world.log("move_failed", goal=list(self.goal), reason=reason)

    def halted(self):
        self.world.base.stop()


class CheckReachable(SkillLeaf):
    kind = "condition"
    sync = True  # a ConditionNode: evaluated on every tick, never RUNNING

    def begin(self):
        x, y = _xy(self)
        px, py, _ = self.world.base.pose()
        ok = self.world.planner.plan(self.world.obstacles, (px, py), (x, y)) is not None
        return ok, (f"({x:g}, {y:g}) is reachable" if ok else f"({x:g}, {y:g}) is unreachable")


class Continue(SkillLeaf):
    def begin(self):
        self.world.log("skip")
        return True, "skipped"


class NavigationWorld(World):
    kind = "navigation"

    def build(self) -> None:
        prm = self.params
        self.bounds = tuple(prm.get("bounds", (-3, -3, 8, 14)))
        self.tol = float(prm.get("goal_tolerance_m", 0.35))
        self.locations = [tuple(map(float, p)) for p in self.task.get("rule", {}).get("locations", [])]
        self.waypoints = [(f"({x:g}, {y:g})", x, y) for x, y in self.locations]
        sx, sy, syaw = prm.get("start", (-1.0, -1.0, 0.0))
        add_walls(self, self.bounds)
        self._place_obstacles(int(prm.get("obstacles_per_seed", 0)), (sx, sy))
        self.base = DiffDrive(self, sx, sy, syaw + self.rng.uniform(-0.5, 0.5))
        self.planner = GridPlanner(self.bounds)
        self.blocker = None
        self.blocked_index = self.scenario.get("blocked")
        self.trigger_m = float(self.scenario.get("trigger_m", 0.0))
        if self.blocked_index is not None and self.trigger_m <= 0:
            self._block()

    def random_scenario(self) -> dict:
        if "scenarios" not in self.params:
            return {}
        n = len(self.task.get("rule", {}).get("locations", []))
        pick = self.rng.randrange(n + 1)
        return {"blocked": None} if pick == n else {"blocked": pick, "trigger_m": self.rng.choice([0.0, 2.5])}

    def _place_obstacles(self, count: int, start) -> None:
        """Boxes on the straight segments between consecutive locations (the planner must go round)."""
        pts = [start] + self.locations
        placed = 0
        tries = 0
        while placed < count and len(pts) >= 2 and tries < 200:
            tries += 1
            i = self.rng.randrange(len(pts) - 1)
            (ax, ay), (bx, by) = pts[i], pts[i + 1]
            f = self.rng.uniform(0.35, 0.65)
            L = math.hypot(bx - ax, by - ay)
            if L < 2.5:
                continue
            off = self.rng.uniform(-0.3, 0.3)
            nx, ny = -(by - ay) / L, (bx - ax) / L
            cx, cy = ax + (bx - ax) * f + nx * off, ay + (by - ay) * f + ny * off
            hx, hy = self.rng.uniform(0.25, 0.45), self.rng.uniform(0.25, 0.45)
            if any(math.hypot(cx - px, cy - py) < max(hx, hy) + 1.3 for px, py in pts):
                continue
            if any(o.contains(cx, cy, 1.0) for o in self.obstacles if o.kind == "obstacle"):
                continue
            self.add_box(f"obstacle {placed + 1}", cx, cy, hx, hy, 0.4)
            placed += 1

    def _block(self) -> None:
        x, y = self.locations[self.blocked_index]
        self.blocker = self.add_box("blocker", x, y, 0.45, 0.45, 0.5, (0.85, 0.2, 0.15, 1.0), "blocker")
        self.log("blocked", location=[x, y], index=self.blocked_index)

    def on_step(self) -> None:
        if self.blocked_index is not None and self.blocker is None:
            x, y = self.locations[self.blocked_index]
            px, py, _ = self.base.pose()
            if math.hypot(px - x, py - y) <= self.trigger_m:
                self._block()

    def leaves(self):
        return {"MoveTo": factory(self, MoveTo), "CheckReachable": factory(self, CheckReachable),
                "Continue": factory(self, Continue)}

    def base_xy(self):
        return self.base.pose()[:2]

    def final_state(self) -> dict:
        x, y, yaw = self.base.pose()
        return {"robot": {"x": round(x, 3), "y": round(y, 3), "yaw": round(yaw, 3)},
                "blocked_location": list(self.locations[self.blocked_index]) if self.blocker else None}

    def camera_view(self):
        x, y, yaw = self.base.pose()
        import math as _m
        return [x - 3.5 * _m.cos(yaw), y - 3.5 * _m.sin(yaw), 2.5], [x, y, 0.2], 320, 240
