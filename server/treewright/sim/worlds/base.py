"""The common part of every task world: a headless PyBullet client, the simulated clock, motion
controllers stepped with the physics, an event log the success rules read, and report material
(path samples, obstacles for the top-down plot, a camera snapshot)."""
from __future__ import annotations

import contextlib
import math
import os
import random
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from ...atomic import open_for_write

#: physics step (s). 60 Hz keeps Husky and Panda stable and is ~4x cheaper than PyBullet's 240 Hz default.
PHYS_DT = 1.0 / 60.0


@contextlib.contextmanager
def quiet_c_output():
    """Silence PyBullet's C-level warnings (URDF importer chatter) on fds 1 and 2."""
    try:
        saved = [os.dup(1), os.dup(2)]
    except OSError:  # no real fds (embedded use)
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in saved + [devnull]:
            os.close(fd)


with quiet_c_output():  # pybullet prints its build time on import
    import pybullet as pb
    import pybullet_data


class Client:
    """One PyBullet physics server: every pybullet function bound to this client's id (like
    pybullet_utils.bullet_client.BulletClient, which prints "argv[0]=" on stdout when it connects)."""

    def __init__(self):
        self.id = pb.connect(pb.DIRECT)
        if self.id < 0:
            raise RuntimeError("cannot start a PyBullet physics server")

    def __getattr__(self, name):
        fn = getattr(pb, name)
        if callable(fn):
            cid = self.id

            def bound(*args, **kw):
                kw.setdefault("physicsClientId", cid)
                return fn(*args, **kw)

            self.__dict__[name] = bound  # looked up once per name
            return bound
        return fn

    def disconnect(self):
        pb.disconnect(physicsClientId=self.id)


class Motion:
    """A controller that runs every physics step until it finishes with SUCCESS or FAILURE."""

    #: the executor path of the leaf that started it (World.start): events it logs carry it as "by"
    by: str | None = None

    def __init__(self, name: str):
        self.name = name
        self.status = "RUNNING"  # RUNNING | SUCCESS | FAILURE
        self.reason = ""

    def update(self, world: "World") -> None:  # called before each physics step
        raise NotImplementedError

    def finish(self, ok: bool, reason: str = "") -> None:
        if self.status == "RUNNING":
            self.status = "SUCCESS" if ok else "FAILURE"
            self.reason = reason

    def cancel(self, world: "World") -> None:  # halted by the tree
        self.status = "FAILURE"
        self.reason = "halted"


@dataclass
class Obstacle:
    name: str
    x: float
    y: float
    hx: float
    hy: float
    body: int | None = None
    kind: str = "obstacle"  # obstacle | wall | station | blocker

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        return abs(x - self.x) <= self.hx + margin and abs(y - self.y) <= self.hy + margin


@dataclass
class Event:
    t: float
    kind: str
    data: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"t": round(self.t, 3), "kind": self.kind, **self.data}


