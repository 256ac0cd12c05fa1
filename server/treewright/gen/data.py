"""Training data: description/tree pairs in the generation prompt's format.

Two sources:
- ``synthetic_examples``: short pairs built from random palettes and tree patterns
  (sequence, fallback, guard, retry, repeat, loop-until, timeout, recovery, parallel,
  skip-on-failure), the idea of BTGenBot-2's palette-driven data at a small scale.
  Node names vary in spelling (MoveTo/GoTo/navigateTo, ...) and the description
  sometimes names them in another case, so the model learns to copy the palette.
- ``btgenbot_examples``: the BTGenBot set (v3 trees) migrated to v4 with the
  project's fixer (treewright.fix.fix_all), the palette inferred from each tree.

Every example is a dict {description, palette (TreeNodesModel XML), tree, source}.
The nine evaluation tasks are kept out: ``is_eval_leak`` rejects any example
whose description shares a long word sequence with a task text or whose tree
equals (whitespace aside) a task's example or reference tree.
"""
from __future__ import annotations

import hashlib
import json
import random
import re
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from .. import MODELS, ROOT, TASKS
from ..atomic import open_for_write
from ..bt.document import Document, element_children, node_type
from ..bt.palette import builtins
from ..check import check_text
from ..fix import fix_all
from ..bt.palette import NodeModel, Palette, PortModel, DEFAULT_CHILDREN
from ..bt.palette import resolve as resolve_palette
from ..taskdir import TaskError, read_task_json

BTGENBOT_DATA = MODELS / "data" / "btgenbot"  # shipped copies, with SOURCE.md and LICENSE
EVAL_PROMPTS = BTGENBOT_DATA / "derived" / "eval_task_prompts.json"
BTGENBOT_SET = BTGENBOT_DATA / "dataset" / "bt_dataset.json"


# --- skills: node name spellings, ports, value makers, phrases ---------------------------

@dataclass
class Skill:
    names: tuple[str, ...]
    category: str  # Action | Condition
    ports: tuple[tuple[str, str], ...]  # (port name, type)
    values: str  # key into VALUE_MAKERS
    phrases: tuple[str, ...]  # with {0}, {1} for the value words
    noun: str = ""


PLACES = ["kitchen", "charging dock", "door", "table", "shelf", "Station B", "Station E", "Room 3", "lab",
          "entrance", "warehouse", "loading bay", "garage", "office", "hallway", "bin", "counter", "Zone 2",
          "Dock 1", "workbench", "conveyor", "storage area", "Station F", "Point K", "tray", "bedroom"]
ITEMS = ["box", "cup", "bottle", "screw", "red cube", "blue ball", "package", "tool", "apple", "bolt",
         "Part X", "Part Y", "sample", "can", "book", "key", "green block", "sensor", "Widget 7", "plate"]
WORDS = ["hello", "task complete", "please step aside", "starting now", "battery low", "goodbye",
         "ready", "done", "warning", "welcome", "follow me", "error detected"]
BUTTONS = ["Button X", "Button Y", "Button 1", "Button 2", "Start", "Stop", "Reset", "Button Q", "Enter"]


def _coord(rng):
    return str(rng.randint(-9, 14))


VALUE_MAKERS = {
    "xy": lambda rng: ((_coord(rng), _coord(rng)), None),
    "place": lambda rng: ((rng.choice(PLACES),), None),
    "item": lambda rng: ((rng.choice(ITEMS),), None),
    "item_place": lambda rng: ((rng.choice(ITEMS), rng.choice(PLACES)), None),
    "text": lambda rng: ((rng.choice(WORDS),), None),
    "button": lambda rng: ((rng.choice(BUTTONS),), None),
    "angle": lambda rng: ((str(rng.choice([45, 90, 180, 270, 30, 120])),), None),
    "none": lambda rng: ((), None),
}

