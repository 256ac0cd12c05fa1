"""Composed idioms for training: realistic multi-step jobs on random palettes, the idioms nested the
way robot tasks nest them, with the values a description gives (decimals, negatives, quoted names,
numbered stops, thresholds).

Where ``data.synthetic_examples`` strings one idiom after another, a composed job nests them:

- **a list of stops** (coordinates, quoted places, numbered rows/bays/aisles), written out one
  ``Sequence`` per stop when something happens there;
- **at each stop**: an action ("take a photo at each point"), a conditional action ("if the soil is
  dry, water 0.5 liters": ``Fallback(Inverter(C), A)``, so a dry-check that fails skips the action
  without failing the job), or a guard before each move ("check that the battery is above 20
  percent, otherwise go to the charger": ``Fallback(C, Alt)`` then the move);
- around the list: "repeat N times" (``Repeat``), a first and a last step (take off ... land);
- **retry then give up**: "with up to N attempts; if it still fails, report X":
  ``Fallback(RetryUntilSuccessful(N, job), report)``;
- **if C then A otherwise B** with a condition that takes the description's value:
  ``IfThenElse(C, A, B)`` or ``Fallback(Sequence(C, A), B)``;
- **until C**: ``RetryUntilSuccessful(-1, Sequence(step..., C))``; "wait N seconds" → ``Sleep``;
- **in case of failure**: ``Fallback(Sequence(job), Sequence(recovery))``.

Every value in a tree is one the description states; every action the description lists is used.
``composed_examples(n, seed)`` is deterministic; ``treewright train --compose N`` adds them to the
data engine's build.
"""
from __future__ import annotations

import random
import re
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from ..bt.palette import DEFAULT_CHILDREN, NodeModel, Palette, PortModel
from ..check import check_text
from .data import palette_xml, wrap_tree


@dataclass(frozen=True)
class Sk:
    """A skill: node name spellings, ports (name, type), phrases with {0}, {1}... for the values."""
    names: tuple[str, ...]
    ports: tuple[tuple[str, str], ...]
    phrases: tuple[str, ...]
    category: str = "Action"


# --- values -------------------------------------------------------------------------------------------

def _dec(rng, lo=-9.0, hi=15.0) -> str:
    r = rng.random()
    if r < 0.45:
        return str(rng.randint(int(lo), int(hi)))
    if r < 0.85:
        return f"{rng.uniform(lo, hi):.1f}".replace("-0.0", "0.0")
    return f"{rng.uniform(lo, hi):.2f}"


def _geo(rng) -> tuple[str, str]:
    lat, lon = rng.uniform(-60, 60), rng.uniform(-120, 120)
    d = rng.choice([2, 3, 4])
    return f"{lat:.{d}f}".rstrip("0").rstrip("."), f"{lon:.{d}f}".rstrip("0").rstrip(".")


PLACE_WORDS = ["bay", "dock", "gate", "room", "zone", "bed", "cell", "pad", "rack", "booth", "ward", "lab", "pen",
               "slot", "platform", "corridor", "hangar", "stall", "depot", "office"]
LETTERS = "ABCDEFGHJKLMNPRSTUVWXZ"


def _place(rng) -> str:
    r = rng.random()
    w = rng.choice(PLACE_WORDS)
    if r < 0.3:
        return f"{w} {rng.randint(1, 30)}"
    if r < 0.55:
        return f"{w} {rng.choice(LETTERS)}"
    if r < 0.75:
        return f"{rng.choice(LETTERS)}{rng.randint(1, 9)}"
    if r < 0.9:
        return f"{rng.choice(LETTERS)}-{rng.randint(10, 99)}"
    return f"{rng.choice(['north', 'south', 'east', 'west', 'upper', 'lower', 'main', 'back'])} {w}"


def _label(rng) -> str:
    return rng.choice(["red", "blue", "green", "yellow", "small", "large", "metal", "plastic", "glass", "ok",
                       "damaged", "urgent", "fragile", "cold", "heavy", "empty", "full", "left", "right"])


# --- skills --------------------------------------------------------------------------------------------