class World:
    """One seeded simulation. Subclasses build the scene and provide leaves for their task's palette."""

    kind = "base"
    #: legend of the plotted path (the base's, or the gripper's for fixed arms)
    path_label = "robot path"

    def __init__(self, task: dict, seed: int):
        self.task = task
        self.params: dict = task.get("world", {})
        self.seed = int(seed)
        self.rng = random.Random(f"{task.get('id')}:{seed}")
        scen = (self.params.get("scenarios") or {}).get(str(seed))
        self.scenario: dict = scen if scen is not None else self.random_scenario()
        self.time = 0.0
        self.events: list[Event] = []
        #: the executor path of the leaf being ticked (SkillLeaf sets it): events logged meanwhile carry it as
        #: "by", so a rule can say which node did what (the order hints of rules.Verdict)
        self.acting: str | None = None
        self.motions: list[Motion] = []
        self.obstacles: list[Obstacle] = []
        self.waypoints: list[tuple[str, float, float]] = []
        self.path: list[tuple[float, float, float]] = []  # (t, x, y) of the base, for the plot
        self._next_path_sample = 0.0
        self.physics_steps = 0
        # nothing here prints on stdout (the Husky URDF is patched, see nav.husky_urdf), so a language
        # server's stdio channel stays clean without redirecting file descriptors
        self.p = Client()
        self.p.setAdditionalSearchPath(pybullet_data.getDataPath())
        self.p.resetSimulation()
        self.p.setGravity(0, 0, -9.81)
        self.p.setTimeStep(PHYS_DT)
        self.p.setPhysicsEngineParameter(numSolverIterations=20)
        self.plane = self.p.loadURDF("plane.urdf")
        self.build()

    # ---- to override -------------------------------------------------------------------------
    def random_scenario(self) -> dict:
        """Chance for a seed outside task.json's fixed scenarios."""
        return {}

    def build(self) -> None:
        """Load bodies."""

    def leaves(self) -> dict[str, Callable]:
        """Factories (info, ctx) -> leaf for the task palette's node names."""
        return {}

    def on_step(self) -> None:
        """World logic after each physics step (processes, triggers)."""

    def base_xy(self) -> tuple[float, float] | None:
        """The robot's position for the path plot (None: no mobile base)."""
        return None

    def final_state(self) -> dict:
        return {}

    def camera_view(self) -> tuple[list, list, int, int]:
        """(eye, target, width, height) of the report's snapshot camera."""
        return [0, -3, 3], [0, 0, 0], 320, 240

    # ---- machinery ---------------------------------------------------------------------------
    def log(self, kind: str, **data: Any) -> Event:
        if self.acting is not None and "by" not in data:
            data["by"] = self.acting
        ev = Event(self.time, kind, data)
        self.events.append(ev)
        return ev

    @contextlib.contextmanager
    def acting_as(self, path: str | None):
        """Events logged inside carry ``path`` as "by" (the leaf, or the motion a leaf started)."""
        self.acting = path
        try:
            yield
        finally:
            self.acting = None

    def events_of(self, kind: str) -> list[Event]:
        return [e for e in self.events if e.kind == kind]

    def start(self, motion: Motion) -> Motion:
        if self.acting is not None:
            motion.by = self.acting
        self.motions.append(motion)
        return motion

    def stop(self, motion: Motion | None) -> None:
        if motion is not None and motion in self.motions:
            motion.cancel(self)
            self.motions.remove(motion)

    def step(self, dt: float) -> None:
        """Advance physics by dt seconds of simulated time."""
        n = max(1, int(round(dt / PHYS_DT)))
        for _ in range(n):
            for m in list(self.motions):
                if m.status == "RUNNING":
                    with self.acting_as(m.by):
                        m.update(self)
            self.motions = [m for m in self.motions if m.status == "RUNNING"]
            self.p.stepSimulation()
            self.physics_steps += 1
            self.time += PHYS_DT
            self.on_step()
            if self.time >= self._next_path_sample:
                xy = self.base_xy()
                if xy is not None:
                    self.path.append((round(self.time, 3), round(xy[0], 3), round(xy[1], 3)))
                self._next_path_sample = self.time + 0.2

    def run_motion(self, motion: Motion, max_time: float = 30.0) -> Motion:
        """Run one motion to its end (for scripted setup and for tests of skills)."""
        self.start(motion)
        end = self.time + max_time
        while motion.status == "RUNNING" and self.time < end:
            self.step(PHYS_DT)
        if motion.status == "RUNNING":
            self.stop(motion)
            motion.reason = "timed out"
        return motion

    def add_box(self, name: str, x: float, y: float, hx: float, hy: float, hz: float,
                rgba=(0.55, 0.45, 0.35, 1.0), kind: str = "obstacle", z0: float = 0.0) -> Obstacle:
        col = self.p.createCollisionShape(pb.GEOM_BOX, halfExtents=[hx, hy, hz])
        vis = self.p.createVisualShape(pb.GEOM_BOX, halfExtents=[hx, hy, hz], rgbaColor=list(rgba))
        body = self.p.createMultiBody(0, col, vis, [x, y, z0 + hz])
        ob = Obstacle(name, x, y, hx, hy, body, kind)
        self.obstacles.append(ob)
        return ob

    def render(self, eye, target, width: int, height: int, up=(0, 0, 1), fov: float = 60.0,
               near: float = 0.02, far: float = 30.0):
        """TinyRenderer image: (rgb HxWx3 uint8, depth HxW metres, segmentation HxW body ids)."""
        view = self.p.computeViewMatrix(list(eye), list(target), list(up))
        proj = self.p.computeProjectionMatrixFOV(fov, width / height, near, far)
        _, _, rgba, depth, seg = self.p.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER)
        rgba = np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))
        depth = np.reshape(np.asarray(depth, dtype=np.float32), (height, width))
        depth_m = far * near / (far - (far - near) * depth)
        seg = np.reshape(np.asarray(seg, dtype=np.int64), (height, width))
        body = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        return rgba[:, :, :3], depth_m, body

    def snapshot(self, path) -> None:
        from PIL import Image

        eye, target, w, h = self.camera_view()
        rgb, _, _ = self.render(eye, target, w, h)
        with open_for_write(path) as fh:
            Image.fromarray(rgb).save(fh, format="PNG")

    def close(self) -> None:
        try:
            self.p.disconnect()
        except Exception:  # already gone
            pass


def yaw_of(quat) -> float:
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