SKILLS = [
    Skill(("MoveTo", "GoTo", "NavigateTo", "MoveToPose", "Navigate"), "Action", (("x", "double"), ("y", "double")),
          "xy", ("move to ({0},{1})", "go to ({0}, {1})", "navigate to the point ({0},{1})", "reach ({0},{1})")),
    Skill(("MoveTo", "GoToLocation", "NavigateToPlace", "MoveToLocation"), "Action", (("location", "string"),),
          "place", ("move to the {0}", "go to \"{0}\"", "navigate to the {0}", "drive to the {0}")),
    Skill(("Pick", "PickObject", "Grasp", "PickUp"), "Action", (("item", "string"),), "item",
          ("pick the {0}", "pick up the {0}", "grasp the {0}", "grab the {0}")),
    Skill(("Place", "PlaceObject", "Drop", "PutDown"), "Action", (("item", "string"), ("location", "string")),
          "item_place", ("place the {0} on the {1}", "put the {0} on the {1}", "drop the {0} at the {1}")),
    Skill(("Say", "Speak", "TextToSpeech", "Announce"), "Action", (("message", "string"),), "text",
          ("say \"{0}\"", "announce \"{0}\"", "speak the message \"{0}\"")),
    Skill(("PressButton", "Push", "PushButton"), "Action", (("label", "string"),), "button",
          ("press \"{0}\"", "push the button labelled \"{0}\"", "press the button \"{0}\"")),
    Skill(("Rotate", "Turn", "Spin"), "Action", (("angle", "double"),), "angle",
          ("rotate by {0} degrees", "turn {0} degrees", "spin {0} degrees")),
    Skill(("OpenGripper", "ReleaseGripper"), "Action", (), "none", ("open the gripper", "release the gripper")),
    Skill(("CloseGripper", "ClampGripper"), "Action", (), "none", ("close the gripper", "clamp the gripper")),
    Skill(("Dock", "GoToDock", "ReturnToDock"), "Action", (), "none", ("dock", "return to the dock")),
    Skill(("Charge", "ChargeBattery", "Recharge"), "Action", (), "none", ("charge the battery", "recharge")),
    Skill(("ScanArea", "Scan", "LookAround"), "Action", (), "none", ("scan the area", "look around")),
    Skill(("TakePicture", "CapturePhoto", "TakeSnapshot"), "Action", (), "none",
          ("take a picture", "capture a photo")),
    Skill(("OpenDoor", "PushDoor"), "Action", (), "none", ("open the door", "push the door open")),
    Skill(("RaiseArm", "LiftArm", "ExtendArm"), "Action", (), "none", ("raise the arm", "lift the arm")),
    Skill(("HomeArm", "ParkArm", "ArmToHome"), "Action", (), "none",
          ("move the arm to its home pose", "park the arm")),
    Skill(("ComputeNextGoal", "SelectNextWaypoint", "PickNextTarget"), "Action", (), "none",
          ("compute the next goal", "select the next waypoint")),
    Skill(("FollowWaypoint", "DriveToGoal", "GoToGoal"), "Action", (), "none",
          ("drive to that goal", "go to the selected goal")),
    Skill(("Inspect", "InspectObject", "Examine"), "Action", (("target", "string"),), "item",
          ("inspect the {0}", "examine the {0}")),
    Skill(("IsBatteryLow", "BatteryLow", "CheckBatteryLow"), "Condition", (), "none",
          ("the battery is low",), noun="battery low"),
    Skill(("IsDoorOpen", "DoorOpen", "CheckDoorOpen"), "Condition", (), "none",
          ("the door is open",), noun="door open"),
    Skill(("IsPathClear", "PathClear", "CheckPathFree"), "Condition", (), "none",
          ("the path is clear",), noun="path clear"),
    Skill(("ObjectDetected", "IsObjectVisible", "DetectObject"), "Condition", (("item", "string"),), "item",
          ("the {0} is detected", "the {0} is visible"), noun="object detected"),
    Skill(("IsHolding", "HasObject", "IsGrasped"), "Condition", (), "none",
          ("the robot holds an object", "an object is grasped"), noun="holding"),
    Skill(("GoalReached", "IsAtGoal", "ArrivedAtGoal"), "Condition", (), "none",
          ("the goal is reached",), noun="goal reached"),
    Skill(("AreaCovered", "IsMappingDone", "MapComplete"), "Condition", (), "none",
          ("the whole area is covered", "the map is complete"), noun="area covered"),
    Skill(("IsHumanNear", "PersonDetected", "HumanClose"), "Condition", (), "none",
          ("a person is nearby", "a human is close"), noun="human near"),
]