# moves to a stop: (skill, kind of stop)
MOVES_XY = [
    Sk(("MoveTo", "GoTo", "DriveTo", "NavigateTo", "GoToPoint", "MoveBase", "TravelTo"), (("x", "double"), ("y", "double")),
       ("go to ({0}, {1})", "drive to ({0}, {1})", "move to ({0}, {1})", "navigate to ({0},{1})", "reach ({0}, {1})")),
    Sk(("FlyTo", "GoToWaypoint", "FlyToWaypoint", "Navigate"), (("lat", "double"), ("lon", "double")),
       ("fly to ({0}, {1})", "fly to the waypoint ({0}, {1})", "head to ({0}, {1})")),
]
MOVES_PLACE = [
    Sk(("GoToLocation", "MoveToPlace", "NavigateToStation", "DriveToStation", "GoTo", "VisitPlace"),
       (("location", "string"),), ('go to "{0}"', 'drive to "{0}"', 'move to "{0}"', 'visit "{0}"', 'navigate to "{0}"')),
    Sk(("MoveToShelf", "GoToRack", "ApproachStation", "DockAt"), (("target", "string"),),
       ('move to "{0}"', 'go to "{0}"', 'approach "{0}"')),
]
MOVES_NUM = [  # (skill, noun)
    (Sk(("DriveTo", "GoToRow", "MoveToRow"), (("row", "int"),), ("drive to row {0}", "go to row {0}")), "row"),
    (Sk(("GoToBay", "DriveToBay", "VisitBay"), (("bay", "int"),), ("go to bay {0}", "drive to bay {0}")), "bay"),
    (Sk(("GoToAisle", "MoveToAisle"), (("aisle", "int"),), ("go to aisle {0}", "move to aisle {0}")), "aisle"),
    (Sk(("VisitBed", "GoToBed"), (("bed", "int"),), ("go to bed {0}", "visit bed {0}")), "bed"),
    (Sk(("GoToFloor", "RideToFloor"), (("floor", "int"),), ("go to floor {0}", "ride to floor {0}")), "floor"),
]

# an action done at a stop: (skill, value maker or None)
STOP_ACTIONS = [
    (Sk(("TakePhoto", "CapturePhoto", "TakePicture", "CaptureImage", "Snapshot"), (),
        ("take a photo", "take a picture", "capture an image", "take a snapshot")), None),
    (Sk(("ScanBarcode", "ScanTag", "ReadQRCode", "ScanCode"), (), ("scan the barcode", "scan the tag", "read the code")), None),
    (Sk(("Water", "Spray", "Irrigate"), (("liters", "double"),), ("water {0} liters", "spray {0} liters")),
     lambda rng: (rng.choice(["0.5", "1", "1.5", "2", "0.25", "3"]),)),
    (Sk(("Measure", "MeasureTemperature", "ReadSensor", "SampleAir"), (), ("measure the temperature", "read the sensor",
                                                                          "take a measurement")), None),
    (Sk(("Clean", "Vacuum", "Mop", "Sweep"), (("minutes", "int"),), ("clean for {0} minutes", "vacuum for {0} minutes")),
     lambda rng: (str(rng.choice([2, 3, 5, 10])),)),
    (Sk(("DropOff", "Deliver", "Unload", "HandOver"), (("item", "string"),), ('drop off "{0}"', 'deliver "{0}"',
                                                                            'hand over "{0}"')),
     lambda rng: (rng.choice(["parcel", "box", "tray", "sample", "meal", "kit"]) + " " + str(rng.randint(1, 40)),)),
    (Sk(("Inspect", "CheckValve", "InspectPanel", "Examine"), (), ("inspect it", "inspect the panel", "examine it")), None),
    (Sk(("Beep", "Announce", "Say"), (("text", "string"),), ('say "{0}"', 'announce "{0}"')),
     lambda rng: (rng.choice(["arrived", "hello", "checkpoint reached", "stand clear", "delivery"]),)),
]

