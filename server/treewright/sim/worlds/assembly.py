"""Task 9: the mobile manipulator moves between Parking and Stations A-D (BTGenBot's own station
poses), carries components on its tray, starts the assembly at Station D and brings the finished
product to Parking. Each station is a table beside its docking pose; the arm picks and places
items by inverse kinematics. A seed may inject one failure (a grasp that fails, a blocked route,
a process fault, an item that slips while dropped); the tree's own mistakes are logged as faults."""
from __future__ import annotations

import math

import numpy as np

from .arm import REST, Fingers, MoveArm
from .base import World
from .mobile_arm import MobileManipulator, carry_pose
from .nav import DiffDrive, GoTo, GridPlanner, add_walls
from .skill import Chain, SkillError, SkillLeaf, Wait, factory

COMPONENT_RGBA = [(0.9, 0.15, 0.15, 1), (0.15, 0.35, 0.9, 1), (0.9, 0.8, 0.1, 1), (0.6, 0.2, 0.8, 1)]
PRODUCT_RGBA = (0.1, 0.75, 0.2, 1)
TABLE_OFFSET = 0.8  # table centre from the docking pose (the arm turns to either side)
TABLE_H = 0.40


#: other names trees use for the locations (the paper's one-shot example writes "Park")
ALIASES = {"park": "Parking", "parking position": "Parking", "parking area": "Parking", "parking spot": "Parking"}


def canonical(value: str, names) -> str:
    """The known name this value means: exact, else case-insensitive, else an alias; else the value."""
    if value in names:
        return value
    low = " ".join(value.split()).lower()
    for n in names:
        if n.lower() == low:
            return n
    alias = ALIASES.get(low)
    return alias if alias in names else value


class Fault(SkillError):
    """The tree asked for something the world's state does not allow: the tree's own fault."""


class AssemblySkill(SkillLeaf):
    def fault(self, msg: str):
        self.world.log("fault", node=self.info.type, line=getattr(self.info, "line", None), reason=msg)
        raise Fault(msg)

    def sport(self, name: str) -> str:
        v = self.port(name)
        if v is None:
            self.fault(f"{self.info.type} needs the port {name!r}")
        return str(v)

    def injected(self, action: str, **match) -> bool:
        return self.world.inject(action, **match)

    def halted(self):
        self.world.base.stop()


class MoveTo(AssemblySkill):
    def begin(self):
        w = self.world
        self.loc = None
        loc = canonical(self.sport("location"), w.locations)
        if loc not in w.locations:
            self.fault(f"unknown location {loc!r} (known: {', '.join(w.locations)})")
        x, y, heading = w.dock[loc]
        if self.injected("MoveTo", location=loc):
            w.block(loc)
        self.loc = loc
        w.log("move_start", location=loc)
        return GoTo(w.base, w.planner, x, y, tol=0.2, heading=heading, label=loc)

    def finished(self, ok, reason):
        w = self.world
        loc = getattr(self, "loc", None)
        if loc is None:  # refused before moving (a fault)
            return
        if ok:
            w.log("arrived", location=loc)
        elif w.blocked == loc:
            w.log("injected_failure", action="MoveTo", reason=f"the route to {loc} is blocked")


class Pick(AssemblySkill):
    def begin(self):
        w = self.world
        src, item = canonical(self.sport("from"), ("station", "tray")), canonical(self.sport("item"), w.items)
        if item not in w.items:
            self.fault(f"Pick: there is no item called {item!r} (items: {', '.join(w.items)})")
        if w.mm.arm.held is not None:
            self.fault(f"Pick {item!r}: the gripper already holds {w.held_name()}")
        here = w.at()
        place = w.place_of(item)
        if src == "tray":
            if place != "tray":
                self.fault(f"Pick {item!r} from the tray: it is not on the tray (it is {w.where(item)})")
        elif src == "station":
            if here is None:
                self.fault(f"Pick {item!r} from the station: the robot is not docked at a station")
            if place != here:
                self.fault(f"Pick {item!r} from {here}: it is not there (it is {w.where(item)})")
        else:
            self.fault(f"Pick: from must be \"station\" or \"tray\" (got {src!r})")
        fail = self.injected("Pick", item=item)
        return w.pick_motion(item, fail)