ROBOTS = ["mobile robot", "robot", "service robot", "mobile manipulator", "robot arm", "delivery robot",
          "rover", "warehouse robot", "humanoid"]
OPENINGS = [
    "The behavior tree makes a {robot} {what}.",
    "A {robot} has to {what}.",
    "The {robot} must {what}.",
    "This behavior tree controls a {robot}: it should {what}.",
    "Task for a {robot}: {what}.",
    "The tree describes how a {robot} will {what}.",
]


@dataclass
class Leaf:
    skill: Skill
    name: str
    values: tuple

    def xml(self) -> str:
        attrs = "".join(f" {p}={quoteattr(v)}" for (p, _), v in zip(self.skill.ports, self.values))
        return f"<{self.name}{attrs}/>"

    def phrase(self, rng) -> str:
        return rng.choice(self.skill.phrases).format(*self.values)


def _indent(lines: list[str], n: int = 1) -> list[str]:
    return ["  " * n + ln for ln in lines]


class _Builder:
    """Builds one (description, tree lines) pair from a random palette of skills."""

    def _init(self, rng: random.Random):
        self.rng = rng
        rng_sk = rng.sample(SKILLS, len(SKILLS))
        self.names: dict[int, str] = {}
        self.actions = [s for s in rng_sk if s.category == "Action"]
        self.conds = [s for s in rng_sk if s.category == "Condition"]
        self.used: dict[str, Skill] = {}

    def name_of(self, sk: Skill) -> str:
        k = id(sk)
        if k not in self.names:
            n = self.rng.choice(sk.names)
            while n in self.used and self.used[n] is not sk:
                n = n + "Node"
            self.names[k] = n
            self.used[n] = sk
        return self.names[k]

    def leaf(self, sk: Skill | None = None, kind: str = "Action") -> Leaf:
        rng = self.rng
        if sk is None:
            pool = self.actions if kind == "Action" else self.conds
            # reuse a few skills often: real tasks repeat the same action
            sk = pool[min(int(rng.expovariate(0.6)), len(pool) - 1)]
        vals, _ = VALUE_MAKERS[sk.values](rng)
        return Leaf(sk, self.name_of(sk), vals)

    # each pattern returns (phrase, xml lines)
    def p_action(self):
        lf = self.leaf()
        return lf.phrase(self.rng), [lf.xml()]

    def p_seq_actions(self, k=None):
        k = k or self.rng.randint(2, 4)
        leaves = [self.leaf() for _ in range(k)]
        phrases = [lf.phrase(self.rng) for lf in leaves]
        return _join(phrases, self.rng), ["<Sequence>"] + _indent([lf.xml() for lf in leaves]) + ["</Sequence>"]

    def p_guard(self):
        c, a = self.leaf(kind="Condition"), self.leaf()
        if self.rng.random() < 0.5:
            tag, ph = "Sequence", f"if {c.phrase(self.rng)}, {a.phrase(self.rng)}"
        else:
            tag, ph = "ReactiveSequence", f"{a.phrase(self.rng)} as long as {c.phrase(self.rng)}"
        return ph, [f"<{tag}>"] + _indent([c.xml(), a.xml()]) + [f"</{tag}>"]

    def p_fallback(self):
        a, b = self.leaf(), self.leaf()
        ph = self.rng.choice(["try to {a}; if that fails, {b}", "{a}, or else {b}", "{a}; when this fails, {b} instead"])
        return ph.format(a=a.phrase(self.rng), b=b.phrase(self.rng)), ["<Fallback>"] + _indent([a.xml(), b.xml()]) + ["</Fallback>"]

    def p_check_or_do(self):
        c, a = self.leaf(kind="Condition"), self.leaf()
        ph = f"make sure that {c.phrase(self.rng)}: if not, {a.phrase(self.rng)}"
        return ph, ["<Fallback>"] + _indent([c.xml(), a.xml()]) + ["</Fallback>"]

    def p_not(self):
        c, a = self.leaf(kind="Condition"), self.leaf()
        ph = f"{a.phrase(self.rng)} only when it is not true that {c.phrase(self.rng)}"
        return ph, ["<Sequence>"] + _indent(["<Inverter>"] + _indent([c.xml()]) + ["</Inverter>", a.xml()]) + ["</Sequence>"]

    def p_retry(self):
        n = self.rng.choice([2, 3, 4, 5, 10])
        ph, inner = self.p_action() if self.rng.random() < 0.6 else self.p_seq_actions(2)
        ph = self.rng.choice(["{p}, retrying up to {n} times", "{p}; if it fails, try again, at most {n} attempts"]).format(p=ph, n=n)
        return ph, [f'<RetryUntilSuccessful num_attempts="{n}">'] + _indent(inner) + ["</RetryUntilSuccessful>"]

    def p_repeat(self):
        n = self.rng.choice([2, 3, 4, 5, 6])
        ph, inner = self.p_seq_actions(self.rng.randint(1, 3)) if self.rng.random() < 0.7 else self.p_action()
        ph = self.rng.choice(["{p}, and repeat this {n} times", "repeat {n} times: {p}"]).format(p=ph, n=n)
        return ph, [f'<Repeat num_cycles="{n}">'] + _indent(inner) + ["</Repeat>"]

    def p_until(self):
        c = self.leaf(kind="Condition")
        leaves = [self.leaf() for _ in range(self.rng.randint(1, 2))]
        body = [lf.xml() for lf in leaves] + [c.xml()]
        ph = f"keep doing this until {c.phrase(self.rng)}: {_join([lf.phrase(self.rng) for lf in leaves], self.rng)}"
        return ph, ['<RetryUntilSuccessful num_attempts="-1">'] + _indent(["<Sequence>"] + _indent(body) + ["</Sequence>"]) + ["</RetryUntilSuccessful>"]

    def p_timeout(self):
        ms = self.rng.choice([1000, 2000, 5000, 10000, 30000])
        ph, inner = self.p_action()
        return f"{ph}, giving up after {ms // 1000} seconds", [f'<Timeout msec="{ms}">'] + _indent(inner) + ["</Timeout>"]

    def p_skip(self):
        ph, inner = self.p_action()
        return f"{ph} (if this fails, just continue)", ["<ForceSuccess>"] + _indent(inner) + ["</ForceSuccess>"]

    def p_parallel(self):
        a, b = self.leaf(), self.leaf()
        ph = f"{a.phrase(self.rng)} while at the same time {b.phrase(self.rng)}"
        return ph, ['<Parallel success_count="2" failure_count="1">'] + _indent([a.xml(), b.xml()]) + ["</Parallel>"]

    def p_wait(self):
        ms = self.rng.choice([500, 1000, 2000, 3000])
        return f"wait {ms / 1000:g} seconds", [f'<Sleep msec="{ms}"/>']

    def p_ifelse(self):
        c, a, b = self.leaf(kind="Condition"), self.leaf(), self.leaf()
        ph = self.rng.choice(["if {c}, {a}, otherwise {b}", "if {c} then {a}; otherwise {b}",
                              "{a} if {c}, otherwise {b}", "when {c}, {a}; else {b}"])
        ph = ph.format(c=c.phrase(self.rng), a=a.phrase(self.rng), b=b.phrase(self.rng))
        if self.rng.random() < 0.5:
            return ph, ["<IfThenElse>"] + _indent([c.xml(), a.xml(), b.xml()]) + ["</IfThenElse>"]
        return ph, (["<Fallback>"] + _indent(["<Sequence>"] + _indent([c.xml(), a.xml()]) + ["</Sequence>", b.xml()])
                    + ["</Fallback>"])

    def p_attempts(self):
        n = self.rng.choice([2, 3, 4, 5, 6, 7, 8, 10])
        ph, inner = self.p_action() if self.rng.random() < 0.6 else self.p_seq_actions(2)
        nw = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 10: "ten"}[n]
        w = nw if self.rng.random() < 0.4 else str(n)
        ph = self.rng.choice(["{p}, up to {n} attempts", "try to {p} up to {n} times", "{p} (at most {n} tries)",
                              "{p}; retry on failure, {n} attempts at most"]).format(p=ph, n=w)
        return ph, [f'<RetryUntilSuccessful num_attempts="{n}">'] + _indent(inner) + ["</RetryUntilSuccessful>"]

    def p_on_failure(self):
        ph, main = self.p_seq_actions(self.rng.randint(2, 3))
        r = self.leaf()
        rp = self.rng.choice(["{m}; in case of failure, {r}", "{m}. If anything fails, {r}", "{m}; on failure {r}"])
        return rp.format(m=ph, r=r.phrase(self.rng)), ["<Fallback>"] + _indent(main + [r.xml()]) + ["</Fallback>"]

    def p_interrupt(self):
        c, a, b = self.leaf(kind="Condition"), self.leaf(), self.leaf()
        ph = self.rng.choice(["{a}, but whenever {c}, {b} instead", "{a}; if at any moment {c}, stop and {b}"])
        ph = ph.format(a=a.phrase(self.rng), c=c.phrase(self.rng), b=b.phrase(self.rng))
        return ph, (["<ReactiveFallback>"] + _indent(["<Sequence>"] + _indent([c.xml(), b.xml()]) + ["</Sequence>", a.xml()])
                    + ["</ReactiveFallback>"])

    #: the first adapter's patterns (its data must stay reproducible from its record)
    PATTERNS_V1 = ["p_action"] * 6 + ["p_guard", "p_fallback", "p_check_or_do", "p_not", "p_retry", "p_repeat",
                                      "p_until", "p_timeout", "p_skip", "p_parallel", "p_wait", "p_seq_actions"]
    #: with the data engine's idioms: if/otherwise, up to N attempts, in case of failure, interrupts
    PATTERNS = PATTERNS_V1 + ["p_ifelse", "p_attempts", "p_on_failure", "p_interrupt", "p_until", "p_repeat"]

    def __init__(self, rng: random.Random, patterns: list[str] | None = None):
        self._init(rng)
        self.patterns = patterns or self.PATTERNS_V1

    def example(self) -> tuple[str, list[str], list[Skill]]:
        rng = self.rng
        shape = rng.random()
        robot = rng.choice(ROBOTS)
        if shape < 0.35:  # a visit list: one skill repeated
            sk = rng.choice([s for s in self.actions if s.ports] or self.actions)
            k = rng.randint(2, 5)
            leaves = [self.leaf(sk) for _ in range(k)]
            body_lines = ["<Sequence>"] + _indent([lf.xml() for lf in leaves]) + ["</Sequence>"]
            what = _join([lf.phrase(rng) for lf in leaves], rng)
            if rng.random() < 0.3:
                extra_ph, extra = getattr(self, rng.choice(["p_retry", "p_guard", "p_fallback", "p_action"]))()
                body_lines = ["<Sequence>"] + _indent(body_lines[1:-1] + extra) + ["</Sequence>"]
                what = what + ", then " + extra_ph
        elif shape < 0.5:  # recovery: main sequence, fallback sequence
            main_ph, main = self.p_seq_actions(rng.randint(2, 3))
            rec_ph, rec = self.p_action() if rng.random() < 0.5 else self.p_seq_actions(2)
            what = f"{main_ph}; if any of these steps fails, {rec_ph}"
            body_lines = ["<Fallback>"] + _indent(main + rec) + ["</Fallback>"]
        else:
            k = rng.choice([1, 2, 2, 3, 3, 4])
            steps = [getattr(self, rng.choice(self.patterns))() for _ in range(k)]
            if k == 1:
                what, body_lines = steps[0]
                if body_lines[0].endswith("/>"):
                    body_lines = ["<Sequence>"] + _indent(body_lines) + ["</Sequence>"]
            else:
                what = _steps_text([s[0] for s in steps], rng)
                inner = [ln for _, lines in steps for ln in lines]
                body_lines = ["<Sequence>"] + _indent(inner) + ["</Sequence>"]
        desc = rng.choice(OPENINGS).format(robot=robot, what=what)
        return desc, body_lines, list(self.used.values())


