"""A differential-drive base (Clearpath Husky from pybullet_data) driven by wheel velocities, a grid
A* planner over the world's obstacles, and the go-to-goal motion (pure pursuit, turn in place when
the heading is far off, stall detection)."""
from __future__ import annotations

import hashlib
import heapq
import math
import os
import tempfile

import numpy as np
import pybullet as pb
import pybullet_data
from lxml import etree

from ...atomic import open_for_write
from .base import Motion, Obstacle, World, wrap, yaw_of

WHEELS = (2, 3, 4, 5)  # front_left, front_right, rear_left, rear_right
WHEEL_R = 0.165
TRACK = 0.555
#: footprint radius used to inflate obstacles for planning (Husky is 0.99 x 0.67 m)
ROBOT_RADIUS = 0.7


def husky_urdf() -> str:
    """pybullet_data's Husky with small inertials on the links that have none. PyBullet would give each
    of them mass 1 and inertia 1 kg m^2 (and print a warning on stdout, which would corrupt a language
    server's stdio channel); the meshes are referenced by absolute path."""
    src = os.path.join(os.path.realpath(pybullet_data.getDataPath()), "husky", "husky.urdf")
    out_dir = os.path.join(tempfile.gettempdir(), f"treewright-urdf-{os.getuid() if hasattr(os, 'getuid') else 0}")
    # one patched copy per pybullet_data install: the meshes are referenced by absolute path
    out = os.path.join(out_dir, f"husky-{hashlib.sha256(src.encode()).hexdigest()[:12]}.urdf")
    if os.path.isfile(out) and os.path.getmtime(out) >= os.path.getmtime(src):
        return out
    tree = etree.parse(src, etree.XMLParser(resolve_entities=False, no_network=True))
    for mesh in tree.iter("mesh"):
        mesh.set("filename", os.path.join(os.path.dirname(src), mesh.get("filename")))
    for link in tree.getroot().iter("link"):
        if link.find("inertial") is None:
            inertial = etree.SubElement(link, "inertial")
            etree.SubElement(inertial, "mass", value="0.05")
            etree.SubElement(inertial, "inertia", ixx="1e-4", ixy="0", ixz="0", iyy="1e-4", iyz="0", izz="1e-4")
    try:
        os.makedirs(out_dir, exist_ok=True)
        with open_for_write(out) as fh:
            tree.write(fh)
    except OSError:  # no writable temp dir: the original (it prints importer warnings on stdout)
        return src
    return out


class DiffDrive:
    def __init__(self, world: World, x: float, y: float, yaw: float = 0.0):
        self.world = world
        p = world.p
        self.body = p.loadURDF(husky_urdf(), [x, y, 0.15], p.getQuaternionFromEuler([0, 0, yaw]))
        for j in WHEELS:
            p.changeDynamics(self.body, j, lateralFriction=1.2)
        self.cmd = (0.0, 0.0)
        self.set_wheels(0.0, 0.0)

    def pose(self) -> tuple[float, float, float]:
        pos, orn = self.world.p.getBasePositionAndOrientation(self.body)
        return pos[0], pos[1], yaw_of(orn)

    def set_wheels(self, v: float, w: float) -> None:
        """Body velocity command (m/s, rad/s) -> the four wheel velocity motors."""
        self.cmd = (v, w)
        left = (v - w * TRACK / 2) / WHEEL_R
        right = (v + w * TRACK / 2) / WHEEL_R
        self.world.p.setJointMotorControlArray(
            self.body, list(WHEELS), pb.VELOCITY_CONTROL, targetVelocities=[left, right, left, right], forces=[60.0] * 4
        )

    def stop(self) -> None:
        self.set_wheels(0.0, 0.0)


