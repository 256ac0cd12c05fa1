"""The data engine: (description, palette, tree) triples for training, built from the idioms robot
trees are made of, each with many phrasings and random values, every tree checked by the validator.

Two kinds of example:

- **World idioms** (``WORLD_FAMILIES``): idioms that a simulation world can judge. Each example is
  also a *task variant* (a task.json with the example's own locations, readings, threshold, labels,
  stations, items, observation limit), so ``verify_variants`` can simulate the tree in PyBullet and
  only trees that do the job are trained on. The families: a visit list, visits ordered by a rule over
  readings, skipping unreachable stops, an action at every stop, explore until done, search until
  found then approach, observe-and-estimate up to N times with a fallback to rest, a button sequence
  with a periodic check, a multi-station job with a recovery branch.
- **Palette idioms** (``data.synthetic_examples`` plus ``palette_idioms`` here): random palettes
  (names, casing, ports, categories) with retry N, repeat N, if/otherwise, until, in case of failure,
  reactive interrupts, timeouts, parallel monitors; the structure follows the words.

Descriptions come in the paper's long style and in a short comment style ("Drive to (2, 1), then to
(7, 4), and finish at (3, 10)."). Values in the tree are exactly those of the description.

The nine evaluation tasks stay out: ``data.LeakGuard`` drops any example sharing an 8-word sequence
with a task text or equal to a task tree, and the engine never uses the tasks' own value lists
(``_TASK_VALUES``). ``build`` is deterministic for a seed; its statistics go into the training record.
"""
from __future__ import annotations

import copy
import json
import random
import tempfile
import xml.etree.ElementTree as ET  # the engine's own trees, re-rendered by corrupt()
from pathlib import Path
from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

from .. import TASKS
from ..taskdir import TaskError, read_task_json
from . import prompts as P
from .compose import composed_examples
from .data import LeakGuard, synthetic_examples

# --- values -----------------------------------------------------------------------------------------

NUMBER_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight",
                9: "nine", 10: "ten", 11: "eleven", 12: "twelve"}
ROBOTS_NAV = ["mobile robot", "wheeled robot", "delivery robot", "patrol robot", "rover", "service robot",
              "warehouse robot", "ground robot", "robot", "AMR", "cleaning robot", "inspection robot"]
ROBOTS_MM = ["mobile manipulator", "mobile robot with an arm", "robot with a manipulator", "mobile picker"]
ROBOTS_ARM = ["manipulator", "robot arm", "robotic arm", "arm", "industrial arm", "cobot", "6-axis arm"]


def _task_values() -> set:
    """Location lists of the nine tasks: never used as a whole by the engine."""
    out = set()
    if TASKS.is_dir():
        for tj in TASKS.glob("*/task.json"):
            try:
                r = read_task_json(tj, tj.parent.name).get("rule", {})
            except TaskError:
                continue
            if r.get("locations"):
                out.add(tuple(tuple(p) for p in r["locations"]))
    return out


_TASK_VALUES = _task_values()


# Phrasing version of the world idioms: 1 reproduces the first engine build (the shipped adapter's data
# is rebuilt from its record), 2 adds openings in the paper's "tasked to" style and bare "explore X"
# descriptions (an exploration with no stated end still runs until the area is explored).
_PHRASING = {"version": 1}


def _v2(extra: list) -> list:
    return extra if _PHRASING["version"] >= 2 else []


def _coords(rng: random.Random, k: int) -> list[tuple[int, int]]:
    while True:
        pts = []
        while len(pts) < k:
            p = (rng.randint(-2, 9), rng.randint(-2, 13))
            if p in pts or p == (-1, -1):
                continue
            if any(abs(p[0] - q[0]) + abs(p[1] - q[1]) < 3 for q in pts):
                continue
            pts.append(p)
        if tuple(pts) not in _TASK_VALUES:
            return pts


def _fmt_pt(rng, p, style: int) -> str:
    x, y = p
    return [f"({x},{y})", f"({x}, {y})", f"({x}, {y})", f"x={x}, y={y}", f"[{x}, {y}]"][style]


def _list_pts(rng, pts, style: int | None = None) -> str:
    style = rng.choice([0, 1, 1, 2]) if style is None else style
    items = [_fmt_pt(rng, p, style) for p in pts]
    r = rng.random()
    if r < 0.35:
        return "(" + ", ".join(items) + ")"
    if r < 0.7:
        return ", ".join(items[:-1]) + " and " + items[-1]
    return ", ".join(items)


def _num(rng, n: int) -> str:
    return NUMBER_WORDS[n] if n in NUMBER_WORDS and rng.random() < 0.5 else str(n)


def _camel_variants(name: str, rng) -> str:
    r = rng.random()
    if r < 0.45:
        return name[0].lower() + name[1:]
    return name


def _actions_sentence(rng, names: list[str]) -> str:
    names = [_camel_variants(n, rng) for n in names]
    q = ", ".join(f'"{n}"' for n in names)
    return rng.choice([f"The available actions are: {q}", f"The available actions are: {q}.",
                       f"Available actions: {q}.", f"Use the actions {q}.", f"Nodes you can use: {q}."])


# --- trees --------------------------------------------------------------------------------------------