class Drop(AssemblySkill):
    def begin(self):
        w = self.world
        dst = canonical(self.sport("to"), ("station", "tray"))
        if w.mm.arm.held is None:
            self.fault("Drop: the gripper is empty")
        item = w.held_name()
        if dst == "tray":
            if w.mm.free_slot() is None:
                self.fault("Drop on the tray: the tray is full")
        elif dst == "station":
            if w.at() is None:
                self.fault(f"Drop {item!r} on the station: the robot is not docked at a station")
        else:
            self.fault(f"Drop: to must be \"station\" or \"tray\" (got {dst!r})")
        fail = self.injected("Drop", to=dst)
        return w.drop_motion(item, dst, fail)


class ActivateProcess(AssemblySkill):
    def begin(self):
        w = self.world
        here = w.at()
        if here != w.process_station:
            self.fault(f"ActivateProcess at {here or 'no station'}: the process is started from {w.process_station}")
        missing = [c for c in w.components if w.place_of(c) != w.assembly_station]
        if missing:
            self.fault("ActivateProcess: " + ", ".join(f"{c!r} is {w.where(c)}" for c in missing)
                       + f" (every component must be delivered to {w.assembly_station} first)")
        fail = self.injected("ActivateProcess")
        x, y, side = w.stations[w.process_station]
        button = np.array([x, y - side * 0.12, TABLE_H + 0.08])  # the start button on the table

        def run():
            if fail:
                w.log("injected_failure", action="ActivateProcess", reason="the assembly process faulted")
                return False, "the assembly process faulted"
            w.assemble()
            return True, "assembly finished"

        return Chain("activate", [MoveArm(w.mm.arm, button, label="the start button", tol=0.03, limit=5.0),
                                  MoveArm(w.mm.arm, joints=REST, label="the folded pose"),
                                  Wait("process", 3.0, run)])


class EmptyTray(AssemblySkill):
    def begin(self):
        w = self.world
        parts = []
        if w.mm.arm.held is not None:
            parts.append(w.drop_motion(w.held_name(), "unload", False))
        for slot in sorted(w.mm.tray):
            body = w.mm.tray[slot][0]
            name = w.name_of(body)
            parts.append(w.pick_motion(name, False))
            parts.append(w.drop_motion(name, "unload", False))
        parts.append(lambda: (True, "tray empty"))
        w.log("empty_tray", items=[w.name_of(b) for b, _ in w.mm.tray.values()])
        return Chain("empty tray", parts)