class GridPlanner:
    """8-connected A* on an occupancy grid of the world's box obstacles, inflated by the robot radius."""

    def __init__(self, bounds, res: float = 0.2, inflate: float = ROBOT_RADIUS):
        self.x0, self.y0, self.x1, self.y1 = bounds
        self.res = res
        self.inflate = inflate
        self.nx = int(math.ceil((self.x1 - self.x0) / res))
        self.ny = int(math.ceil((self.y1 - self.y0) / res))
        self._key = None
        self._occ = None
        self._plans: dict = {}

    def occupancy(self, obstacles: list[Obstacle]) -> np.ndarray:
        key = tuple((o.x, o.y, o.hx, o.hy) for o in obstacles)
        if key != self._key:
            xs = self.x0 + (np.arange(self.nx) + 0.5) * self.res
            ys = self.y0 + (np.arange(self.ny) + 0.5) * self.res
            gx, gy = np.meshgrid(xs, ys, indexing="ij")
            occ = np.zeros((self.nx, self.ny), dtype=bool)
            for o in obstacles:
                # distance from the cell centre to the box, compared with the robot radius
                dx = np.maximum(np.abs(gx - o.x) - o.hx, 0.0)
                dy = np.maximum(np.abs(gy - o.y) - o.hy, 0.0)
                occ |= (dx * dx + dy * dy) <= self.inflate * self.inflate
            self._occ, self._key = occ, key
        return self._occ

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (min(max(int((x - self.x0) / self.res), 0), self.nx - 1),
                min(max(int((y - self.y0) / self.res), 0), self.ny - 1))

    def centre(self, c) -> tuple[float, float]:
        return self.x0 + (c[0] + 0.5) * self.res, self.y0 + (c[1] + 0.5) * self.res

    def inside(self, x: float, y: float) -> bool:
        return self.x0 <= x <= self.x1 and self.y0 <= y <= self.y1

    def free(self, obstacles, x: float, y: float) -> bool:
        if not self.inside(x, y):
            return False
        return not self.occupancy(obstacles)[self.cell(x, y)]

    def plan(self, obstacles, start, goal) -> list[tuple[float, float]] | None:
        """Waypoints from start to goal (goal last), or None when the goal cannot be reached."""
        if not self.inside(*goal):
            return None
        occ = self.occupancy(obstacles)
        key = (self.cell(*start), (float(goal[0]), float(goal[1])), self._key)
        if key in self._plans:  # conditions re-check reachability every tick from the same cell
            hit = self._plans[key]
            return None if hit is None else list(hit)
        if len(self._plans) > 512:
            self._plans.clear()
        out = self._plan(occ, start, goal)
        self._plans[key] = None if out is None else tuple(out)
        return out

    def _plan(self, occ, start, goal):
        s, g = self.cell(*start), self.cell(*goal)
        if occ[g]:
            return None
        if occ[s]:  # robot pressed against an obstacle: start from the nearest free cell
            s = self._nearest_free(occ, s)
            if s is None:
                return None
        openq = [(0.0, s)]
        came = {s: None}
        cost = {s: 0.0}
        steps = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
                 (1, 1, 1.4142), (1, -1, 1.4142), (-1, 1, 1.4142), (-1, -1, 1.4142)]
        while openq:
            _, c = heapq.heappop(openq)
            if c == g:
                break
            cx, cy = c
            base = cost[c]
            for dx, dy, w in steps:
                n = (cx + dx, cy + dy)
                if not (0 <= n[0] < self.nx and 0 <= n[1] < self.ny) or occ[n]:
                    continue
                if dx and dy and (occ[cx + dx, cy] or occ[cx, cy + dy]):
                    continue
                nc = base + w
                if nc < cost.get(n, 1e18):
                    cost[n] = nc
                    came[n] = c
                    h = math.hypot(g[0] - n[0], g[1] - n[1])
                    heapq.heappush(openq, (nc + h, n))
        if g not in came:
            return None
        cells = []
        c = g
        while c is not None:
            cells.append(c)
            c = came[c]
        cells.reverse()
        pts = self._shortcut(occ, cells)
        out = [self.centre(c) for c in pts[1:]]
        if not out:
            return [tuple(goal)]
        out[-1] = (float(goal[0]), float(goal[1]))
        return out

    def _nearest_free(self, occ, c):
        best = None
        for r in range(1, 8):
            for dx in range(-r, r + 1):
                for dy in range(-r, r + 1):
                    n = (c[0] + dx, c[1] + dy)
                    if 0 <= n[0] < self.nx and 0 <= n[1] < self.ny and not occ[n]:
                        d = dx * dx + dy * dy
                        if best is None or d < best[0]:
                            best = (d, n)
            if best:
                return best[1]
        return None

    def _visible(self, occ, a, b) -> bool:
        n = max(abs(b[0] - a[0]), abs(b[1] - a[1])) * 2 + 1
        for i in range(n + 1):
            t = i / n
            c = (int(round(a[0] + (b[0] - a[0]) * t)), int(round(a[1] + (b[1] - a[1]) * t)))
            if occ[c]:
                return False
        return True

    def _shortcut(self, occ, cells):
        if len(cells) <= 2:
            return cells
        out = [cells[0]]
        i = 0
        while i < len(cells) - 1:
            j = len(cells) - 1
            while j > i + 1 and not self._visible(occ, cells[i], cells[j]):
                j -= 1
            out.append(cells[j])
            i = j
        return out