def _join(phrases: list[str], rng) -> str:
    if len(phrases) == 1:
        return phrases[0]
    sep = rng.choice([", then ", ", ", "; then "])
    return sep.join(phrases[:-1]) + rng.choice([" and finally ", ", then ", " and "]) + phrases[-1]


def _steps_text(phrases: list[str], rng) -> str:
    words = ["first", "then", "next", "after that", "finally"]
    out = []
    for i, p in enumerate(phrases):
        w = words[0] if i == 0 else (words[-1] if i == len(phrases) - 1 else rng.choice(words[1:4]))
        out.append(f"{w} {p}" if i == 0 else f"{w} {p}")
    return "; ".join(out)


def palette_xml(models: list[NodeModel]) -> str:
    lines = ['<root BTCPP_format="4">', "  <TreeNodesModel>"]
    for m in models:
        if not m.ports:
            lines.append(f"    <{m.category} ID={quoteattr(m.name)}/>")
            continue
        lines.append(f"    <{m.category} ID={quoteattr(m.name)}>")
        for p in m.ports.values():
            tag = {"input": "input_port", "output": "output_port", "inout": "inout_port"}[p.direction]
            t = f" type={quoteattr(p.type)}" if p.type else ""
            lines.append(f"      <{tag} name={quoteattr(p.name)}{t}/>")
        lines.append(f"    </{m.category}>")
    lines += ["  </TreeNodesModel>", "</root>"]
    return "\n".join(lines)


