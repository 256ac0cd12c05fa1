"""Tasks 6-8: a fixed Panda arm. Task 6 scans the workspace with its wrist camera for a target and
approaches it; task 7 observes an item from up to five viewpoints until a grasp can be estimated,
then picks it and drops it in a tray; task 8 presses the buttons of a processing machine and
watches the material change colour through a camera."""
from __future__ import annotations

import math

import numpy as np

from .arm import REST, Arm, Fingers, MoveArm
from .base import Obstacle, World
from .skill import Chain, SkillError, SkillLeaf, Wait, factory

TARGET_RGBA = (0.9, 0.1, 0.1, 1.0)


def unproject(mask: np.ndarray, depth: np.ndarray, cam) -> np.ndarray | None:
    """World position of the centroid of a segmentation mask, from the depth image."""
    eye, axis, up, fov = cam
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return None
    h, w = mask.shape
    u, v = xs.mean(), ys.mean()
    d = float(np.median(depth[ys, xs]))
    t = math.tan(math.radians(fov) / 2)
    nx = (2 * u + 1) / w - 1
    ny = 1 - (2 * v + 1) / h
    fwd = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    right = np.cross(fwd, np.asarray(up, dtype=float))
    right /= np.linalg.norm(right)
    cup = np.cross(right, fwd)
    return np.asarray(eye) + fwd * d + right * (nx * t * (w / h) * d) + cup * (ny * t * d)


