"""A Franka Panda (pybullet_data) driven by its joint position motors toward inverse-kinematics
solutions, with its two-finger gripper, a wrist camera and grasps that hold through a fixed
constraint once both fingers touch the item."""
from __future__ import annotations

import math

import numpy as np
import pybullet as pb

from .base import PHYS_DT, Motion, World

ARM_JOINTS = list(range(7))
FINGERS = [9, 10]
EE_LINK = 11  # panda_grasptarget
HAND_LINK = 8
LOWER = [-2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671]
UPPER = [2.9671, 1.8326, 2.9671, 0.0, 2.9671, 3.8223, 2.9671]
REST = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
DOWN = (1.0, 0.0, 0.0, 0.0)  # quaternion: gripper pointing straight down (Euler pi, 0, 0)


def down(yaw: float = 0.0):
    return pb.getQuaternionFromEuler([math.pi, 0.0, yaw])


class Arm:
    def __init__(self, world: World, pos=(0, 0, 0), yaw: float = 0.0):
        self.world = world
        p = world.p
        self.body = p.loadURDF("franka_panda/panda.urdf", list(pos), p.getQuaternionFromEuler([0, 0, yaw]),
                               useFixedBase=True, flags=pb.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT)
        for i, q in enumerate(REST):
            p.resetJointState(self.body, i, q)
        for f in FINGERS:
            p.resetJointState(self.body, f, 0.04)
            p.changeDynamics(self.body, f, lateralFriction=1.5)
        self.hold(REST)
        self.set_fingers(0.04)
        self.held: int | None = None
        self.constraint: int | None = None

    # state ------------------------------------------------------------------------------
    def joints(self) -> list[float]:
        return [s[0] for s in self.world.p.getJointStates(self.body, ARM_JOINTS)]

    def ee(self) -> tuple[np.ndarray, tuple]:
        st = self.world.p.getLinkState(self.body, EE_LINK, computeForwardKinematics=True)
        return np.array(st[4]), st[5]

    def finger_gap(self) -> float:
        return sum(s[0] for s in self.world.p.getJointStates(self.body, FINGERS))

    def at_rest(self, tol: float = 0.05) -> bool:
        return max(abs(a - b) for a, b in zip(self.joints(), REST)) <= tol

    # commands ----------------------------------------------------------------------------
    def hold(self, q) -> None:
        self.world.p.setJointMotorControlArray(self.body, ARM_JOINTS, pb.POSITION_CONTROL, targetPositions=list(q),
                                               forces=[200.0] * 7, positionGains=[0.08] * 7)

    def set_fingers(self, width_each: float) -> None:
        self.world.p.setJointMotorControlArray(self.body, FINGERS, pb.POSITION_CONTROL,
                                               targetPositions=[width_each] * 2, forces=[60.0] * 2)

    def ik(self, pos, orn=DOWN) -> list[float]:
        p = self.world.p
        # null-space rest pose turned toward the target, so targets beside or behind the base converge
        bpos, born = p.getBasePositionAndOrientation(self.body)
        ip, io = p.invertTransform(bpos, born)
        rel, _ = p.multiplyTransforms(ip, io, list(pos), [0, 0, 0, 1])
        rest = list(REST)
        rest[0] = max(LOWER[0] + 0.1, min(UPPER[0] - 0.1, math.atan2(rel[1], rel[0])))
        q = p.calculateInverseKinematics(
            self.body, EE_LINK, list(pos), list(orn), lowerLimits=LOWER, upperLimits=UPPER,
            jointRanges=[u - lo for lo, u in zip(LOWER, UPPER)], restPoses=rest, maxNumIterations=100,
            residualThreshold=1e-4)
        return list(q[:7])

    def attach(self, body: int) -> None:
        p = self.world.p
        hp, ho = p.getLinkState(self.body, EE_LINK)[4:6]
        bp, bo = p.getBasePositionAndOrientation(body)
        inv_p, inv_o = p.invertTransform(hp, ho)
        rel_p, rel_o = p.multiplyTransforms(inv_p, inv_o, bp, bo)
        self.constraint = p.createConstraint(self.body, EE_LINK, body, -1, pb.JOINT_FIXED, [0, 0, 0], rel_p, [0, 0, 0],
                                             rel_o, [0, 0, 0, 1])
        p.changeConstraint(self.constraint, maxForce=200)
        self.held = body

    def detach(self) -> int | None:
        body = self.held
        if self.constraint is not None:
            self.world.p.removeConstraint(self.constraint)
        self.constraint = None
        self.held = None
        return body

    def touching(self, body: int) -> bool:
        """Both fingers in contact with the body."""
        p = self.world.p
        return all(p.getContactPoints(self.body, body, f, -1) for f in FINGERS)

    def wrist_image(self, width: int = 64, height: int = 64, fov: float = 70.0):
        """Render from the hand, looking along the gripper axis."""
        p = self.world.p
        pos, orn = self.ee()
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        axis = rot[:, 2]
        up = rot[:, 0]
        eye = pos - axis * 0.1  # at the hand, behind the fingertips
        return self.world.render(eye, eye + axis, width, height, up=up, fov=fov), (eye, axis, up, fov)


class MoveArm(Motion):
    """Joint motors toward an IK solution (or given joints); closed loop on the gripper's position.
    FAILURE when the target cannot be reached within the time limit."""

    def __init__(self, arm: Arm, pos=None, orn=DOWN, joints=None, tol: float = 0.012, limit: float = 4.0,
                 label: str = "target"):
        super().__init__("MoveArm")
        self.arm, self.pos, self.orn = arm, (None if pos is None else np.array(pos, dtype=float)), orn
        self.target_q = list(joints) if joints is not None else None
        self.tol, self.limit, self.label = tol, limit, label
        self.elapsed = 0.0
        self.next_ik = 0.0

    def update(self, world: World) -> None:
        arm = self.arm
        if self.elapsed == 0.0 or (self.pos is not None and self.elapsed >= self.next_ik):
            if self.pos is not None:
                self.target_q = arm.ik(self.pos, self.orn)
                self.next_ik = self.elapsed + 0.3
            arm.hold(self.target_q)
        self.elapsed += PHYS_DT
        q = arm.joints()
        err_q = max(abs(a - b) for a, b in zip(q, self.target_q))
        if self.pos is not None:
            err = float(np.linalg.norm(arm.ee()[0] - self.pos))
            if err <= self.tol:
                self.finish(True, f"reached {self.label}")
                return
        elif err_q <= 0.02:
            self.finish(True, f"reached {self.label}")
            return
        if self.elapsed >= self.limit:
            where = arm.ee()[0]
            self.finish(False, f"the arm could not reach {self.label} (gripper at "
                               f"({where[0]:.2f}, {where[1]:.2f}, {where[2]:.2f}))")

    def cancel(self, world: World) -> None:
        self.arm.hold(self.arm.joints())
        super().cancel(world)


class Fingers(Motion):
    """Open or close the gripper; ends when the fingers stop moving."""

    def __init__(self, arm: Arm, width_each: float, label: str):
        super().__init__("Fingers")
        self.arm, self.width, self.label = arm, width_each, label
        self.elapsed = 0.0
        self.last = None

    def update(self, world: World) -> None:
        if self.elapsed == 0.0:
            self.arm.set_fingers(self.width)
        self.elapsed += PHYS_DT
        gap = self.arm.finger_gap()
        if self.last is not None and abs(gap - self.last) < 1e-4 and self.elapsed > 0.15 or self.elapsed > 1.0:
            self.finish(True, self.label)
        self.last = gap