# a condition checked at a stop or before a move; value makers for threshold ones
CONDITIONS = [
    (Sk(("SoilIsDry", "IsDry", "NeedsWater"), (), ("the soil is dry", "the plant needs water"), "Condition"), None),
    (Sk(("IsDirty", "FloorIsDirty", "NeedsCleaning"), (), ("the floor is dirty", "it is dirty"), "Condition"), None),
    (Sk(("IsOccupied", "SpotTaken", "PersonPresent"), (), ("someone is there", "the spot is taken"), "Condition"), None),
    (Sk(("DefectFound", "HasDefect", "IsDamaged"), (), ("a defect is found", "the part is damaged"), "Condition"), None),
    (Sk(("ItemPresent", "IsPackageThere", "ObjectDetected"), (), ("the item is there", "a package is detected"),
        "Condition"), None),
    (Sk(("IsDoorOpen", "DoorOpen", "GateOpen"), (), ("the door is open", "the gate is open"), "Condition"), None),
    (Sk(("IsPathClear", "PathFree", "NoObstacle"), (), ("the path is clear", "nothing blocks the way"), "Condition"), None),
]
THRESHOLD_CONDITIONS = [
    (Sk(("IsBatteryOk", "BatteryAbove", "CheckBattery", "IsChargeEnough"), (("min_percent", "int"),),
        ("the battery is above {0} percent", "the battery level is over {0}%", "at least {0} percent of charge is left"),
        "Condition"), lambda rng: (str(rng.choice([10, 15, 20, 25, 30, 35, 40])),)),
    (Sk(("SignalAbove", "IsSignalGood", "CheckSignal"), (("min_dbm", "int"),),
        ("the signal is above {0} dBm",), "Condition"), lambda rng: (str(rng.choice([-70, -80, -60, -75])),)),
    (Sk(("TankAbove", "HasWaterLeft", "CheckTank"), (("min_liters", "double"),),
        ("the tank holds more than {0} liters", "more than {0} liters are left in the tank"), "Condition"),
     lambda rng: (rng.choice(["0.5", "1", "2", "1.5", "5"]),)),
]
LABEL_CONDITIONS = [
    Sk(("IsColor", "ColorIs", "HasColor", "CheckColor"), (("color", "string"),), ('it is "{0}"', 'the item is "{0}"',
                                                                               'its colour is "{0}"'), "Condition"),
    Sk(("IsLabel", "TagIs", "CheckLabel"), (("label", "string"),), ('the label says "{0}"', 'it is tagged "{0}"'),
       "Condition"),
]
PLACE_ITEM = [
    Sk(("PlaceInBin", "DropInBin", "PutInBox", "SortInto"), (("bin", "string"),),
       ('place it in bin "{0}"', 'put it in "{0}"', 'drop it in bin "{0}"')),
    Sk(("MoveToConveyor", "SendToLane", "RouteTo"), (("lane", "string"),), ('send it to lane "{0}"', 'route it to "{0}"')),
]
ALTERNATIVES = [  # what to do otherwise / on failure / when the guard fails
    (Sk(("GoCharge", "GoToCharger", "Recharge", "Dock", "ReturnToDock"), (),
        ("go to the charger", "recharge", "dock", "return to the dock")), None),
    (Sk(("ReturnHome", "GoHome", "ReturnToBase", "Land", "Abort"), (), ("return home", "go back to base", "abort")), None),
    (Sk(("CallOperator", "CallForHelp", "RaiseAlarm", "NotifyStaff"), (), ("call the operator", "call for help",
                                                                          "raise an alarm", "notify the staff")), None),
    (Sk(("ReportMissing", "ReportFailure", "LogError", "MarkFailed"), (("target", "string"),),
        ('report "{0}" as missing', 'report a failure at "{0}"', 'mark "{0}" as failed')), "stop"),
    (Sk(("Wait", "Pause", "Hold"), (("seconds", "int"),), ("wait {0} seconds", "pause for {0} seconds")),
     lambda rng: (str(rng.choice([2, 3, 5, 10, 30])),)),
]
FIRST_LAST = [  # (first, last) pairs around a job
    (Sk(("TakeOff", "Launch", "Ascend"), (("altitude", "double"),), ("take off to {0} meters", "climb to {0} meters")),
     lambda rng: (str(rng.choice([5, 8, 10, 12, 15, 20, 30])),),
     Sk(("Land", "LandNow", "Descend"), (), ("land", "come down and land"))),
    (Sk(("Undock", "LeaveDock"), (), ("undock", "leave the dock")), None,
     Sk(("Dock", "ReturnToDock", "GoToDock"), (), ("dock again", "return to the dock"))),
    (Sk(("StartMower", "StartBlades", "PowerOn"), (), ("start the blades", "power on")), None,
     Sk(("StopMower", "StopBlades", "PowerOff"), (), ("stop the blades", "power off"))),
]
RETRY_JOBS = [  # a step that may fail, retried: (skill, value maker)
    (Sk(("ScanBarcode", "ReadTag", "Detect", "Localize"), (), ("scan the barcode", "read the tag", "detect it")), None),
    (Sk(("Grasp", "PickItem", "PickUp", "GrabObject"), (("object", "string"),), ('pick up "{0}"', 'grasp "{0}"')),
     lambda rng: (rng.choice(["cup", "bolt", "vial 3", "box A", "tool", "sample 7", "can"]),)),
    (Sk(("OpenDoor", "OpenGate", "PressElevatorButton"), (), ("open the door", "open the gate", "call the elevator")), None),
    (Sk(("Connect", "PlugIn", "Handshake"), (), ("connect to the station", "plug in")), None),
]
UNTIL_CONDS = [
    Sk(("AreaCovered", "IsMappingDone", "AllRowsDone", "LawnDone"), (), ("the area is covered", "the lawn is done",
                                                                      "the map is complete"), "Condition"),
    Sk(("PersonDetected", "IsHumanNear", "VisitorArrived"), (), ("a person is detected", "a visitor arrives"), "Condition"),
    Sk(("BinFull", "IsTrayFull", "ContainerFull"), (), ("the bin is full", "the tray is full"), "Condition"),
]
STEP_ACTIONS = [
    Sk(("MoveToNextLane", "NextStripe", "ComputeNextGoal", "NextFrontier"), (), ("move to the next lane",
                                                                              "go to the next stripe", "pick the next goal")),
    Sk(("PickNextItem", "GrabNext", "FetchNext"), (), ("pick the next item", "grab the next item")),
    Sk(("LookAround", "ScanArea", "RotateInPlace"), (), ("look around", "scan the area")),
]