class ArmWorld(World):
    path_label = "gripper path"

    def build_arm(self):
        self.arm = Arm(self, (0, 0, 0))

    def base_xy(self):
        p = self.arm.ee()[0]
        return float(p[0]), float(p[1])

    def arm_at_rest(self) -> bool:
        return self.arm.at_rest()

    def camera_view(self):
        return [1.3, -0.9, 0.9], [0.3, 0.0, 0.1], 320, 240

    def body_box(self, name, body, kind) -> Obstacle:
        (x0, y0, _), (x1, y1, _) = self.p.getAABB(body)
        ob = Obstacle(name, (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2, body, kind)
        self.obstacles.append(ob)
        return ob


# ------------------------------------------------------------------------------------------------
# task 6

class MoveToNewConfiguration(SkillLeaf):
    def begin(self):
        w = self.world
        k = w.next_config % len(w.configs)
        w.next_config += 1
        w.log("configuration", index=k)
        return MoveArm(w.arm, w.configs[k], label=f"scanning configuration {k + 1}")


class CheckForTarget(SkillLeaf):
    kind = "condition"
    sync = True  # a ConditionNode: evaluated on every tick, never RUNNING

    def begin(self):
        w = self.world
        if w.view_cache is not None and w.view_cache[0] == w.physics_steps:
            return w.view_cache[1]  # ticked again before the world moved: the same image, the same answer
        (rgb, depth, seg), cam = w.arm.wrist_image(64, 64, fov=w.fov)
        mask = seg == w.target
        n = int(mask.sum())
        if n < 6:
            out = (False, f"target not in view ({n} pixels)")
        else:
            est = unproject(mask, depth, cam)
            w.estimate = est
            w.log("target_seen", pixels=n, estimate=[round(float(v), 3) for v in est])
            out = (True, f"target seen ({n} pixels) at ({est[0]:.2f}, {est[1]:.2f})")
        w.view_cache = (w.physics_steps, out)
        return out


class ApproachTarget(SkillLeaf):
    def begin(self):
        w = self.world
        if w.estimate is None:
            raise SkillError("the target has not been detected: nothing to approach")
        goal = np.array(w.estimate) + np.array([0.0, 0.0, 0.08])
        w.log("approach", goal=[round(float(v), 3) for v in goal])
        return MoveArm(w.arm, goal, label="the target")


class ArmSearchWorld(ArmWorld):
    kind = "arm_search"

    def random_scenario(self) -> dict:
        return {"target_view": self.rng.randrange(int(self.params.get("n_configurations", 6)))}

    def build(self):
        self.build_arm()
        n = int(self.params.get("n_configurations", 6))
        self.fov = 40.0
        self.radius, self.height = 0.5, 0.55
        angles = [math.radians(-90 + 180 * i / (n - 1)) for i in range(n)] if n > 1 else [0.0]
        self.configs = [(self.radius * math.cos(a), self.radius * math.sin(a), self.height) for a in angles]
        k = int(self.scenario.get("target_view", 0)) % n
        a = angles[k] + self.rng.uniform(-0.08, 0.08)
        r = self.radius + self.rng.uniform(-0.04, 0.04)
        self.target_xy = (r * math.cos(a), r * math.sin(a))
        self.target = self.p.loadURDF("cube_small.urdf", [*self.target_xy, 0.025])
        self.p.changeVisualShape(self.target, -1, rgbaColor=list(TARGET_RGBA))
        # a distractor the camera must not mistake for the target
        b = angles[(k + n // 2) % n] + 0.25
        self.distractor = self.p.loadURDF("cube_small.urdf", [0.45 * math.cos(b), 0.45 * math.sin(b), 0.025])
        self.p.changeVisualShape(self.distractor, -1, rgbaColor=[0.1, 0.3, 0.9, 1])
        self.body_box("target", self.target, "object")
        self.body_box("distractor", self.distractor, "obstacle")
        self.waypoints = [(f"view {i + 1}", c[0], c[1]) for i, c in enumerate(self.configs)]
        self.next_config = 0
        self.estimate = None
        self.view_cache = None

    def leaves(self):
        return {"MoveToNewConfiguration": factory(self, MoveToNewConfiguration),
                "CheckForTarget": factory(self, CheckForTarget), "ApproachTarget": factory(self, ApproachTarget)}

    def target_pos(self) -> np.ndarray:
        return np.array(self.p.getBasePositionAndOrientation(self.target)[0])

    def approach_error(self) -> tuple[float, float]:
        ee = self.arm.ee()[0]
        t = self.target_pos()
        return float(np.hypot(ee[0] - t[0], ee[1] - t[1])), float(ee[2] - t[2])

    def final_state(self):
        ee = self.arm.ee()[0]
        t = self.target_pos()
        d, h = self.approach_error()
        return {"target": [round(float(v), 3) for v in t], "gripper": [round(float(v), 3) for v in ee],
                "horizontal_error_m": round(d, 3), "height_above_m": round(h, 3),
                "configurations_tried": len(self.events_of("configuration")),
                "estimate": None if self.estimate is None else [round(float(v), 3) for v in self.estimate]}


# ------------------------------------------------------------------------------------------------
# task 7

class PerformObservation(SkillLeaf):
    def begin(self):
        w = self.world
        k = w.n_obs % len(w.viewpoints)
        w.n_obs += 1
        vp = w.viewpoints[k]

        def look():
            (rgb, depth, seg), cam = w.arm.wrist_image(64, 64, fov=50.0)
            mask = seg == w.item
            w.last_obs = {"index": w.n_obs, "pixels": int(mask.sum()), "estimate": unproject(mask, depth, cam)}
            w.log("observation", index=w.n_obs, viewpoint=k + 1, pixels=int(mask.sum()))
            return None

        return Chain("observe", [MoveArm(w.arm, vp, label=f"viewpoint {k + 1}"), look,
                                 Wait("expose", 0.2, True, f"observation {w.n_obs} taken")])


class EstimateGrasp(SkillLeaf):
    def begin(self):
        w = self.world
        obs = w.last_obs
        if obs is None:
            raise SkillError("no observation to estimate a grasp from")

        def outcome():
            if obs["pixels"] < 10 or obs["estimate"] is None:
                return False, f"the item is not visible in observation {obs['index']}"
            if w.grasp_at is None or obs["index"] < w.grasp_at:
                return False, f"no stable grasp found in observation {obs['index']}"
            w.grasp = np.array(obs["estimate"])
            w.log("grasp_estimated", observation=obs["index"], at=[round(float(v), 3) for v in w.grasp])
            return True, f"grasp estimated from observation {obs['index']}"

        return Wait("estimate", 0.5, outcome)


class Pick(SkillLeaf):
    def begin(self):
        w = self.world
        if w.grasp is None:
            raise SkillError("no grasp has been estimated")
        if w.arm.held is not None:
            raise SkillError("the gripper already holds the item")
        g = w.grasp
        above = g + np.array([0, 0, 0.15])
        at = np.array([g[0], g[1], max(g[2], 0.02)])

        def grab():
            if not w.arm.touching(w.item):
                return False, "the grasp did not hold: the fingers closed beside the item"
            w.arm.attach(w.item)
            return None

        def check():
            z = w.p.getBasePositionAndOrientation(w.item)[0][2]
            if w.arm.held is None or z < 0.1:
                return False, "the item slipped from the gripper"
            w.log("picked")
            return None

        return Chain("pick", [Fingers(w.arm, 0.04, "open"), MoveArm(w.arm, above, label="above the item"),
                              MoveArm(w.arm, at, label="the grasp"), Fingers(w.arm, 0.0, "closed"), grab,
                              MoveArm(w.arm, above + np.array([0, 0, 0.1]), label="lift"), check])


class MoveToDropPosition(SkillLeaf):
    def begin(self):
        w = self.world
        return MoveArm(w.arm, w.drop_pos, label="the drop position")


class Drop(SkillLeaf):
    def begin(self):
        w = self.world
        if w.arm.held is None:
            raise SkillError("nothing to drop: the gripper is empty")

        def release():
            w.arm.detach()
            return None

        def settled():
            w.log("dropped", in_tray=w.item_in_tray())
            return None

        return Chain("drop", [Fingers(w.arm, 0.04, "open"), release, Wait("fall", 0.6, True, "released"), settled])


class MoveToRestPosition(SkillLeaf):
    def begin(self):
        return MoveArm(self.world.arm, joints=REST, label="the resting position")

    def finished(self, ok, reason):
        if ok:
            self.world.log("rest")


class ActiveVisionWorld(ArmWorld):
    kind = "active_vision"

    def random_scenario(self) -> dict:
        n = int(self.params.get("n_viewpoints", 5))
        k = self.rng.randrange(1, n + 2)
        return {"grasp_at": None if k > n else k}

    def build(self):
        self.build_arm()
        g = self.scenario.get("grasp_at")
        self.grasp_at = None if g is None else int(g)
        ix, iy = 0.55 + self.rng.uniform(-0.04, 0.04), self.rng.uniform(-0.06, 0.06)
        self.item = self.p.loadURDF("cube_small.urdf", [ix, iy, 0.025])
        self.p.changeVisualShape(self.item, -1, rgbaColor=[0.95, 0.6, 0.1, 1])
        self.p.changeDynamics(self.item, -1, lateralFriction=1.2)
        self.tray = self.p.loadURDF("tray/traybox.urdf", [0.0, 0.55, 0.0], globalScaling=0.6)
        self.body_box("item", self.item, "object")
        self.body_box("drop tray", self.tray, "tray")
        n = int(self.params.get("n_viewpoints", 5))
        self.viewpoints = []
        for i in range(n):
            a = 2 * math.pi * i / n
            self.viewpoints.append((ix + 0.12 * math.cos(a), iy + 0.12 * math.sin(a), 0.4))
        self.waypoints = [(f"viewpoint {i + 1}", v[0], v[1]) for i, v in enumerate(self.viewpoints)]
        self.drop_pos = (0.0, 0.55, 0.35)
        self.n_obs = 0
        self.last_obs = None
        self.grasp = None

    def leaves(self):
        return {n: factory(self, c) for n, c in [
            ("PerformObservation", PerformObservation), ("EstimateGrasp", EstimateGrasp), ("Pick", Pick),
            ("MoveToDropPosition", MoveToDropPosition), ("Drop", Drop), ("MoveToRestPosition", MoveToRestPosition)]}

    def item_pos(self):
        return self.p.getBasePositionAndOrientation(self.item)[0]

    def item_in_tray(self) -> bool:
        (x0, y0, _), (x1, y1, _) = self.p.getAABB(self.tray)
        x, y, z = self.item_pos()
        return x0 < x < x1 and y0 < y < y1 and z < 0.15 and self.arm.held is None

    def item_note(self) -> str:
        x, y, z = self.item_pos()
        held = " (still in the gripper)" if self.arm.held is not None else ""
        return f"(it is at ({x:.2f}, {y:.2f}, {z:.2f}){held})"

    def final_state(self):
        x, y, z = self.item_pos()
        return {"item": [round(x, 3), round(y, 3), round(z, 3)], "item_in_tray": self.item_in_tray(),
                "item_held": self.arm.held is not None, "observations": self.n_obs, "grasp_at": self.grasp_at,
                "arm_at_rest": self.arm_at_rest()}


# ------------------------------------------------------------------------------------------------
# task 8

class PressButton(SkillLeaf):
    def begin(self):
        w = self.world
        label = self.port("label")
        if label is None:
            raise SkillError("needs the port label")
        label = str(label)
        label = next((b for b in w.buttons if b.lower() == " ".join(label.split()).lower()), label)
        if label not in w.buttons:
            raise SkillError(f"no button labelled {label!r} (the panel has {', '.join(w.buttons)})")
        body, (bx, by, top) = w.buttons[label]
        above = (bx, by, top + 0.12)
        press = (bx, by, top - 0.004)
        state = {"touched": False}

        class Press(MoveArm):
            def update(self, world):
                if world.p.getContactPoints(world.arm.body, body):
                    state["touched"] = True
                    self.finish(True, f"pressed {label!r}")
                    return
                super().update(world)

        def register():
            if not state["touched"]:
                return False, f"the gripper did not touch {label!r}"
            w.press(label)
            return None

        return Chain("press", [Fingers(w.arm, 0.0, "closed"), MoveArm(w.arm, above, label=f"above {label!r}"),
                               Press(w.arm, press, tol=0.004, limit=2.0, label=label), register,
                               MoveArm(w.arm, above, label="retract")])


class EvaluateProcessing(SkillLeaf):
    def begin(self):
        w = self.world
        if w.material is None:
            raise SkillError(f"there is no material to evaluate (press {w.receive!r} first)")

        def judge():
            rgb, _, seg = w.render(w.eval_eye, w.material_pos, 32, 32, fov=30.0)
            mask = seg == w.material
            if mask.sum() < 5:
                return False, "the material is not visible"
            r, g, b = (rgb[mask].astype(float).mean(axis=0) / 255.0)
            complete = g > 1.6 * r and g > 1.6 * b
            w.log("evaluation", complete=bool(complete), rgb=[round(r, 2), round(g, 2), round(b, 2)])
            return (True, "processing complete") if complete else (False, "processing not complete yet")

        return Wait("evaluate", 1.0, judge)


class ButtonsWorld(ArmWorld):
    kind = "buttons"

    def random_scenario(self) -> dict:
        return {"processing_s": round(self.rng.uniform(3.0, 60.0), 1)}

    def build(self):
        self.build_arm()
        labels = list(self.params.get("buttons", ["Button R", "Button P", "Button C"]))
        #: which button receives the raw material, starts and completes the processing
        roles = {"receive": "Button R", "start": "Button P", "complete": "Button C", **self.params.get("roles", {})}
        self.receive, self.start_label, self.complete = roles["receive"], roles["start"], roles["complete"]
        self.processing_s = float(self.scenario.get("processing_s", 10.0))
        self.add_box("panel", 0.5, 0.0, 0.06, 0.05 + 0.06 * len(labels), 0.05, (0.3, 0.3, 0.35, 1), "station")
        self.buttons = {}
        colours = [(0.9, 0.2, 0.2, 1), (0.9, 0.8, 0.1, 1), (0.2, 0.4, 0.9, 1), (0.6, 0.6, 0.6, 1),
                   (0.3, 0.8, 0.8, 1), (0.8, 0.4, 0.8, 1)]
        for i, lab in enumerate(labels):
            y = (i - (len(labels) - 1) / 2) * 0.12
            ob = self.add_box(lab, 0.5, y, 0.022, 0.022, 0.01, colours[i % len(colours)], "button", z0=0.1)
            self.buttons[lab] = (ob.body, (0.5, y, 0.12))
        self.material_pos = [0.1, -0.5, 0.03]
        self.add_box("material pad", 0.1, -0.5, 0.08, 0.08, 0.002, (0.2, 0.2, 0.2, 1), "station")
        self.eval_eye = [0.1, -0.75, 0.35]
        self.material = None
        self.stage = "idle"  # idle -> received -> processing -> complete -> done
        self.started = None
        self.pressed = []

    def press(self, label: str) -> None:
        self.pressed.append(label)
        self.log("press", label=label)
        if label == self.receive and self.material is None:
            with_q = self.p.loadURDF("cube_small.urdf", self.material_pos, globalScaling=1.2)
            self.material = with_q
            self.p.changeVisualShape(self.material, -1, rgbaColor=[0.5, 0.5, 0.5, 1])
            self.stage = "received"
            self.log("material_received")
        elif label == self.start_label:
            if self.stage == "received":
                self.stage, self.started = "processing", self.time
                self.log("processing_started", duration_s=self.processing_s)
            else:
                self.log("batch_ruined", reason=f"pressed {label!r} with no raw material received (stage {self.stage})")
        elif label == self.complete:
            if self.stage == "complete":
                self.stage = "done"
                self.p.changeVisualShape(self.material, -1, rgbaColor=[0.2, 0.4, 0.95, 1])
                self.log("batch_completed")
            elif self.stage == "processing":
                self.stage = "ruined"
                self.log("batch_ruined", reason=f"pressed {label!r} after {self.time - self.started:.1f} s of "
                                                f"processing, before it was complete (it takes {self.processing_s:g} s)")
            else:
                self.log("batch_ruined", reason=f"pressed {label!r} with nothing processing (stage {self.stage})")

    def on_step(self):
        if self.stage == "processing":
            f = min(1.0, (self.time - self.started) / self.processing_s)
            if f >= 1.0:
                self.stage = "complete"
                self.p.changeVisualShape(self.material, -1, rgbaColor=[0.1, 0.8, 0.15, 1])
                self.log("processing_complete")
            elif int(f * 10) != int((f - 1 / 60 / self.processing_s) * 10):  # recolour in tenths
                self.p.changeVisualShape(self.material, -1, rgbaColor=[0.5 + 0.35 * f, 0.5 - 0.1 * f, 0.5 - 0.35 * f, 1])

    def leaves(self):
        return {"PressButton": factory(self, PressButton), "EvaluateProcessing": factory(self, EvaluateProcessing)}

    def final_state(self):
        return {"stage": self.stage, "pressed": self.pressed, "processing_s": self.processing_s,
                "arm_at_rest": self.arm_at_rest()}