def wrap_tree(body_lines: list[str], tree_id: str = "MainTree") -> str:
    return "\n".join(['<root BTCPP_format="4" main_tree_to_execute="%s">' % tree_id, f'  <BehaviorTree ID="{tree_id}">']
                     + _indent(body_lines, 2) + ["  </BehaviorTree>", "</root>"])


def _case_variant(name: str, rng) -> str:
    r = rng.random()
    if r < 0.3:
        return name[0].lower() + name[1:]
    return name


def synthetic_examples(n: int, seed: int = 0, extended: bool = False) -> list[dict]:
    """n palette-driven pairs; ``extended`` adds the data engine's patterns (if/otherwise, up to N
    attempts, in case of failure, interrupts) to the first adapter's."""
    rng = random.Random(seed)
    patterns = _Builder.PATTERNS if extended else _Builder.PATTERNS_V1
    out, seen = [], set()
    tries = 0
    while len(out) < n and tries < n * 5:
        tries += 1
        b = _Builder(rng, patterns)
        desc, body, used = b.example()
        tree = wrap_tree(body)
        key = (desc, tree)
        if key in seen:
            continue
        seen.add(key)
        names = [nm for nm, sk in b.used.items()]
        models = [NodeModel(nm, sk.category, {p: PortModel(p, "input", t) for p, t in sk.ports},
                            DEFAULT_CHILDREN[sk.category], source="synthetic") for nm, sk in b.used.items()]
        # 0-2 distractor nodes the tree does not use
        for sk in rng.sample(SKILLS, rng.randint(0, 2)):
            nm = rng.choice(sk.names)
            if nm not in names:
                names.append(nm)
                models.append(NodeModel(nm, sk.category, {p: PortModel(p, "input", t) for p, t in sk.ports},
                                        DEFAULT_CHILDREN[sk.category], source="synthetic"))
        rng.shuffle(models)
        if rng.random() < 0.5:  # the paper's way of naming the actions in the text
            acts = [m.name for m in models if m.category == "Action"]
            desc += " The available actions are: " + ", ".join(f'"{_case_variant(a, rng)}"' for a in acts)
        out.append({"description": desc, "palette": palette_xml(models), "tree": tree, "source": "synthetic"})
    return out