class _Job:
    """One composed example being built: the nodes it uses (name -> (skill, category))."""

    def __init__(self, rng: random.Random):
        self.rng = rng
        self.nodes: dict[str, tuple[Sk, str]] = {}

    def name(self, sk: Sk) -> str:
        for n, (s, _) in self.nodes.items():
            if s is sk:
                return n
        free = [n for n in sk.names if n not in self.nodes]
        n = self.rng.choice(free) if free else sk.names[0] + str(len(self.nodes))
        self.nodes[n] = (sk, sk.category)
        return n

    def leaf(self, sk: Sk, vals: tuple = ()) -> tuple[str, str]:
        """(phrase, xml) of a leaf with these values."""
        n = self.name(sk)
        attrs = "".join(f" {p}={quoteattr(v)}" for (p, _), v in zip(sk.ports, vals))
        return self.rng.choice(sk.phrases).format(*vals), f"<{n}{attrs}/>"


def _seq(children: list[list[str]], tag: str = "Sequence", **attrs) -> list[str]:
    a = "".join(f" {k}={quoteattr(str(v))}" for k, v in attrs.items())
    body = [ln for c in children for ln in c]
    return [f"<{tag}{a}>"] + ["  " + ln for ln in body] + [f"</{tag}>"]


def _and(rng, parts: list[str]) -> str:
    if len(parts) == 1:
        return parts[0]
    return ", ".join(parts[:-1]) + rng.choice([" and ", ", and ", ", then "]) + parts[-1]


_N_WORDS = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 10: "ten"}


def _n(rng, n: int) -> str:
    return _N_WORDS[n] if n in _N_WORDS and rng.random() < 0.35 else str(n)


# --- the stop list, the core idiom ----------------------------------------------------------------------

