"""A mobile manipulator: the Husky base (wheel velocities) with a Panda arm mounted on its top
plate (the arm's base follows the chassis pose every physics step; the arm's own joints are driven
by its motors), and a tray on the front of the plate whose slots clamp items while driving.
Task 4 is the navigation yard with an ActivateManipulator skill."""
from __future__ import annotations


import numpy as np
import pybullet as pb

from .arm import REST, Arm, MoveArm
from .skill import Chain, SkillLeaf, factory
from .navigation import NavigationWorld

#: arm base in the chassis frame (front-left of the top plate) and tray slots (rear of the plate)
MOUNT = (0.12, 0.12, 0.40)
TRAY_SLOTS = [(0.40, 0.13, 0.43), (0.40, -0.13, 0.43), (0.40, 0.0, 0.43)]
WORK_POSE = [0.0, 0.6, 0.0, -1.6, 0.0, 2.2, 0.785]


class MobileManipulator:
    def __init__(self, world, base, mount=MOUNT):
        self.world = world
        self.base = base
        self.mount = tuple(mount)
        p = world.p
        pos, orn = self._mount()
        self.arm = Arm(world, pos)
        p.resetBasePositionAndOrientation(self.arm.body, pos, orn)
        for la in range(-1, p.getNumJoints(self.arm.body)):
            for lb in range(-1, p.getNumJoints(base.body)):
                p.setCollisionFilterPair(self.arm.body, base.body, la, lb, 0)
        self.tray: dict[int, tuple[int, int]] = {}  # slot -> (body, constraint)
        vis = p.createVisualShape(pb.GEOM_BOX, halfExtents=[0.09, 0.2, 0.01], rgbaColor=[0.45, 0.3, 0.6, 1])
        self.tray_vis = p.createMultiBody(0, -1, vis, self.tray_pose(0, with_z=0.405)[0])

    def _mount(self):
        p = self.world.p
        bpos, born = p.getBasePositionAndOrientation(self.base.body)
        return p.multiplyTransforms(bpos, born, self.mount, [0, 0, 0, 1])

    def tray_pose(self, slot: int, with_z: float | None = None):
        p = self.world.p
        bpos, born = p.getBasePositionAndOrientation(self.base.body)
        off = list(TRAY_SLOTS[slot]) if with_z is None else [0.40, 0.0, with_z]
        return p.multiplyTransforms(bpos, born, off, [0, 0, 0, 1])

    def sync(self) -> None:
        """Carry the arm (and the tray plate) with the chassis."""
        p = self.world.p
        pos, orn = self._mount()
        p.resetBasePositionAndOrientation(self.arm.body, pos, orn)
        tp, to = self.tray_pose(0, with_z=0.405)
        p.resetBasePositionAndOrientation(self.tray_vis, tp, to)

    def free_slot(self) -> int | None:
        for i in range(len(TRAY_SLOTS)):
            if i not in self.tray:
                return i
        return None

    def clamp(self, slot: int, body: int) -> None:
        """Fix an item placed in a tray slot to the chassis."""
        p = self.world.p
        pos, orn = self.tray_pose(slot)
        p.resetBasePositionAndOrientation(body, pos, orn)
        bpos, born = p.getBasePositionAndOrientation(self.base.body)
        inv_p, inv_o = p.invertTransform(bpos, born)
        rel_p, rel_o = p.multiplyTransforms(inv_p, inv_o, pos, orn)
        c = p.createConstraint(self.base.body, -1, body, -1, pb.JOINT_FIXED, [0, 0, 0], rel_p, [0, 0, 0], rel_o,
                               [0, 0, 0, 1])
        p.changeConstraint(c, maxForce=500)
        self.tray[slot] = (body, c)

    def unclamp(self, body: int) -> int | None:
        for slot, (b, c) in list(self.tray.items()):
            if b == body:
                self.world.p.removeConstraint(c)
                del self.tray[slot]
                return slot
        return None

    def slot_of(self, body: int) -> int | None:
        for slot, (b, _) in self.tray.items():
            if b == body:
                return slot
        return None


class ActivateManipulator(SkillLeaf):
    def begin(self):
        w = self.world
        arm = w.mm.arm

        def done():
            x, y, _ = w.base.pose()
            w.log("arm_activated", pos=[round(x, 3), round(y, 3)])
            return True, "arm activated"

        return Chain("activate", [MoveArm(arm, joints=WORK_POSE, label="the work pose"),
                                  MoveArm(arm, joints=REST, label="the folded pose"), done])


class NavArmWorld(NavigationWorld):
    kind = "mobile_manipulator"

    def build(self):
        super().build()
        self.mm = MobileManipulator(self, self.base)

    def on_step(self):
        super().on_step()
        self.mm.sync()

    def leaves(self):
        lv = super().leaves()
        return {"MoveTo": lv["MoveTo"], "ActivateManipulator": factory(self, ActivateManipulator)}

    def final_state(self):
        st = super().final_state()
        st["arm_activations"] = len(self.events_of("arm_activated"))
        st["arm_folded"] = self.mm.arm.at_rest()
        return st


def carry_pose(mm: MobileManipulator) -> np.ndarray:
    """A point above the tray, in world coordinates."""
    pos, _ = mm.tray_pose(0, with_z=0.68)
    return np.array(pos)