def _ind(lines: list[str], n: int = 1) -> list[str]:
    return ["  " * n + ln for ln in lines]


def el(tag: str, children: list[list[str]] | None = None, **attrs) -> list[str]:
    a = "".join(f" {k.rstrip('_')}={quoteattr(str(v))}" for k, v in attrs.items())
    if not children:
        return [f"<{tag}{a}/>"]
    body = [ln for ch in children for ln in ch]
    return [f"<{tag}{a}>"] + _ind(body) + [f"</{tag}>"]


def wrap(body: list[str]) -> str:
    return "\n".join(['<root BTCPP_format="4" main_tree_to_execute="MainTree">', '  <BehaviorTree ID="MainTree">']
                     + _ind(body, 2) + ["  </BehaviorTree>", "</root>"])


# --- palettes -------------------------------------------------------------------------------------

@dataclass
class Node:
    name: str
    category: str = "Action"
    ports: list[tuple[str, str, str]] = field(default_factory=list)  # (name, type, doc)
    doc: str = ""


def palette_xml(nodes: list[Node]) -> str:
    lines = ['<root BTCPP_format="4">', "  <TreeNodesModel>"]
    for n in nodes:
        lines.append(f"    <{n.category} ID={quoteattr(n.name)}>")
        for p, t, d in n.ports:
            lines.append(f'      <input_port name={quoteattr(p)} required="true" type={quoteattr(t)}>{_esc(d)}</input_port>')
        if n.doc:
            lines.append(f"      <description>{_esc(n.doc)}</description>")
        lines.append(f"    </{n.category}>")
    lines += ["  </TreeNodesModel>", "</root>"]
    return "\n".join(lines)