def _stops(job: _Job, k: int):
    """(move skill, stop values list, stop phrase maker, short list text)."""
    rng = job.rng
    r = rng.random()
    if r < 0.45:
        sk = rng.choice(MOVES_XY)
        pts = []
        while len(pts) < k:
            p = _geo(rng) if sk.ports[0][0] == "lat" else (_dec(rng), _dec(rng))
            if p not in pts:
                pts.append(p)
        listed = _and(rng, [f"({a}, {b})" for a, b in pts])
        return sk, pts, listed, "point"
    if r < 0.75:
        sk = rng.choice(MOVES_PLACE)
        names = []
        while len(names) < k:
            p = _place(rng)
            if p not in names:
                names.append(p)
        listed = _and(rng, [f'"{p}"' for p in names])
        return sk, [(p,) for p in names], listed, rng.choice(["stop", "place", "location"])
    sk, noun = rng.choice(MOVES_NUM)
    start = rng.randint(1, 6)
    nums = list(range(start, start + k)) if rng.random() < 0.6 else sorted(rng.sample(range(1, 20), k))
    listed = _and(rng, [f"{noun} {x}" for x in nums]) if rng.random() < 0.5 else \
        f"{noun}s " + _and(rng, [str(x) for x in nums])
    return sk, [(str(x),) for x in nums], listed, noun


def _stop_job(job: _Job) -> tuple[str, list[str]]:
    """A list of stops with, at each: nothing, an action, a conditional action, or a guard before the move."""
    rng = job.rng
    k = rng.randint(2, 5)
    move, stops, listed, noun = _stops(job, k)
    kind = rng.choices(["plain", "action", "cond_action", "guard", "inline"], [1, 3, 3, 3, 2])[0]
    moves = [job.leaf(move, v) for v in stops]
    verb = rng.choice(["Visit", "Go to", "Drive to", "Move to"]) if move not in MOVES_XY[1:] else "Fly to"
    lead = f"{verb} {listed}"
    if kind == "plain":
        if rng.random() < 0.5:
            text = f"{verb} {listed}, in this order."
        else:
            text = _and(rng, [p for p, _ in moves]) + "."
        return text, _seq([[x] for _, x in moves])
    if kind in ("action", "inline"):
        ask, vmk = rng.choice(STOP_ACTIONS)
        vals = vmk(rng) if vmk else ()
        acts = [job.leaf(ask, vals) for _ in stops]
        per = [_seq([[mx], [ax]]) for (_, mx), (_, ax) in zip(moves, acts)]
        if kind == "inline":
            bits = []
            for i, ((mp, _), (ap, _)) in enumerate(zip(moves, acts)):
                ap2 = ap.replace("a photo", "another photo").replace("an image", "another image") if i else ap
                bits.append(f"{mp} and {ap2}")
            text = _and(rng, bits) + "."
        else:
            text = f"{lead}. " + rng.choice([f"At each {noun}, {acts[0][0]}.", f"{acts[0][0]} at every {noun}.",
                                              f"At every {noun} {acts[0][0]}."])
        return text, _seq(per)
    if kind == "cond_action":
        csk, _ = rng.choice(CONDITIONS)
        ask, vmk = rng.choice(STOP_ACTIONS)
        vals = vmk(rng) if vmk else ()
        cp, cx = job.leaf(csk)
        ap, ax = job.leaf(ask, vals)
        per = [_seq([[mx], _seq([_seq([[cx]], "Inverter"), [ax]], "Fallback")]) for _, mx in moves]
        text = f"{lead}. " + rng.choice([f"At each {noun}, if {cp}, {ap}.", f"At every {noun}, {ap} only if {cp}.",
                                          f"At each {noun}: if {cp}, {ap}; otherwise go on."])
        return text, _seq(per)
    # guard before each move, with an alternative when it does not hold
    tsk, tvm = rng.choice(THRESHOLD_CONDITIONS + [(c, None) for c, _ in CONDITIONS[5:]])
    cp, cx = job.leaf(tsk, tvm(rng) if tvm else ())
    alt, avm = rng.choice([a for a in ALTERNATIVES if a[1] != "stop"])
    ap, ax = job.leaf(alt, avm(rng) if avm else ())
    per = [_seq([_seq([[cx], [ax]], "Fallback"), [mx]]) for _, mx in moves]
    text = f"{lead}. " + rng.choice([f"Before each move check that {cp}, otherwise {ap}.",
                                      f"Before every move, make sure {cp}; if not, {ap}.",
                                      f"Each time, before moving, check that {cp}, otherwise {ap} first."])
    return text, _seq(per)