# --- BTGenBot set, migrated ---------------------------------------------------------------

NAV2_PALETTE = ROOT / "test" / "data" / "nav2" / "nav2_tree_nodes.xml"  # shipped copy, with SOURCE.md and LICENSE


def infer_models(text: str, known: Palette | None = None) -> list[NodeModel]:
    """Palette of the non-built-in nodes a tree uses: models from ``known`` (e.g.
    Nav2's) and the tree's own TreeNodesModel where they name the node, else
    inferred from the element (category from the explicit tag or the child count,
    ports from its attributes). v3 built-in names count as built-in."""

    doc = Document(text)
    if doc.root is None:
        return []
    builtin_names = set(builtins("4")) | set(builtins("3"))
    found: dict[str, NodeModel] = {m.name: m for m in doc.palette.user.values()}
    for tree in doc.tree_elements:
        for el in tree.iter():
            if not isinstance(el.tag, str) or el is tree:
                continue
            nt = node_type(el)
            if not nt or nt in builtin_names or nt in found:
                continue
            if known is not None and nt in known.user:
                found[nt] = known.user[nt]
                continue
            kids = element_children(el)
            if el.tag in ("Action", "Condition", "Control", "Decorator"):
                cat = el.tag
            else:
                cat = "Control" if len(kids) > 1 else ("Decorator" if kids else "Action")
            ports = {a: PortModel(a, "input") for a in el.attrib if a not in ("ID", "name") and not a.startswith("_")}
            found[nt] = NodeModel(nt, cat, ports, DEFAULT_CHILDREN[cat], source="inferred")
    return list(found.values())


