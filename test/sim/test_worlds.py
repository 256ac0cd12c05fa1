"""The worlds' skills on their own: the base is driven by its wheels, the planner goes round
obstacles, a new obstacle stalls or blocks the base, the arm reaches by IK, grasps hold only
when the fingers touch, the camera sees what is in view."""
from __future__ import annotations

import math

import numpy as np
import pytest

from treewright.sim.tasks import load_task
from treewright.sim.worlds.arm import REST, Fingers, MoveArm
from treewright.sim.worlds.base import World
from treewright.sim.worlds.nav import WHEELS, DiffDrive, GoTo, GridPlanner, add_walls


class Yard(World):
    def build(self):
        self.bounds = (-2.0, -2.0, 6.0, 6.0)
        add_walls(self, self.bounds)
        self.base = DiffDrive(self, 0.0, 0.0, 0.0)
        self.planner = GridPlanner(self.bounds)

    def base_xy(self):
        return self.base.pose()[:2]


@pytest.fixture
def yard():
    w = Yard({"id": "test-yard", "world": {}}, 1)
    yield w
    w.close()


def test_base_is_driven_by_its_wheels_and_reaches_the_goal(yard):
    m = yard.start(GoTo(yard.base, yard.planner, 3.0, 2.0))
    spins = []
    while m.status == "RUNNING" and yard.time < 30:
        yard.step(0.1)
        spins.append([yard.p.getJointState(yard.base.body, j)[1] for j in WHEELS])
    assert m.status == "SUCCESS", m.reason
    x, y, _ = yard.base.pose()
    assert math.hypot(x - 3, y - 2) <= 0.35
    assert max(abs(v) for row in spins for v in row) > 3.0  # the wheels turned (rad/s)
    assert 3.0 < yard.time < 15.0  # about 1 m/s, not a teleport


def test_planner_goes_round_an_obstacle_and_rejects_a_blocked_goal(yard):
    yard.add_box("box", 2.0, 0.0, 0.5, 0.5, 0.4)
    path = yard.planner.plan(yard.obstacles, (0.0, 0.0), (4.0, 0.0))
    assert path is not None and path[-1] == (4.0, 0.0)
    assert any(abs(py) > 0.9 for _, py in path)  # detours beside the box
    assert yard.planner.plan(yard.obstacles, (0.0, 0.0), (2.0, 0.0)) is None
    m = yard.run_motion(GoTo(yard.base, yard.planner, 4.0, 0.0), 30)
    assert m.status == "SUCCESS", m.reason
    assert all(not (1.4 < px < 2.6 and abs(py) < 0.5) for _, px, py in yard.path)


def test_an_obstacle_dropped_in_the_way_fails_the_move(yard):
    m = yard.start(GoTo(yard.base, yard.planner, 4.0, 0.0))
    while yard.time < 1.0:
        yard.step(0.1)
    x, _, _ = yard.base.pose()
    yard.add_box("wall across", x + 1.2, 2.0, 0.2, 4.3, 0.5)  # closes the whole yard
    while m.status == "RUNNING" and yard.time < 20:
        yard.step(0.1)
    assert m.status == "FAILURE"
    assert "unreachable" in m.reason or "stalled" in m.reason
    assert yard.base.pose()[0] < x + 1.2


def test_stall_detection_when_pushing_against_something_the_planner_does_not_know(yard):
    import pybullet as pb

    col = yard.p.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.2, 1.5, 0.4])
    yard.p.createMultiBody(0, col, -1, [1.5, 0.0, 0.4])  # a body the planner's map does not contain
    m = yard.run_motion(GoTo(yard.base, yard.planner, 4.0, 0.0), 30)
    assert m.status == "FAILURE" and "stalled" in m.reason


class Bench(World):
    def build(self):
        from treewright.sim.worlds.arm import Arm

        self.arm = Arm(self, (0, 0, 0))
        self.cube = self.p.loadURDF("cube_small.urdf", [0.5, 0.1, 0.025])


@pytest.fixture
def bench():
    w = Bench({"id": "test-bench", "world": {}}, 1)
    yield w
    w.close()