def _retry_job(job: _Job) -> tuple[str, list[str]]:
    """A step (after an optional move) with up to N attempts; if it still fails, an alternative."""
    rng = job.rng
    n = rng.choice([2, 3, 4, 5])
    rsk, rvm = rng.choice(RETRY_JOBS)
    rp, rx = job.leaf(rsk, rvm(rng) if rvm else ())
    parts, xs = [rp], [[rx]]
    place = None
    if rng.random() < 0.6:
        msk = rng.choice(MOVES_PLACE)
        place = _place(rng)
        mp, mx = job.leaf(msk, (place,))
        parts, xs = [mp, rp], [[mx], [rx]]
    inner = xs[0] if len(xs) == 1 else _seq(xs)
    retry = _seq([inner], "RetryUntilSuccessful", num_attempts=n)
    alt, avm = rng.choice(ALTERNATIVES)
    if avm == "stop":  # a report names the stop: without one, the attempts alone
        if not place:
            rng.choice(["station 2", "A3", "Bay 7"])  # a draw kept: the stage-7 records' data stays reproducible
            return _retry_plain(job, n, parts, retry)
        avals = (place,)
    else:
        avals = avm(rng) if avm else ()
    ap, ax = job.leaf(alt, avals)
    what = _and(rng, parts)
    text = rng.choice([f"{what}, with up to {_n(rng, n)} attempts. If it still fails, {ap}.",
                       f"{what}; try up to {_n(rng, n)} times, and if that fails, {ap}.",
                       f"{what} (at most {_n(rng, n)} attempts). On failure, {ap}."])
    return text, _seq([retry, [ax]], "Fallback")


def _retry_plain(job, n, parts, retry):
    """Up to N attempts with nothing to report (a report needs the stop the job was at)."""
    what = _and(job.rng, parts)
    return f"{what}, up to {_n(job.rng, n)} attempts.", retry


def _ifelse_job(job: _Job) -> tuple[str, list[str]]:
    """Optionally a first step, then if C (with the description's label) do A, otherwise B."""
    rng = job.rng
    pre = []
    text = ""
    if rng.random() < 0.7:
        ssk = rng.choice(STEP_ACTIONS)
        sp, sx = job.leaf(ssk)
        pre, text = [[sx]], f"{sp}. "
    csk = rng.choice(LABEL_CONDITIONS)
    label = _label(rng)
    cp, cx = job.leaf(csk, (label,))
    psk = rng.choice(PLACE_ITEM)
    a, b = _place(rng), _place(rng)
    while b == a:
        b = _place(rng)
    ap, ax = job.leaf(psk, (a,))
    bp, bx = job.leaf(psk, (b,))
    text += rng.choice([f"If {cp}, {ap}, otherwise {bp}.", f"If {cp} then {ap}; otherwise {bp}.",
                        f"When {cp}, {ap}; if not, {bp}."])
    if rng.random() < 0.5:
        branch = _seq([[cx], [ax], [bx]], "IfThenElse")
    else:
        branch = _seq([_seq([[cx], [ax]]), [bx]], "Fallback")
    return text, (_seq(pre + [branch]) if pre else branch)


def _until_job(job: _Job) -> tuple[str, list[str]]:
    rng = job.rng
    csk = rng.choice(UNTIL_CONDS)
    cp, cx = job.leaf(csk)
    ssk = rng.choice(STEP_ACTIONS)
    sp, sx = job.leaf(ssk)
    xs, parts = [[sx]], [sp]
    if rng.random() < 0.5:
        ask, vmk = rng.choice(STOP_ACTIONS)
        ap, ax = job.leaf(ask, vmk(rng) if vmk else ())
        xs.append([ax])
        parts.append(ap)
    text = rng.choice([f"Keep going until {cp}: {_and(rng, parts)}.", f"{_and(rng, parts)}, over and over, "
                       f"until {cp}.", f"Repeat until {cp}: {_and(rng, parts)}."])
    return text, _seq([_seq(xs + [[cx]])], "RetryUntilSuccessful", num_attempts=-1)