def btgenbot_examples(max_chars: int = 1400, path: Path = BTGENBOT_SET) -> tuple[list[dict], dict]:
    """The BTGenBot set's trees migrated to v4 with fix_all (safe profile: the v3->v4
    migration and the obvious renames), each with the palette its nodes need
    (Nav2's models where they apply, else inferred). Trees still with errors after
    migration, or longer than ``max_chars``, are left out. Returns (examples, stats)."""

    nav2 = resolve_palette([NAV2_PALETTE])[0] if NAV2_PALETTE.is_file() else None
    data = json.loads(Path(path).read_text())
    out, stats = [], {"total": len(data), "too_long": 0, "errors_left": 0, "kept": 0}
    for i, d in enumerate(data):
        src = re.sub(r"<!--.*?-->[ \t]*\n?", "", d["output"], flags=re.S)
        src = re.sub(r"^\s*<\?xml[^>]*\?>\s*", "", src).strip()
        if len(src) > max_chars:
            stats["too_long"] += 1
            continue
        pal = Palette("4", infer_models(src, nav2))
        res = fix_all(src, pal, profile="safe")
        text = res.text.strip()
        models = infer_models(text, nav2)
        pal = Palette("4", models)
        _, diags = check_text(text, pal)
        if any(int(dg.severity) == 1 for dg in diags):
            stats["errors_left"] += 1
            continue
        leaf_models = [m for m in models if m.category in ("Action", "Condition")]
        out.append({"description": d["input"].strip(), "palette": palette_xml(models),
                    "tree": text, "source": f"btgenbot:{i}", "n_leaf_models": len(leaf_models)})
    stats["kept"] = len(out)
    return out, stats


# --- keeping the evaluation tasks out -------------------------------------------------------

def _norm_xml(s: str) -> str:
    return re.sub(r"\s+", "", s or "").lower()


def _ngrams(text: str, n: int = 8) -> set[tuple[str, ...]]:
    w = re.findall(r"[a-z0-9]+", text.lower())
    return {tuple(w[i:i + n]) for i in range(len(w) - n + 1)}


def eval_texts() -> tuple[list[str], list[str]]:
    """(texts, trees) of the nine evaluation tasks: tasks/<id>/ where present, else the paper JSON."""
    texts, trees = [], []
    if EVAL_PROMPTS.is_file():
        d = json.loads(EVAL_PROMPTS.read_text())
        for t in d["tasks"]:
            texts += [t["zero_shot_task"], t["one_shot_task"], t["one_shot_example_description"]]
            trees.append(t["one_shot_example_bt"])
    if TASKS.is_dir():
        for td in TASKS.iterdir():
            tj = td / "task.json"
            if tj.is_file():
                try:
                    j = read_task_json(tj, td.name)
                except TaskError:
                    continue
                texts += [j.get(k, "") for k in ("zero_shot_task", "one_shot_task", "one_shot_example_description")]
                for f in ("example.xml", "reference.xml"):
                    if (td / f).is_file():
                        trees.append((td / f).read_text())
    return [t for t in texts if t], trees