class AssemblyWorld(World):
    kind = "assembly"

    def random_scenario(self) -> dict:
        comps = list(self.params.get("components", {"Component A": "Station A", "Component B": "Station B"}))
        options = [None, *({"action": "Pick", "item": c, "occurrence": 1} for c in comps),
                   {"action": "MoveTo", "location": self.params.get("assembly_station", "Station C"), "occurrence": 1},
                   {"action": "ActivateProcess", "occurrence": 1},
                   {"action": "Drop", "to": "tray", "occurrence": 1}]
        return {"fail": self.rng.choice(options)}

    def build(self):
        self.locations = {k: tuple(map(float, v)) for k, v in self.params["locations"].items()}
        xs = [v[0] for v in self.locations.values()]
        ys = [v[1] for v in self.locations.values()]
        self.bounds = (min(xs) - 2.5, min(ys) - 2.5, max(xs) + 2.5, max(ys) + 2.5)
        add_walls(self, self.bounds, height=0.3)
        cy = sum(ys) / len(ys)
        self.stations, self.dock = {}, {}
        for name, (x, y, _) in self.locations.items():
            side = 1.0 if y >= cy else -1.0  # tables on the outside of the yard
            self.stations[name] = (x, y + side * TABLE_OFFSET, side)
            self.dock[name] = (x, y, None)  # any heading: the arm turns toward the table
            self.add_box(name, x, y + side * TABLE_OFFSET, 0.3, 0.25, TABLE_H / 2, (0.55, 0.5, 0.45, 1), "station")
            self.waypoints.append((name, x, y))
        prm = self.params
        #: the job: components (item -> the station holding it, in the order they are fetched), where they
        #: are assembled, where the process is started, the product and the robot's home
        self.components = dict(prm.get("components", {"Component A": "Station A", "Component B": "Station B"}))
        self.assembly_station = prm.get("assembly_station", "Station C")
        self.process_station = prm.get("process_station", "Station D")
        self.product = prm.get("product", "Finished product")
        self.home = prm.get("home", "Parking")
        for st in [*self.components.values(), self.assembly_station, self.process_station, self.home]:
            if st not in self.locations:
                raise KeyError(f"task {self.task.get('id')}: {st!r} is not one of world.locations")
        px, py, _ = self.locations[self.home]
        self.base = DiffDrive(self, px, py, 0.0)
        self.planner = GridPlanner(self.bounds, inflate=0.5)
        self.mm = MobileManipulator(self, self.base, mount=(0.05, 0.0, 0.40))
        self.items: dict[str, int | None] = {**{c: None for c in self.components}, self.product: None}
        self.place: dict[str, str] = {}
        for c, st in self.components.items():
            self.spawn(c, st)
        self.fail = self.scenario.get("fail")
        self.counts: dict[str, int] = {}
        self.blocked = None
        self.injected_at = None

    # --- items -------------------------------------------------------------------------------
    def table_spot(self, station: str, k: int | None = None) -> np.ndarray:
        x, y, side = self.stations[station]
        if k is None:
            taken = sum(1 for n, p in self.place.items() if p == station)
            k = taken
        dx = (-0.15, 0.15, 0.0)[k % 3]
        return np.array([x + dx, y - side * 0.17, TABLE_H + 0.025])

    def spawn(self, name: str, station: str) -> None:
        pos = self.table_spot(station)
        body = self.p.loadURDF("cube_small.urdf", pos.tolist())
        rgba = PRODUCT_RGBA if name == self.product else \
            COMPONENT_RGBA[list(self.components).index(name) % len(COMPONENT_RGBA)]
        self.p.changeVisualShape(body, -1, rgbaColor=list(rgba))
        self.p.changeDynamics(body, -1, lateralFriction=1.2)
        self.items[name] = body
        self.place[name] = station

    def name_of(self, body: int) -> str:
        return next(n for n, b in self.items.items() if b == body)

    def held_name(self) -> str | None:
        b = self.mm.arm.held
        return None if b is None else self.name_of(b)

    def place_of(self, item: str) -> str | None:
        return self.place.get(item) if self.items.get(item) is not None else None

    def where(self, item: str) -> str:
        p = self.place_of(item)
        if p is None:
            return "not made yet" if item == self.product else "gone"
        return {"tray": "on the tray", "gripper": "in the gripper", "floor": "on the floor"}.get(p, f"at {p}")

    def at(self) -> str | None:
        x, y, _ = self.base.pose()
        for name, (lx, ly, _) in self.locations.items():
            if math.hypot(x - lx, y - ly) <= 0.45:
                return name
        return None

    # --- failures ----------------------------------------------------------------------------
    def inject(self, action: str, **match) -> bool:
        """True when this call is the scenario's injected failure (or repeats it: the fault persists)."""
        f = self.fail
        if not f or f.get("action") != action:
            return False
        for k, v in match.items():
            if k in f and f[k] != v:
                return False
        key = action + repr(sorted(match.items()))
        self.counts[key] = self.counts.get(key, 0) + 1
        if self.injected_at is not None:
            return True  # the broken part stays broken
        if self.counts[key] == int(f.get("occurrence", 1)):
            self.injected_at = self.time
            return True
        return False

    def block(self, loc: str) -> None:
        if self.blocked == loc:
            return
        x, y, _ = self.dock[loc]
        self.blocked = loc
        self.add_box(f"blocked: {loc}", x, y, 0.35, 0.35, 0.4, (0.85, 0.2, 0.15, 1), "blocker")

    # --- motions -----------------------------------------------------------------------------
    def pick_motion(self, item: str, fail: bool):
        arm, body = self.mm.arm, self.items[item]

        def pos():
            return np.array(self.p.getBasePositionAndOrientation(body)[0])

        state = {}

        def approach():
            state["p"] = pos()
            state["slot"] = self.mm.slot_of(body)
            return MoveArm(arm, state["p"] + [0, 0, 0.12], label=f"above {item!r}", limit=5.0, tol=0.02)

        def descend():
            return MoveArm(arm, state["p"] + [0, 0, 0.005], label=f"{item!r}", limit=3.0, tol=0.015)

        def grab():
            if fail:
                self.log("injected_failure", action="Pick", reason=f"the grasp of {item!r} failed")
                return False, f"the grasp failed: {item!r} slipped out of the fingers"
            if not arm.touching(body):
                return False, f"the fingers closed beside {item!r}"
            if state["slot"] is not None:
                self.mm.unclamp(body)
            arm.attach(body)
            self.place[item] = "gripper"
            self.log("pick", item=item, at=self.at())
            return None

        first = [MoveArm(arm, carry_pose(self.mm), label="the carry pose", limit=4.0, tol=0.05)] \
            if self.place.get(item) == "tray" else []
        return Chain(f"pick {item}", [Fingers(arm, 0.04, "open"), *first, approach, descend, Fingers(arm, 0.0, "closed"),
                                      grab, lambda: MoveArm(arm, state["p"] + [0, 0, 0.2], label="lift", tol=0.03),
                                      lambda: MoveArm(arm, carry_pose(self.mm), label="the carry pose", limit=5.0, tol=0.04),
                                      lambda: (True, f"picked {item!r}")])

    def drop_motion(self, item: str, dst: str, fail: bool):
        arm, body = self.mm.arm, self.items[item]
        state = {}

        def target():
            here = self.at()
            if dst == "tray":
                slot = self.mm.free_slot()
                state["slot"] = slot
                state["p"] = np.array(self.mm.tray_pose(slot)[0])
            elif here is not None:
                state["p"] = self.table_spot(here)
            else:  # unload on the floor beside the robot
                x, y, yaw = self.base.pose()
                state["p"] = np.array([x - 0.5 * math.sin(yaw), y + 0.5 * math.cos(yaw), 0.03])
            state["here"] = here
            return MoveArm(arm, state["p"] + [0, 0, 0.12], label=f"above the {dst}", limit=5.0, tol=0.02)

        def release():
            if fail:
                arm.detach()
                self.place[item] = "floor"
                x, y, yaw = self.base.pose()
                self.p.resetBasePositionAndOrientation(body, [x - 0.7 * math.sin(yaw), y + 0.7 * math.cos(yaw), 0.1],
                                                       [0, 0, 0, 1])
                self.log("injected_failure", action="Drop", reason=f"{item!r} slipped and fell to the floor")
                return False, f"{item!r} slipped from the gripper and fell to the floor"
            return MoveArm(arm, state["p"] + [0, 0, 0.01], label=f"the {dst}", limit=3.0, tol=0.02)

        def let_go():
            arm.detach()
            if dst == "tray":
                self.mm.clamp(state["slot"], body)
                self.place[item] = "tray"
            elif state["here"] is not None:
                self.place[item] = state["here"]
            else:
                self.place[item] = "floor"
            self.log("drop", item=item, to=dst, at=state["here"])
            return None

        return Chain(f"drop {item}", [target, release, Fingers(arm, 0.04, "open"), let_go,
                                      lambda: MoveArm(arm, state["p"] + [0, 0, 0.15], label="retract", tol=0.03),
                                      lambda: MoveArm(arm, joints=REST, label="the folded pose"),
                                      lambda: (True, f"dropped {item!r} on the {dst}")])

    def assemble(self) -> None:
        for c in self.components:
            body = self.items[c]
            self.p.removeBody(body)
            self.items[c] = None
            self.place.pop(c, None)
        self.spawn(self.product, self.assembly_station)
        self.log("assembled")

    # --- world protocol ----------------------------------------------------------------------
    def on_step(self):
        self.mm.sync()

    def leaves(self):
        return {n: factory(self, c) for n, c in [("MoveTo", MoveTo), ("Pick", Pick), ("Drop", Drop),
                                                 ("ActivateProcess", ActivateProcess), ("EmptyTray", EmptyTray)]}

    def base_xy(self):
        return self.base.pose()[:2]

    def progress_note(self) -> str:
        return "(" + "; ".join(f"{n} {self.where(n)}" for n in self.components) + ")"

    def final_state(self):
        x, y, yaw = self.base.pose()
        return {"robot": {"x": round(x, 3), "y": round(y, 3), "yaw": round(yaw, 3), "at": self.at()},
                "tray": sorted(n for n in self.items if self.place_of(n) == "tray"),
                "gripper": self.held_name(),
                "items": {n: self.place_of(n) for n in self.items if self.place_of(n) is not None},
                "injected": self.fail, "injected_at": self.injected_at}

    def camera_view(self):
        x, y, yaw = self.base.pose()
        return [x - 2.5 * math.cos(yaw) + 1.0, y - 2.5 * math.sin(yaw) - 1.5, 2.2], [x, y, 0.4], 320, 240