def test_arm_reaches_by_ik_and_grasp_holds_only_when_touching(bench):
    arm = bench.arm
    m = bench.run_motion(MoveArm(arm, (0.3, -0.3, 0.4)), 6)
    assert m.status == "SUCCESS" and np.linalg.norm(arm.ee()[0] - [0.3, -0.3, 0.4]) <= 0.015
    assert bench.run_motion(MoveArm(arm, (3.0, 0.0, 0.4), limit=2.0), 3).status == "FAILURE"  # out of reach
    # closing beside the cube: no contact
    bench.run_motion(MoveArm(arm, (0.3, 0.1, 0.03)), 6)
    bench.run_motion(Fingers(arm, 0.0, "closed"), 2)
    assert not arm.touching(bench.cube)
    bench.run_motion(Fingers(arm, 0.04, "open"), 2)
    bench.run_motion(MoveArm(arm, (0.3, 0.1, 0.25)), 6)
    cx, cy, _ = bench.p.getBasePositionAndOrientation(bench.cube)[0]  # the cube may have been nudged
    bench.run_motion(MoveArm(arm, (cx, cy, 0.15)), 6)
    bench.run_motion(MoveArm(arm, (cx, cy, 0.03)), 6)
    bench.run_motion(Fingers(arm, 0.0, "closed"), 2)
    assert arm.touching(bench.cube)
    arm.attach(bench.cube)
    bench.run_motion(MoveArm(arm, (0.4, -0.2, 0.35)), 6)
    z = bench.p.getBasePositionAndOrientation(bench.cube)[0][2]
    assert z > 0.25  # lifted with the gripper
    arm.detach()
    bench.run_motion(Fingers(arm, 0.04, "open"), 2)
    bench.run_motion(MoveArm(arm, joints=REST), 6)
    assert arm.at_rest()
    assert bench.p.getBasePositionAndOrientation(bench.cube)[0][2] < 0.05  # fell once released


def test_wrist_camera_sees_the_target_only_in_its_view():
    t = load_task("t6-manipulator-exploration")
    w = t.make_world(4)  # target beside the fourth configuration
    try:
        leaves = w.leaves()
        k = w.scenario["target_view"]
        assert k == 3
        seen = []
        for i in range(len(w.configs)):
            w.run_motion(MoveArm(w.arm, w.configs[i]), 6)
            (_, _, seg), _ = w.arm.wrist_image(64, 64, fov=w.fov)
            seen.append(int((seg == w.target).sum()))
        assert seen[k] >= 6 and seen[0] == 0 and seen[5] == 0
        assert set(leaves) >= {"CheckForTarget", "ApproachTarget", "MoveToNewConfiguration"}
    finally:
        w.close()


def test_processing_colour_is_judged_by_the_camera():
    t = load_task("t8-material-processing")
    w = t.make_world(1)
    try:
        w.press("Button R")
        w.press("Button P")
        rgb, _, seg = w.render(w.eval_eye, w.material_pos, 32, 32, fov=30.0)
        before = rgb[seg == w.material].mean(axis=0)
        while w.stage != "complete":
            w.step(0.5)
        rgb, _, seg = w.render(w.eval_eye, w.material_pos, 32, 32, fov=30.0)
        after = rgb[seg == w.material].mean(axis=0)
        assert before[1] < 1.6 * before[0] and after[1] > 1.6 * after[0]
        assert abs(w.events_of("processing_complete")[0].t - w.processing_s - w.events_of("processing_started")[0].t) < 0.05
    finally:
        w.close()


def test_mobile_manipulator_arm_rides_on_the_base():
    t = load_task("t4-navigation-arm")
    w = t.make_world(1)
    try:
        before = np.array(w.p.getBasePositionAndOrientation(w.mm.arm.body)[0])
        w.run_motion(GoTo(w.base, w.planner, 0.0, 0.0), 20)
        after = np.array(w.p.getBasePositionAndOrientation(w.mm.arm.body)[0])
        x, y, _ = w.base.pose()
        assert np.linalg.norm(after - before) > 1.0
        assert math.hypot(after[0] - x, after[1] - y) < 0.2
    finally:
        w.close()