_ACTIONS_SENTENCE = re.compile(r"(the available actions are|available actions|use the actions|nodes you can use)\s*:?\s*"
                               r"(\"[^\"]*\"[\s,.]*)+", re.I)


def _task_words(text: str) -> str:
    """A description without its list of action names: that list is the palette (which every variant of
    a world shares), not the task's own text."""
    return _ACTIONS_SENTENCE.sub(" ", text or "")


class LeakGuard:
    """Keeps the nine evaluation tasks out: an example leaks when its description shares an 8-word
    sequence with a task text (the sentence listing the available actions left out on both sides) or its
    tree equals a task's example or reference tree."""

    def __init__(self):
        texts, trees = eval_texts()
        self.grams = set().union(*[_ngrams(_task_words(t)) for t in texts]) if texts else set()
        self.trees = {_norm_xml(t) for t in trees}
        self.trees |= {_norm_xml(_body(t)) for t in trees}

    def leaks(self, ex: dict) -> bool:
        if _ngrams(_task_words(ex["description"])) & self.grams:
            return True
        return _norm_xml(ex["tree"]) in self.trees or _norm_xml(_body(ex["tree"])) in self.trees


def _body(tree: str) -> str:
    m = re.search(r"<BehaviorTree[^>]*>(.*)</BehaviorTree>", tree or "", re.S)
    return m.group(1) if m else tree


def build_dataset(n_synthetic: int, seed: int = 0, btgenbot: bool = True, max_chars: int = 1400) -> tuple[list[dict], dict]:
    guard = LeakGuard()
    syn = synthetic_examples(n_synthetic, seed)
    stats = {"synthetic": len(syn)}
    exs = list(syn)
    if btgenbot and BTGENBOT_SET.is_file():
        bg, bstats = btgenbot_examples(max_chars)
        stats["btgenbot"] = bstats
        exs += bg
    kept = [e for e in exs if not guard.leaks(e)]
    stats["removed_as_eval_leak"] = len(exs) - len(kept)
    random.Random(seed).shuffle(kept)
    stats["total"] = len(kept)
    return kept, stats


def data_hash(examples: list[dict]) -> str:
    h = hashlib.sha256()
    for e in examples:
        h.update(json.dumps([e["description"], e["palette"], e["tree"]], ensure_ascii=False).encode())
    return h.hexdigest()


def pairs_hash(examples: list[dict]) -> str:
    """Hash of the (description, tree) pairs alone, in order: what a rebuild must reproduce."""
    h = hashlib.sha256()
    for e in examples:
        h.update(json.dumps([e["description"], e["tree"]], ensure_ascii=False).encode())
    return h.hexdigest()


def pairs_set_hash(examples: list[dict]) -> str:
    """Order-independent hash of the (description, tree) pairs."""
    h = hashlib.sha256()
    for j in sorted(json.dumps([e["description"], e["tree"]], ensure_ascii=False) for e in examples):
        h.update(j.encode())
    return h.hexdigest()


def write_jsonl(examples: list[dict], path: Path) -> None:

    path.parent.mkdir(parents=True, exist_ok=True)
    with open_for_write(path, "w", encoding="utf-8") as fh:
        for e in examples:
            fh.write(json.dumps(e, ensure_ascii=False) + "\n")


def read_jsonl(path: Path) -> list[dict]:
    out = []
    with open(path, encoding="utf-8") as fh:
        for i, line in enumerate(fh, 1):
            line = line.strip()
            if not line:
                continue
            try:
                e = json.loads(line)
            except ValueError as ex:
                raise ValueError(f"{path}:{i}: not JSON: {ex}") from ex
            for k in ("description", "tree"):
                if k not in e:
                    raise ValueError(f"{path}:{i}: missing {k!r}")
            out.append(e)
    return out