CORES = [(_stop_job, 5), (_retry_job, 2), (_ifelse_job, 1.5), (_until_job, 1)]


def _compose(rng: random.Random) -> tuple[str, list[str], _Job]:
    job = _Job(rng)
    core = rng.choices([c for c, _ in CORES], [w for _, w in CORES])[0]
    text, body = core(job)
    # around it: repeat N times, a first and last step, a recovery on failure
    if core is _stop_job and rng.random() < 0.3:
        n = rng.choice([2, 3, 4, 5, 6, 10])
        body = _seq([body], "Repeat", num_cycles=n)
        text = text.rstrip(".") + rng.choice([f", repeat {_n(rng, n)} times.", f". Repeat this {_n(rng, n)} times.",
                                              f". Do the whole round {_n(rng, n)} times (repeat)."])
    if core is _stop_job and rng.random() < 0.3:
        first, fvm, last = rng.choice(FIRST_LAST)
        fp, fx = job.leaf(first, fvm(rng) if fvm else ())
        lp, lx = job.leaf(last)
        body = _seq([[fx]] + (body[1:-1] and [[ln[2:] for ln in body[1:-1]]] if body[0] == "<Sequence>" else [body])
                    + [[lx]])
        text = f"{fp}. {text} Finally, {lp}."
    if core in (_stop_job, _until_job) and rng.random() < 0.25:
        alt, avm = rng.choice([a for a in ALTERNATIVES if a[1] != "stop"])
        ap, ax = job.leaf(alt, avm(rng) if avm else ())
        body = _seq([body, [ax]], "Fallback")
        text += " " + rng.choice([f"In case of failure, {ap}.", f"If anything fails, {ap}.", f"On failure, {ap}."])
    return text, body, job


def _actions_sentence(rng, names: list[str]) -> str:
    q = [f'"{n}"' for n in names]
    r = rng.random()
    if r < 0.45:
        return "The available actions are: " + ", ".join(q)
    if r < 0.75:
        return "Use " + (", ".join(q[:-1]) + " and " + q[-1] if len(q) > 1 else q[0]) + "."
    return "Actions: " + ", ".join(q)


_DISTRACTORS = [s for s, _ in STOP_ACTIONS] + [s for s, _ in CONDITIONS]


_SENTENCE_START = re.compile(r"(^|[.!?]\s+)([a-z])")


def _sentences(text: str) -> str:
    """Each sentence's first letter in upper case (str.capitalize would lower the rest, values included)."""
    return _SENTENCE_START.sub(lambda m: m.group(1) + m.group(2).upper(), text)


def composed_examples(n: int, seed: int = 0) -> list[dict]:
    """``n`` composed (description, palette, tree) examples; the same for a seed."""
    rng = random.Random(seed)
    out, seen, tries = [], set(), 0
    while len(out) < n and tries < n * 4:
        tries += 1
        text, body, job = _compose(rng)
        tree = wrap_tree(body)
        if (text, tree) in seen:
            continue
        seen.add((text, tree))
        models = [NodeModel(nm, cat, {p: PortModel(p, "input", t) for p, t in sk.ports}, DEFAULT_CHILDREN[cat],
                            source="synthetic") for nm, (sk, cat) in job.nodes.items()]
        for sk in rng.sample(_DISTRACTORS, rng.randint(0, 2)):
            nm = sk.names[0]
            if nm not in job.nodes and all(nm != m.name for m in models):
                models.append(NodeModel(nm, sk.category, {p: PortModel(p, "input", t) for p, t in sk.ports},
                                        DEFAULT_CHILDREN[sk.category], source="synthetic"))
        rng.shuffle(models)
        names = list(job.nodes)
        rng.shuffle(names)
        desc = _sentences(text) + " " + _actions_sentence(rng, names)
        pal = palette_xml(models)
        _doc, diags = check_text(tree, Palette(models=models))  # every tree loads against its palette
        if any(d.severity == 1 for d in diags):
            continue
        out.append({"description": desc, "palette": pal, "tree": tree, "source": "composed"})
    return out