def _esc(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


MOVE_XY = Node("MoveTo", ports=[("x", "double", "goal x in metres"), ("y", "double", "goal y in metres")],
               doc="Drive the mobile base to (x, y).")


@dataclass
class Example:
    family: str
    description: str
    nodes: list[Node]
    tree: str
    task: dict | None = None  # a task variant the tree must pass (None: not simulated)
    style: str = "paper"

    def to_dict(self) -> dict:
        d = {"description": self.description, "palette": palette_xml(self.nodes), "tree": self.tree,
             "source": f"engine:{self.family}:{self.style}"}
        return d


def _task_template(tid: str) -> dict:
    return read_task_json(TASKS / tid / "task.json", tid)


def _nav_world(pts, base: str = "t1-navigation") -> dict:
    t = _task_template(base)
    xs = [p[0] for p in pts] + [-1]
    ys = [p[1] for p in pts] + [-1]
    t["world"]["bounds"] = [min(xs) - 2.5, min(ys) - 2.5, max(xs) + 2.5, max(ys) + 2.5]
    for k in ("zero_shot_task", "one_shot_task", "one_shot_example_description", "one_shot_example_bt_paper"):
        t.pop(k, None)
    return t


# --- world families ------------------------------------------------------------------------------

def f_visits(rng) -> Example:
    k = rng.randint(2, 6)
    pts = _coords(rng, k)
    robot = rng.choice(ROBOTS_NAV)
    act = ["moveTo"]
    if rng.random() < 0.5:  # short comment style
        style = "short"
        verbs = ["Drive to", "Go to", "Move to", "Navigate to", "Head to"]
        parts = [f"{rng.choice(verbs)} {_fmt_pt(rng, pts[0], 1)}"]
        for p in pts[1:-1]:
            parts.append(rng.choice(["then to", "then", "next", "then go to"]) + f" {_fmt_pt(rng, p, 1)}")
        if k > 1:
            parts.append(rng.choice(["and finish at", "and end at", "and finally", "then finally", "and stop at"])
                         + f" {_fmt_pt(rng, pts[-1], 1)}")
        desc = ", ".join(parts) + "."
        if rng.random() < 0.3:
            desc = rng.choice(["Waypoints in order: ", "Visit ", "Route: "]) + " -> ".join(_fmt_pt(rng, p, 1) for p in pts) + "."
    else:
        style = "paper"
        opening = rng.choice([
            "The behavior tree represents a {r} that has to visit these locations in order: {L}.",
            "The behavior tree makes a {r} visit a list of locations: {L}.",
            "A {r} must reach the following points one after another: {L}.",
            "The behavior tree represents a {r} that must go through the waypoints {L}.",
            "The {r} navigates to each of the locations {L}, in the given order.",
            "This tree drives a {r} through a series of waypoints: {L}.",
        ] + _v2(["The behavior tree represents a {r} tasked to visit a sequence of locations: {L}.",
                 "The {r} is tasked to go to {L}, one after the other."]))
        desc = opening.format(r=robot, L=_list_pts(rng, pts))
    if rng.random() < 0.6:
        desc += " " + _actions_sentence(rng, act)
    tree = wrap(el("Sequence", [el("MoveTo", x=x, y=y) for x, y in pts]))
    task = _nav_world(pts)
    task["rule"] = {"kind": "ordered_visits", "locations": [list(p) for p in pts]}
    return Example("visits", desc, [MOVE_XY], tree, task, style)


def f_priority(rng) -> Example:
    k = rng.randint(3, 6)
    pts = _coords(rng, k)
    while True:
        thr = rng.choice([5, 8, 10, 12, 15, 18, 20, 25, 30, 40, 50])
        readings = [rng.randint(max(0, thr - 15), thr + 20) for _ in pts]
        readings = [r if r != thr else r + 1 for r in readings]
        hi = [i for i in range(k) if readings[i] > thr]
        lo = [i for i in range(k) if readings[i] <= thr]
        if hi and lo and hi != list(range(len(hi))):  # the rule must change the order
            break
    robot = rng.choice(ROBOTS_NAV)
    rd = rng.choice(["(" + ", ".join(map(str, readings)) + ")", ", ".join(map(str, readings))])
    above = rng.choice(["above", "greater than", "higher than", "over", "more than"])
    if rng.random() < 0.4:
        style = "short"
        pairs = "; ".join(f"{_fmt_pt(rng, p, 1)} reads {r}" for p, r in zip(pts, readings))
        desc = rng.choice([
            f"Locations and readings: {pairs}. Visit every location with a reading {above} {thr} first, then the rest.",
            f"{pairs}. Go first to the locations whose reading is {above} {thr}, then to the others.",
            f"Visit all of these: {pairs}. Readings {above} {thr} have priority.",
        ])
    else:
        style = "paper"
        desc = rng.choice([
            "The behavior tree represents a {r} that visits the locations {L}. The readings at these locations are {R}. Locations whose reading is {a} {t} are visited before the others.",
            "A {r} has to visit the locations {L}. Each one has a sensor reading: {R}. Any location with a reading {a} {t} has priority and must be visited first.",
            "The behavior tree makes a {r} go to the locations {L}, where the measured readings are {R}. First visit the locations reading {a} {t}, then the remaining ones.",
        ] + _v2(["The behavior tree represents a {r} tasked to visit a sequence of locations: {L}. Each location has a reading: {R}. A location with a reading {a} {t} must be visited first.",
                 "A {r} is tasked to visit {L}. Their readings are {R}; locations reading {a} {t} come first."])).format(r=robot, L=_list_pts(rng, pts), R=rd, a=above, t=thr)
    if rng.random() < 0.6:
        desc += " " + _actions_sentence(rng, ["moveTo"])
    order = hi + lo
    tree = wrap(el("Sequence", [el("MoveTo", x=pts[i][0], y=pts[i][1]) for i in order]))
    task = _nav_world(pts, "t2-priority-navigation")
    task["rule"] = {"kind": "priority_visits", "locations": [list(p) for p in pts], "readings": readings, "threshold": thr}
    return Example("priority", desc, [MOVE_XY], tree, task, style)


CHECK_REACH = Node("CheckReachable", "Condition", [("x", "double", "x of the location"), ("y", "double", "y of the location")],
                   "SUCCESS when the location can be reached, FAILURE when it is blocked.")
CONTINUE = Node("Continue", doc="Give up on the current location and carry on with the next one.")


def f_skip(rng) -> Example:
    k = rng.randint(2, 5)
    pts = _coords(rng, k)
    robot = rng.choice(ROBOTS_NAV)
    skip = rng.choice([
        "If a location becomes unreachable on the way, skip it and go on with the next one.",
        "A location can get blocked while the robot drives; when that happens it is skipped and the robot moves on to the next location.",
        "Some of the locations may turn out to be unreachable: skip those and continue with the rest.",
        "When a waypoint cannot be reached, give up on it and continue with the following one.",
    ])
    if rng.random() < 0.4:
        style = "short"
        desc = f"Visit {_list_pts(rng, pts, 1)} in order; skip any that is unreachable."
    else:
        style = "paper"
        desc = rng.choice(["The behavior tree represents a {r} that visits the locations {L}.",
                           "A {r} must go to {L}, in this order."]
                          + _v2(["The behavior tree represents a {r} tasked to visit a sequence of locations: {L}."])).format(r=robot, L=_list_pts(rng, pts)) + " " + skip
    if rng.random() < 0.7:
        desc += " " + _actions_sentence(rng, ["moveTo", "CheckReachable", "Continue"])
    stops = [el("Fallback", [el("ReactiveSequence", [el("CheckReachable", x=x, y=y), el("MoveTo", x=x, y=y)]),
                             el("Continue")]) for x, y in pts]
    tree = wrap(el("Sequence", stops))
    task = _nav_world(pts, "t3-fallback-navigation")
    task["rule"] = {"kind": "skip_unreachable", "locations": [list(p) for p in pts]}
    scen = {"1": {"blocked": None}}
    for s in range(2, 6):
        scen[str(s)] = {"blocked": rng.randrange(k), "trigger_m": rng.choice([0.0, 2.5])}
    task["world"]["scenarios"] = scen
    return Example("skip", desc, [MOVE_XY, CHECK_REACH, CONTINUE], tree, task, style)


ACTIVATE = Node("ActivateManipulator", doc="Run the arm's routine at the current location.")


def f_visit_arm(rng) -> Example:
    k = rng.randint(2, 5)
    pts = _coords(rng, k)
    robot = rng.choice(ROBOTS_MM)
    act_words = rng.choice(["activates the robotic arm", "activates its manipulator", "runs the arm",
                            "uses the manipulator", "activates the arm"])
    if rng.random() < 0.4:
        style = "short"
        desc = rng.choice([f"Go to {_list_pts(rng, pts, 1)}; at each stop activate the arm.",
                           f"At every one of {_list_pts(rng, pts, 1)}, activate the manipulator."])
    else:
        style = "paper"
        desc = rng.choice([
            "The behavior tree represents a {r} that visits the locations {L}. At every location the robot {a}.",
            "A {r} moves through the locations {L} and, once it arrives at each one, {a}.",
        ] + _v2(["The behavior tree represents a {r} tasked to visit a sequence of locations: {L}. At each location it {a}."])).format(r=robot, L=_list_pts(rng, pts), a=act_words)
    if rng.random() < 0.7:
        desc += " " + _actions_sentence(rng, ["moveTo", "activateManipulator"])
    body = []
    for x, y in pts:
        body += [el("MoveTo", x=x, y=y), el("ActivateManipulator")]
    tree = wrap(el("Sequence", body))
    task = _nav_world(pts, "t4-navigation-arm")
    task["rule"] = {"kind": "visits_with_arm", "locations": [list(p) for p in pts]}
    return Example("visit_arm", desc, [MOVE_XY, ACTIVATE], tree, task, style)


def f_explore(rng) -> Example:
    robot = rng.choice(ROBOTS_NAV)
    area = rng.choice(["an area", "the room", "an unknown area", "the warehouse floor", "the building", "the field"])
    style = "paper" if rng.random() < 0.6 else "short"
    if style == "paper":
        desc = rng.choice([
            "The behavior tree makes a {r} explore {a}: it keeps choosing a new destination and driving there until the exploration is complete.",
            "A {r} has to explore {a}. It picks the next destination, moves to it, and repeats until everything is explored.",
            "The behavior tree represents a {r} that explores {a} until the exploration is complete.",
        ] + _v2(["The behavior tree represents a {r} tasked to explore {a}.", "A {r} explores {a}.",
                 "The behavior tree makes a {r} explore {a}."])).format(r=robot, a=area)
    else:
        desc = rng.choice([f"Explore {area} until done.", f"Keep exploring {area} until exploration is complete.",
                           f"Explore {area}: next destination, go there, repeat until complete."]
                          + _v2([f"Explore {area}."]))
    desc += " " + _actions_sentence(rng, ["generateNextDestination", "moveToDestination", "CheckForExplorationComplete"])
    # explore until done: the loop ends when the check succeeds (a first check before the loop is optional)
    tree = wrap(el("RetryUntilSuccessful", [el("Sequence", [
        el("GenerateNextDestination"), el("MoveToDestination"), el("CheckForExplorationComplete")])], num_attempts=-1))
    nodes = [Node("GenerateNextDestination", doc="Pick the next frontier to explore."),
             Node("MoveToDestination", doc="Drive to the chosen destination."),
             Node("CheckForExplorationComplete", "Condition", doc="SUCCESS when the area is explored.")]
    task = _task_template("t5-exploration")
    for key in list(task):
        if key.endswith("_task") or key.startswith("one_shot"):
            task.pop(key)
    return Example("explore", desc, nodes, tree, task, style)


def f_search(rng) -> Example:
    robot = rng.choice(ROBOTS_ARM)
    obj = rng.choice(["a target", "a target object", "the marker", "the red cube", "an object", "the part"])
    limit = rng.choice([None, None, 6, 8, 10, 15, 20])
    style = "paper" if rng.random() < 0.6 else "short"
    lim_txt = "" if limit is None else rng.choice([f" It tries at most {_num(rng, limit)} configurations.",
                                                   f" Give up after {_num(rng, limit)} configurations."])
    if style == "paper":
        desc = rng.choice([
            "The behavior tree makes a {r} search for {o}: it moves to a new configuration and checks whether the target is visible, until it finds it; then it approaches it.",
            "A {r} looks for {o} by moving to different configurations and checking for the target each time. Once the target is found, the {r} approaches it.",
        ]).format(r=robot, o=obj) + lim_txt
    else:
        desc = f"Move to new configurations until the target is found, then approach it.{lim_txt}"
    desc += " " + _actions_sentence(rng, ["moveToNewConfiguration", "CheckForTarget", "ApproachTarget"])
    tree = wrap(el("Sequence", [el("RetryUntilSuccessful", [el("Sequence", [el("MoveToNewConfiguration"), el("CheckForTarget")])],
                                   num_attempts=limit if limit else -1), el("ApproachTarget")]))
    nodes = [Node("MoveToNewConfiguration", doc="Move the arm to the next search configuration."),
             Node("CheckForTarget", "Condition", doc="SUCCESS when the target is visible."),
             Node("ApproachTarget", doc="Move the gripper to the target.")]
    task = _task_template("t6-manipulator-exploration")
    for key in list(task):
        if key.endswith("_task") or key.startswith("one_shot"):
            task.pop(key)
    n = limit if limit and limit < 6 else 6
    task["world"]["n_configurations"] = 6
    task["world"]["scenarios"] = {str(s): {"target_view": rng.randrange(min(n, 6))} for s in range(1, 6)}
    return Example("search", desc, nodes, tree, task, style)


def f_vision(rng) -> Example:
    robot = rng.choice(ROBOTS_ARM)
    n = rng.choice([2, 3, 4, 6, 7, 8])
    nw = _num(rng, n)
    style = "paper" if rng.random() < 0.7 else "short"
    if style == "paper":
        desc = rng.choice([
            "The behavior tree represents a {r} that performs a pick and place routine. It observes the item from different viewpoints and after each observation tries to estimate a grasp. If no grasp is found after {n} observations, the task fails and the arm goes back to its rest position. Once a grasp is estimated, the {r} picks the item, moves to the drop position and drops it there. Finally the arm moves to its rest position.",
            "A {r} picks an item and places it in a tray. It takes up to {n} observations, estimating a grasp after each one; when none of them gives a grasp, it returns to the resting position and fails. With a grasp it picks the item, goes to the drop position, drops the item and then rests.",
        ]).format(r=robot, n=nw)
    else:
        desc = (f"Observe and estimate a grasp, up to {nw} attempts; on failure go to rest and fail. "
                "Then pick, move to the drop position, drop, and rest.")
    desc += " " + _actions_sentence(rng, ["performObservation", "estimateGrasp", "Pick", "Drop", "moveToRestPosition",
                                          "moveToDropPosition"])
    tree = wrap(el("Sequence", [
        el("Fallback", [el("RetryUntilSuccessful", [el("Sequence", [el("PerformObservation"), el("EstimateGrasp")])],
                           num_attempts=n), el("ForceFailure", [el("MoveToRestPosition")])]),
        el("Pick"), el("MoveToDropPosition"), el("Drop"), el("MoveToRestPosition")]))
    nodes = [Node("PerformObservation", doc="Move to the next viewpoint and take an image."),
             Node("EstimateGrasp", doc="SUCCESS when a grasp is found in the latest observation."),
             Node("Pick", doc="Grasp and lift the item."), Node("MoveToDropPosition", doc="Move above the drop tray."),
             Node("Drop", doc="Release the held item."), Node("MoveToRestPosition", doc="Move the arm to rest.")]
    task = _task_template("t7-active-vision-picking")
    for key in list(task):
        if key.endswith("_task") or key.startswith("one_shot"):
            task.pop(key)
    task["rule"] = {"kind": "pick_and_place", "max_observations": n}
    task["world"]["n_viewpoints"] = max(5, n)  # the world's viewpoint ring; the rule allows n observations
    task["world"]["scenarios"] = {"1": {"grasp_at": 1}, "2": {"grasp_at": n}, "3": {"grasp_at": None},
                                  "4": {"grasp_at": max(1, n - 1)}}
    task["seeds"] = [1, 2, 3, 4]
    return Example("vision", desc, nodes, tree, task, style)


BUTTON_NAMES = [f"Button {c}" for c in "ABDEFGHJKLMNQSTUVWXYZ"] + [f"Button {i}" for i in range(1, 10)] + [
    "Load", "Start", "Finish", "Red", "Green", "Blue", "Intake", "Run", "Done", "Feed", "Go", "Release"]


def f_buttons(rng) -> Example:
    while True:
        r, p, c = rng.sample(BUTTON_NAMES, 3)
        if {r, p, c} != {"Button R", "Button P", "Button C"}:
            break
    robot = rng.choice(ROBOTS_ARM)
    q = rng.choice(['"', '"', "'"])
    R, P, C = (f"{q}{x}{q}" for x in (r, p, c))
    style = "paper" if rng.random() < 0.6 else "short"
    if style == "paper":
        desc = rng.choice([
            "The behavior tree makes a {rb} press buttons in order to process material. {R} loads the raw material, {P} starts the processing and {C} completes it. The robot must keep checking the material until the processing is done before it presses {C}.",
            "A {rb} runs a processing machine with its buttons: press {R} to receive the raw material, then {P} to start processing. Periodically evaluate the material; when processing is complete, press {C}.",
        ]).format(rb=robot, R=R, P=P, C=C)
    else:
        desc = f"Press {R}, then {P}; keep evaluating until processing is complete, then press {C}."
    desc += " " + _actions_sentence(rng, ["pressButton", "evaluateProcessing"])
    tree = wrap(el("Sequence", [el("PressButton", label=r), el("PressButton", label=p),
                                el("RetryUntilSuccessful", [el("EvaluateProcessing")], num_attempts=-1),
                                el("PressButton", label=c)]))
    nodes = [Node("PressButton", ports=[("label", "std::string", "label of the button to press")],
                  doc="Press the button with this label."),
             Node("EvaluateProcessing", doc="SUCCESS when processing is complete, FAILURE when not yet.")]
    task = _task_template("t8-material-processing")
    for key in list(task):
        if key.endswith("_task") or key.startswith("one_shot"):
            task.pop(key)
    distract = rng.choice([b for b in BUTTON_NAMES if b not in (r, p, c)])
    task["world"]["buttons"] = [r, p, c, distract]
    task["world"]["roles"] = {"receive": r, "start": p, "complete": c}
    task["rule"] = {"kind": "button_sequence", "sequence": [r, p, c]}
    task["world"]["scenarios"] = {"1": {"processing_s": 4.0}, "2": {"processing_s": float(rng.choice([10, 20, 30]))}}
    task["seeds"] = [1, 2]
    return Example("buttons", desc, nodes, tree, task, style)


STATIONS = [f"Station {c}" for c in "ABCDEFGH"] + ["Dock 1", "Dock 2", "Cell 1", "Cell 2", "Cell 3", "Bay 1", "Bay 2",
                                                  "Workstation 1", "Workstation 2", "Press", "Oven", "Depot"]
HOMES = ["Parking", "Home", "Base", "Charging Dock", "Start Area", "Garage"]
COMPONENTS = ["Component A", "Component B", "Component C", "Part 1", "Part 2", "Part 3", "Bolt Kit", "Frame",
              "Wheel", "Motor", "Panel", "Gear", "Housing", "Cable"]
PRODUCTS = ["Finished product", "Final product", "Assembled unit", "Product", "Finished part", "Kit"]


def f_assembly(rng) -> Example:
    nc = rng.choice([1, 2, 2, 2, 3])
    stations = rng.sample(STATIONS, nc + 2)
    comps = rng.sample(COMPONENTS, nc)
    home, product = rng.choice(HOMES), rng.choice(PRODUCTS)
    src, asm, proc = stations[:nc], stations[nc], stations[nc + 1]
    q = '"' if rng.random() < 0.7 else ""
    Q = (lambda s: f"{q}{s}{q}")
    robot = rng.choice(ROBOTS_MM)
    steps = [f"Start from {rng.choice(['the ', ''])}{Q(home)} and move to {Q(src[0])}."]
    for i, (c, s) in enumerate(zip(comps, src)):
        if i:
            steps.append(f"Move to {Q(s)}.")
        steps.append(rng.choice([f"In {Q(s)} pick up {Q(c)} and load it onto the robot's tray.",
                                 f"At {Q(s)} collect {Q(c)} and place it on the tray.",
                                 f"There, grab {Q(c)} and set it on the tray."]))
    steps.append(rng.choice(["Drive to {s} and hand over ", "Go to {s} and unload "]).format(s=Q(asm))
                 + " and ".join(Q(c) for c in comps) + ".")
    steps.append(rng.choice([f"Drive to {Q(proc)} and activate the assembly process.",
                             f"Go to {Q(proc)} and start the process."]))
    steps.append(rng.choice([f"Then go back to {Q(asm)}, collect the {product.lower()} and load it onto the tray.",
                             f"Go back to {Q(asm)}, pick up the {product.lower()} and place it on the tray."]))
    steps.append(rng.choice([f"Deliver the {product.lower()} to {Q(home)}.",
                             f"Bring the {product.lower()} to {Q(home)}."]))
    rec = rng.choice([f"If any action fails, the robot goes back to {Q(home)} and empties its tray.",
                      f"If any step fails, go back to {Q(home)} and empty the tray.",
                      f"In case of failure, return to {Q(home)} and empty the tray."])
    desc = (f"The behavior tree represents a {robot} that moves between stations to assemble a product. "
            if rng.random() < 0.6 else "") + " ".join(steps) + " " + rec
    desc += " " + _actions_sentence(rng, ["moveTo", "Pick", "Drop", "ActivateProcess", "EmptyTray"])
    main = []
    for c, s in zip(comps, src):
        main += [el("MoveTo", location=s), el("Pick", from_="station", item=c), el("Drop", to="tray")]
    main.append(el("MoveTo", location=asm))
    for c in comps:
        main += [el("Pick", from_="tray", item=c), el("Drop", to="station")]
    main += [el("MoveTo", location=proc), el("ActivateProcess"), el("MoveTo", location=asm),
             el("Pick", from_="station", item=product), el("Drop", to="tray"), el("MoveTo", location=home),
             el("Pick", from_="tray", item=product), el("Drop", to="station")]
    tree = wrap(el("Fallback", [el("Sequence", main), el("Sequence", [el("MoveTo", location=home), el("EmptyTray")])]))
    locs = ", ".join(f'"{s}"' for s in [home, *stations])
    nodes = [Node("MoveTo", ports=[("location", "std::string", f"one of {locs}")], doc="Drive to the named location."),
             Node("Pick", ports=[("from", "std::string", '"station" or "tray"'), ("item", "std::string", "the item to pick: " + ", ".join(f'"{x}"' for x in [*comps, product]))],
                  doc="Grasp the item."),
             Node("Drop", ports=[("to", "std::string", '"station" or "tray"')], doc="Place the held item."),
             Node("ActivateProcess", doc="Start the assembly process."),
             Node("EmptyTray", doc="Unload everything on the tray.")]
    task = _task_template("t9-multi-station-assembly")
    for key in list(task):
        if key.endswith("_task") or key.startswith("one_shot"):
            task.pop(key)
    layout = [(-1.0, -1.0), (3.0, -1.0), (1.0, 1.0), (2.0, 1.0), (3.0, 1.0), (0.0, 1.0), (1.0, -1.0)]
    names = [home, *stations]
    task["world"]["locations"] = {n: [layout[i][0], layout[i][1], 0.0] for i, n in enumerate(names)}
    task["world"].update(components=dict(zip(comps, src)), assembly_station=asm, process_station=proc,
                         product=product, home=home)
    task["world"]["scenarios"] = {"1": {"fail": None}, "2": {"fail": {"action": "Pick", "item": comps[0], "occurrence": 1}},
                                  "3": {"fail": {"action": "ActivateProcess", "occurrence": 1}}}
    task["seeds"] = [1, 2, 3]
    return Example("assembly", desc, nodes, tree, task, "paper")


WORLD_FAMILIES = {
    "visits": (f_visits, 3), "priority": (f_priority, 3), "skip": (f_skip, 2), "visit_arm": (f_visit_arm, 2),
    "explore": (f_explore, 1), "search": (f_search, 1), "vision": (f_vision, 1.5), "buttons": (f_buttons, 1.5),
    "assembly": (f_assembly, 2),
}


# --- palette idioms (random node names; the structure follows the words) ------------------------------

def palette_idioms(n: int, seed: int) -> list[dict]:
    """Random-palette examples: data.synthetic_examples (retry, repeat, until, guard, fallback, recovery,
    timeout, parallel, ...) plus the renamed world idioms (the same structure under other node names)."""

    return synthetic_examples(n, seed, extended=True)


RENAMES = {
    "MoveTo": ["GoTo", "NavigateTo", "DriveTo", "MoveBase", "GoToPose"],
    "CheckReachable": ["IsReachable", "CanReach", "PathAvailable"],
    "Continue": ["Skip", "SkipLocation", "NextLocation"],
    "ActivateManipulator": ["ActivateArm", "RunArm", "UseArm"],
    "PressButton": ["Press", "PushButton", "HitButton"],
    "EvaluateProcessing": ["CheckProcessing", "IsProcessingDone", "InspectMaterial"],
    "GenerateNextDestination": ["ComputeNextGoal", "NextFrontier", "SelectDestination"],
    "MoveToDestination": ["GoToGoal", "DriveToDestination", "MoveToGoal"],
    "CheckForExplorationComplete": ["IsExplorationDone", "ExplorationComplete", "MapComplete"],
    "MoveToNewConfiguration": ["NextConfiguration", "MoveToNextPose"],
    "CheckForTarget": ["IsTargetVisible", "TargetFound", "DetectTarget"],
    "ApproachTarget": ["ReachTarget", "MoveToTarget"],
}


def renamed(ex: Example, rng) -> Example | None:
    """The same example under other node names (not simulated: the worlds know the canonical names)."""
    names = {n.name for n in ex.nodes}
    m = {k: rng.choice(v) for k, v in RENAMES.items() if k in names}
    if not m:
        return None
    desc, tree = ex.description, ex.tree
    for a, b in m.items():
        for va, vb in ((a, b), (a[0].lower() + a[1:], b[0].lower() + b[1:])):
            desc = desc.replace(f'"{va}"', f'"{vb}"')
        tree = tree.replace(f"<{a} ", f"<{b} ").replace(f"<{a}/>", f"<{b}/>").replace(f"<{a}>", f"<{b}>").replace(f"</{a}>", f"</{b}>")
    nodes = [Node(m.get(n.name, n.name), n.category, n.ports, n.doc) for n in ex.nodes]
    return Example(ex.family + "+renamed", desc, nodes, tree, None, ex.style)


# --- building ------------------------------------------------------------------------------------

def world_examples(n: int, seed: int, weights: dict | None = None, phrasing: int = 1) -> list[Example]:
    """``n`` world idioms; ``weights`` ({family: weight}) overrides WORLD_FAMILIES' default mix (e.g.
    more of the idioms a model gets wrong); ``phrasing`` 2 adds the later openings (see _PHRASING)."""
    rng = random.Random(seed)
    fams = list(WORLD_FAMILIES)
    w = [float((weights or {}).get(f, WORLD_FAMILIES[f][1])) for f in fams]
    out = []
    _PHRASING["version"] = phrasing
    try:
        for _ in range(n):
            f = rng.choices(fams, w)[0]
            ex = WORLD_FAMILIES[f][0](rng)
            if rng.random() < 0.2:
                alt = renamed(ex, rng)
                if alt is not None:
                    ex = alt
            out.append(ex)
    finally:
        _PHRASING["version"] = 1
    return out


def _variant_folder(tmp: str, tid: str, ex: Example) -> tuple:
    """(folder, task dict): an example's task variant written as a task folder the simulator can run."""
    d = Path(tmp) / tid
    d.mkdir()
    t = copy.deepcopy(ex.task)
    t["id"] = tid
    (d / "task.json").write_text(json.dumps(t))
    (d / "palette.xml").write_text(palette_xml(ex.nodes))
    return d, t


def verify_variants(examples: list[Example], seeds_per_task: int = 1, progress=None, every: int = 1) -> dict:
    """Simulate the examples that carry a task variant (every ``every``-th of them; first
    ``seeds_per_task`` seeds, 0: all) and mark the ones that fail (``ex.verified``). Returns statistics
    per family: {family: [passed, simulated]}."""
    from ..sim import api as sim_api

    stats: dict[str, list[int]] = {}
    with tempfile.TemporaryDirectory(prefix="treewright-variants-") as tmp:
        for i, ex in enumerate(examples):
            if ex.task is None or i % every:
                continue
            d, t = _variant_folder(tmp, f"v{i}", ex)
            seeds = t.get("seeds", [1])[:seeds_per_task] if seeds_per_task else None
            rep = sim_api.simulate(ex.tree, str(d), seeds=seeds)
            s = stats.setdefault(ex.family, [0, 0])
            s[1] += 1
            ok = bool(rep.passed)
            s[0] += ok
            ex.verified = ok  # type: ignore[attr-defined]
            if progress:
                progress(f"verified {i + 1}/{len(examples)}", (i + 1) / len(examples))
    return stats


# --- repair pairs: a wrong tree, the simulator's verdict on it, the right tree -----------------------

def _render(e) -> list[str]:
    return el(e.tag, [_render(c) for c in e] or None, **dict(e.attrib))


def corrupt(tree: str, rng) -> str | None:
    """The tree with one mistake of the kinds a model makes: two children of a control node swapped (an
    order the task forbids) or one child dropped (a step left out). None when the tree has no control node
    with two children, or is not one main tree."""
    try:
        root = ET.fromstring(tree)
    except ET.ParseError:
        return None
    bts = root.findall("BehaviorTree")
    if len(bts) != 1 or len(bts[0]) != 1:
        return None
    comps = [e for e in bts[0].iter() if len(e) >= 2]
    if not comps:
        return None
    parent = rng.choice(comps)
    kids = list(parent)
    if rng.random() < 0.6:
        i, j = sorted(rng.sample(range(len(kids)), 2))
        kids[i], kids[j] = kids[j], kids[i]
    else:
        del kids[rng.randrange(len(kids))]
    for c in list(parent):
        parent.remove(c)
    parent.extend(kids)
    out = wrap(_render(bts[0][0]))
    return None if out == tree else out


def repair_examples(examples: list[Example], n: int, seed: int, progress=None) -> tuple[list[dict], dict]:
    """Up to ``n`` repair pairs from world examples with a task variant: the prompt carries a corrupted tree
    and the simulator's verdict on it in the repair loop's words (prompts.REPAIR_REQUEST, simulation_problems),
    the answer is the correct tree. Corruptions the simulator still passes are dropped. Teaches the model to
    read the verdict the generator shows it when a candidate fails (gen.api's repair loop)."""
    from ..sim import api as sim_api

    rng = random.Random(seed)
    pool = [e for e in examples if e.task is not None]
    rng.shuffle(pool)
    out: list[dict] = []
    stats = {"tried": 0, "still_passed": 0, "invalid": 0}
    with tempfile.TemporaryDirectory(prefix="treewright-repairs-") as tmp:
        for i, ex in enumerate(pool):
            if len(out) >= n:
                break
            wrong = corrupt(ex.tree, rng)
            if wrong is None:
                continue
            stats["tried"] += 1
            d, t = _variant_folder(tmp, f"r{i}", ex)
            rep = sim_api.simulate(wrong, str(d), seeds=t.get("seeds", [1])[:1], stop_on_failure=True).to_dict()
            if rep.get("invalid"):
                stats["invalid"] += 1
                continue
            if rep.get("passed"):
                stats["still_passed"] += 1
                continue
            e = ex.to_dict()
            e["history"] = [[wrong, P.REPAIR_REQUEST.format(problems=P.simulation_problems(rep))]]
            e["source"] = f"engine-repair:{ex.family}:{ex.style}"
            out.append(e)
            if progress:
                progress(f"repair pairs {len(out)}/{n}", len(out) / n)
    stats["kept"] = len(out)
    return out, stats


def build(n_world: int, n_palette: int, seed: int = 0, simulate: bool = False, seeds_per_task: int = 1,
          progress=None, verify_every: int = 1, weights: dict | None = None,
          phrasing: int = 1, repairs: int = 0, compose: int = 0) -> tuple[list[dict], dict]:
    """Training examples (dicts as data.read_jsonl returns) and statistics. With ``simulate``, world
    examples whose variant fails in the simulator are dropped (every ``verify_every``-th is simulated).
    ``repairs``: that many repair pairs more (repair_examples), from other world examples of the same mix.
    ``compose``: that many composed jobs more (compose.composed_examples: nested idioms on random palettes)."""

    guard = LeakGuard()
    wex = world_examples(n_world, seed, weights, phrasing)
    stats: dict = {"seed": seed, "world": {}, "palette": n_palette, "weights": weights, "phrasing": phrasing}
    if simulate:
        stats["simulated"] = verify_variants(wex, seeds_per_task, progress, verify_every)
        wex = [e for e in wex if getattr(e, "verified", True)]
    for e in wex:
        stats["world"][e.family] = stats["world"].get(e.family, 0) + 1
    exs = [e.to_dict() for e in wex] + palette_idioms(n_palette, seed + 1)
    if repairs:
        rex, stats["repairs"] = repair_examples(world_examples(repairs * 2, seed + 2, weights, phrasing), repairs,
                                                seed + 3, progress)
        exs += rex
    if compose:
        exs += composed_examples(compose, seed + 4)
        stats["composed"] = compose
    kept = [e for e in exs if not guard.leaks(e)]
    stats["removed_as_eval_leak"] = len(exs) - len(kept)
    random.Random(seed).shuffle(kept)
    stats["total"] = len(kept)
    return kept, stats