class GoTo(Motion):
    """Drive the base to (x, y) [and optionally turn to a heading]. Replans every second over the
    current obstacles: FAILURE when no path exists (unreachable) or when the base stops making
    progress (stalled)."""

    V_MAX = 1.0
    W_MAX = 1.6
    LOOKAHEAD = 0.5

    def __init__(self, base: DiffDrive, planner: GridPlanner, x: float, y: float, tol: float = 0.35,
                 heading: float | None = None, label: str | None = None):
        super().__init__("GoTo")
        self.base, self.planner = base, planner
        self.goal = (float(x), float(y))
        self.tol = tol
        self.heading = heading
        self.label = label or f"({x:g}, {y:g})"
        self.path: list[tuple[float, float]] | None = None
        self.next_plan = 0.0
        self.turning = False
        self.progress_ref: tuple[float, float, float, float] | None = None  # t, x, y, yaw
        self.at_goal = False

    def _plan(self, world: World) -> bool:
        x, y, _ = self.base.pose()
        self.path = None
        if self.heading is not None and math.hypot(self.goal[0] - x, self.goal[1] - y) > 1.0:
            # arrive already facing the heading: go through a point behind the goal first
            pre = (self.goal[0] - 0.8 * math.cos(self.heading), self.goal[1] - 0.8 * math.sin(self.heading))
            if self.planner.free(world.obstacles, *pre):
                first = self.planner.plan(world.obstacles, (x, y), pre)
                if first is not None:
                    self.path = first + [self.goal]
        if self.path is None:
            self.path = self.planner.plan(world.obstacles, (x, y), self.goal)
        self.next_plan = world.time + 1.0
        if self.path is None:
            self.base.stop()
            self.finish(False, f"{self.label} is unreachable: no collision-free path from ({x:.2f}, {y:.2f})")
            return False
        return True

    def update(self, world: World) -> None:
        x, y, yaw = self.base.pose()
        gx, gy = self.goal
        dist = math.hypot(gx - x, gy - y)
        if self.at_goal and dist > 2 * self.tol:
            self.at_goal = False  # drifted while turning: drive back
        if dist <= self.tol or self.at_goal:
            self.at_goal = True
            if self.heading is None:
                self.base.stop()
                self.finish(True, f"reached {self.label}")
                return
            e = wrap(self.heading - yaw)
            if abs(e) < 0.08:
                self.base.stop()
                self.finish(True, f"reached {self.label}")
                return
            # skid steering has a dead band: below ~0.9 rad/s commanded the chassis hardly turns
            self.base.set_wheels(0.0, math.copysign(min(self.W_MAX, max(0.9, 3.0 * abs(e))), e))
            self._check_stall(world, x, y, yaw)
            return
        if self.path is None or world.time >= self.next_plan:
            if not self._plan(world):
                return
        # pure pursuit: first path point farther than the lookahead
        while len(self.path) > 1 and math.hypot(self.path[0][0] - x, self.path[0][1] - y) < self.LOOKAHEAD:
            self.path.pop(0)
        tx, ty = self.path[0]
        e = wrap(math.atan2(ty - y, tx - x) - yaw)
        if abs(e) > (0.35 if self.turning else 0.8):
            self.turning = True
            v, w = 0.0, math.copysign(self.W_MAX * 0.8, e)
        else:
            self.turning = False
            v = min(self.V_MAX, 0.15 + 0.8 * dist) * max(0.0, math.cos(e))
            w = max(-self.W_MAX, min(self.W_MAX, 2.5 * e))
        self.base.set_wheels(v, w)
        self._check_stall(world, x, y, yaw)

    def _check_stall(self, world, x, y, yaw):
        ref = self.progress_ref
        if ref is None or world.time - ref[0] >= 3.0:
            if ref is not None:
                moved = math.hypot(x - ref[1], y - ref[2])
                turned = abs(wrap(yaw - ref[3]))
                if moved < 0.1 and turned < 0.15:
                    self.base.stop()
                    self.finish(False, f"stalled at ({x:.2f}, {y:.2f}) on the way to {self.label}: blocked by an obstacle")
                    return
            self.progress_ref = (world.time, x, y, yaw)

    def cancel(self, world: World) -> None:
        self.base.stop()
        super().cancel(world)


def add_walls(world: World, bounds, height: float = 0.5, t: float = 0.1) -> None:
    x0, y0, x1, y1 = bounds
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    grey = (0.6, 0.6, 0.65, 1.0)
    world.add_box("wall south", cx, y0 - t, (x1 - x0) / 2 + 2 * t, t, height, grey, "wall")
    world.add_box("wall north", cx, y1 + t, (x1 - x0) / 2 + 2 * t, t, height, grey, "wall")
    world.add_box("wall west", x0 - t, cy, t, (y1 - y0) / 2, height, grey, "wall")
    world.add_box("wall east", x1 + t, cy, t, (y1 - y0) / 2, height, grey, "wall")

