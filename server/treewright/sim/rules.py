"""Success rules: did the robot do the whole job? Each rule reads the world's event log and final
state after one seeded run and returns a verdict with the reason. A tree that never ends fails on
the time budget; a failure the tree caused itself (a precondition it broke) is never a recovery."""
from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class Outcome:
    """How the tree's run ended."""

    status: str  # SUCCESS | FAILURE | RUNNING
    time: float
    timed_out: bool
    ticks: int = 0


@dataclass
class Verdict:
    passed: bool
    reason: str
    checks: list[str] = field(default_factory=list)  # what was verified, in words
    #: for a wrong order, which node's action must come first: {"first": path, "then": path}, the executor
    #: paths (NodeInfo.path) of the leaf that acted too late and of the one that acted before it
    order: dict | None = None
    #: the job was complete at this simulated time but the tree did not end as it should (still running,
    #: or FAILURE after it): judge() turns it into ``surplus``
    done_at: float | None = None
    #: for a job done but not ended: {"after": paths of the leaves that acted only after the job was
    #: complete, in order, "needed": paths of the leaves that acted before}
    surplus: dict | None = None

    def to_dict(self) -> dict:
        d = {"passed": self.passed, "reason": self.reason, "checks": self.checks}
        if self.order:
            d["order"] = self.order
        if self.surplus:
            d["surplus"] = self.surplus
        return d


def surplus_hint(world, done_at: float) -> dict | None:
    """Which leaves acted only after ``done_at`` (the job complete) and which before, from the events'
    "by" (None when nothing acted after)."""
    after: list[str] = []
    needed: list[str] = []
    for e in world.events:
        by = e.data.get("by")
        if not by:
            continue
        began = e.data.get("started", e.t) if e.kind == "leaf" else e.t
        (after if began > done_at + 1e-9 else needed).append(by)
    after = [p for p in dict.fromkeys(after) if p not in needed]
    return {"after": after, "needed": list(dict.fromkeys(needed))} if after else None


def order_hint(first, then) -> dict | None:
    """The order hint of two world events (the one that must come first, the one that came before it), or
    None where either was not logged by a leaf."""
    a, b = first.data.get("by"), then.data.get("by")
    return {"first": a, "then": b} if a and b and a != b else None


def fmt(p) -> str:
    return "(" + ", ".join(f"{float(v):g}" for v in p) + ")"


def _match(goal, locations, tol=0.05):
    for i, loc in enumerate(locations):
        if math.hypot(goal[0] - loc[0], goal[1] - loc[1]) <= tol:
            return i
    return None


def _arrivals(world):
    return [tuple(e.data["goal"]) for e in world.events_of("arrived")]


def _arrival_events(world, locations) -> dict[int, object]:
    """Task-location index -> the world event of its first arrival."""
    out: dict[int, object] = {}
    for e in world.events_of("arrived"):
        i = _match(tuple(e.data["goal"]), locations)
        if i is not None and i not in out:
            out[i] = e
    return out


def _last_t(world, kind: str) -> float | None:
    evs = world.events_of(kind)
    return evs[-1].t if evs else None


def _failure_note(world) -> str:
    fails = world.events_of("move_failed")
    return f" (last failure: {fails[-1].data['reason']})" if fails else ""


def _visit_problems(world, locations, allowed_missing=()) -> tuple[list[int] | None, str]:
    """Task-location indexes in visiting order, or None and the reason why the visits are wrong."""
    order = []
    for g in _arrivals(world):
        i = _match(g, locations)
        if i is None:
            return None, f"visited {fmt(g)}, which is not one of the task's locations"
        if i in order:
            return None, f"visited {fmt(locations[i])} more than once"
        order.append(i)
    missing = [i for i in range(len(locations)) if i not in order and i not in allowed_missing]
    if missing:
        return None, "never reached " + ", ".join(fmt(locations[i]) for i in missing) + _failure_note(world)
    return order, ""


def _tree_ended(outcome: Outcome, budget: float) -> str:
    if outcome.timed_out:
        return (f"the tree did not finish within the time budget of {budget:g} s of simulated time "
                f"(still RUNNING after {outcome.ticks} ticks)")
    return ""


def _wrong_order(order: list[int], locs) -> tuple[int, int] | None:
    """The first out-of-order pair of visits (indices into locs, in visiting order: a visited before b
    although b comes first), or None."""
    for a, b in zip(order, order[1:]):
        if a > b:
            return a, b
    return None


def rule_ordered_visits(task, world, outcome) -> Verdict:
    locs = [tuple(map(float, p)) for p in task["rule"]["locations"]]
    checks = ["visits every location once", "in the given order", "tree ends with SUCCESS"]
    order, why = _visit_problems(world, locs)
    if order is None:
        return Verdict(False, why, checks)
    wrong = _wrong_order(order, locs)
    if wrong:
        a, b = wrong
        ev = _arrival_events(world, locs)
        return Verdict(False, f"wrong order: visited {fmt(locs[a])} before {fmt(locs[b])}", checks,
                       order_hint(ev[b], ev[a]))
    if outcome.status != "SUCCESS":
        return Verdict(False, f"all locations visited but the tree ended with {outcome.status}", checks,
                       done_at=_last_t(world, "arrived"))
    return Verdict(True, "visited " + " -> ".join(fmt(locs[i]) for i in order), checks)


def rule_priority_visits(task, world, outcome) -> Verdict:
    r = task["rule"]
    locs = [tuple(map(float, p)) for p in r["locations"]]
    readings, thr = r["readings"], r["threshold"]
    checks = [f"locations reading above {thr:g} visited before all others", "each location once",
              "tree ends with SUCCESS"]
    order, why = _visit_problems(world, locs)
    if order is None:
        return Verdict(False, why, checks)
    seen_low = None
    for i in order:
        if readings[i] > thr:
            if seen_low is not None:
                ev = _arrival_events(world, locs)
                return Verdict(False, f"wrong order: {fmt(locs[seen_low])} (reading {readings[seen_low]}) visited "
                                      f"before {fmt(locs[i])} (reading {readings[i]} > {thr:g})", checks,
                               order_hint(ev[i], ev[seen_low]))
        elif seen_low is None:
            seen_low = i
    if outcome.status != "SUCCESS":
        return Verdict(False, f"all locations visited but the tree ended with {outcome.status}", checks,
                       done_at=_last_t(world, "arrived"))
    return Verdict(True, "visited " + " -> ".join(f"{fmt(locs[i])}[{readings[i]}]" for i in order), checks)


def rule_skip_unreachable(task, world, outcome) -> Verdict:
    locs = [tuple(map(float, p)) for p in task["rule"]["locations"]]
    blocked = world.blocked_index if world.blocker is not None else None
    checks = ["every reachable location visited once, in order", "an unreachable location is skipped",
              "tree ends with SUCCESS"]
    if blocked is not None and outcome.status == "FAILURE":
        fails = world.events_of("move_failed")
        if fails and _match(fails[-1].data["goal"], locs) == blocked:
            return Verdict(False, f"{fmt(locs[blocked])} became unreachable and the tree ended with FAILURE "
                                  f"instead of skipping it ({fails[-1].data['reason']})", checks)
    order, why = _visit_problems(world, locs, allowed_missing=() if blocked is None else (blocked,))
    if order is None:
        return Verdict(False, why, checks)
    wrong = _wrong_order(order, locs)
    if wrong:
        a, b = wrong
        ev = _arrival_events(world, locs)
        return Verdict(False, f"wrong order: visited {fmt(locs[a])} before {fmt(locs[b])}", checks,
                       order_hint(ev[b], ev[a]))
    if outcome.status != "SUCCESS":
        if blocked is not None:
            return Verdict(False, f"{fmt(locs[blocked])} became unreachable and the tree ended with "
                                  f"{outcome.status} instead of skipping it{_failure_note(world)}", checks)
        return Verdict(False, f"the tree ended with {outcome.status}", checks)
    note = f"; skipped unreachable {fmt(locs[blocked])}" if blocked is not None else "; nothing was blocked"
    return Verdict(True, "visited " + " -> ".join(fmt(locs[i]) for i in order) + note, checks)


def rule_visits_with_arm(task, world, outcome) -> Verdict:
    locs = [tuple(map(float, p)) for p in task["rule"]["locations"]]
    checks = ["visits every location once, in order", "activates the arm once after reaching each location",
              "tree ends with SUCCESS"]
    v = rule_ordered_visits(task, world, Outcome("SUCCESS", outcome.time, False))
    if not v.passed:
        return Verdict(False, v.reason, checks, v.order)
    at = []
    for e in world.events_of("arm_activated"):
        i = _match(e.data["pos"], locs, tol=0.6)
        if i is None:
            return Verdict(False, f"activated the arm at {fmt(e.data['pos'])}, not at a task location", checks)
        at.append(i)
    for i in range(len(locs)):
        n = at.count(i)
        if n == 0:
            return Verdict(False, f"the arm was not activated at {fmt(locs[i])}", checks)
        if n > 1:
            return Verdict(False, f"the arm was activated {n} times at {fmt(locs[i])} (once expected)", checks)
    if at != sorted(at):
        return Verdict(False, "arm activations out of order", checks)
    if outcome.status != "SUCCESS":
        return Verdict(False, f"job done but the tree ended with {outcome.status}", checks,
                       done_at=_last_t(world, "arm_activated"))
    return Verdict(True, "visited every location in order and activated the arm at each", checks)


def rule_exploration(task, world, outcome) -> Verdict:
    need = float(task["rule"].get("complete_fraction", 0.9))
    cov = world.coverage()
    checks = [f"at least {need:.0%} of the free area mapped", "tree ends with SUCCESS"]
    if cov < need:
        return Verdict(False, f"exploration incomplete: {cov:.0%} of the free area mapped (needs {need:.0%}); "
                              f"the tree ended with {outcome.status}", checks)
    if outcome.status != "SUCCESS":
        return Verdict(False, f"area explored ({cov:.0%}) but the tree ended with {outcome.status}", checks)
    return Verdict(True, f"explored {cov:.0%} of the free area with {len(world.events_of('destination'))} destinations",
                   checks)


def rule_find_and_approach(task, world, outcome) -> Verdict:
    tol = float(task["rule"].get("approach_tolerance_m", 0.05))
    checks = ["the target is found with the camera", "the gripper ends just above the target", "tree ends with SUCCESS"]
    if not world.events_of("target_seen"):
        return Verdict(False, f"the target was never seen by the camera "
                              f"({len(world.events_of('configuration'))} configurations tried)", checks)
    d, h = world.approach_error()
    if d > tol or not (0.0 <= h <= 0.2):
        return Verdict(False, f"the arm did not approach the target: gripper {d:.2f} m from it horizontally, "
                              f"{h:.2f} m above", checks)
    if outcome.status != "SUCCESS":
        return Verdict(False, f"target approached but the tree ended with {outcome.status}", checks)
    return Verdict(True, f"found the target after {len(world.events_of('configuration'))} configurations and "
                         f"approached it to {d * 100:.1f} cm", checks)


def rule_pick_and_place(task, world, outcome) -> Verdict:
    max_obs = int(task["rule"].get("max_observations", 5))
    n_obs = len(world.events_of("observation"))
    solvable = world.grasp_at is not None and world.grasp_at <= max_obs
    checks = [f"at most {max_obs} observations", "item picked and dropped in the tray, then the arm rests",
              f"without a grasp after {max_obs} observations: FAILURE with the arm at rest"]
    if n_obs > max_obs:
        return Verdict(False, f"observed {n_obs} times (the task allows {max_obs})", checks)
    if not solvable:
        if world.events_of("picked"):
            return Verdict(False, "picked the item without a grasp estimate", checks)
        if n_obs < max_obs:
            return Verdict(False, f"gave up after {n_obs} observations (the task says {max_obs})", checks)
        if not world.arm_at_rest():
            return Verdict(False, f"no grasp after {max_obs} observations but the arm did not return to rest", checks)
        if outcome.status != "FAILURE":
            return Verdict(False, f"no grasp could be estimated but the tree ended with {outcome.status} "
                                  "(the task says the action fails)", checks)
        return Verdict(True, f"no grasp in {max_obs} observations: failed and rested as required", checks)
    if not world.item_in_tray():
        if n_obs < world.grasp_at:
            return Verdict(False, f"stopped observing after {n_obs} observations; a grasp needed {world.grasp_at}", checks)
        return Verdict(False, "the item did not end in the drop tray " + world.item_note(), checks)
    if not world.arm_at_rest():
        return Verdict(False, "item dropped but the arm did not move to its resting position", checks)
    if outcome.status != "SUCCESS":
        return Verdict(False, f"item placed but the tree ended with {outcome.status}", checks)
    return Verdict(True, f"grasp found at observation {n_obs}; item placed in the tray; arm at rest", checks)


def rule_button_sequence(task, world, outcome) -> Verdict:
    seq = list(task["rule"]["sequence"])
    presses = [e.data["label"] for e in world.events_of("press")]
    checks = [" -> ".join(seq) + ", each once", f"{seq[-1]} only after processing is complete",
              "processing evaluated before completing", "tree ends with SUCCESS"]
    for lab in presses:
        if lab not in seq:
            return Verdict(False, f"pressed {lab!r}, which is not part of the job", checks)
    for lab in seq:
        if presses.count(lab) > 1:
            return Verdict(False, f"pressed {lab!r} {presses.count(lab)} times (once expected)", checks)
    missing = [lab for lab in seq if lab not in presses]
    if missing:
        return Verdict(False, "never pressed " + ", ".join(repr(m) for m in missing), checks)
    if presses != seq:
        evs = world.events_of("press")
        p = next(j for j, (x, y) in enumerate(zip(presses, seq)) if x != y)  # seq[p] is pressed too late
        late = next(e for e in evs if e.data["label"] == seq[p])
        return Verdict(False, "wrong order: pressed " + " -> ".join(presses), checks, order_hint(late, evs[p]))
    ruined = world.events_of("batch_ruined")
    if ruined:
        return Verdict(False, ruined[0].data["reason"], checks)
    t_complete = world.events_of("press")[-1].t
    evals = [e for e in world.events_of("evaluation") if e.t <= t_complete and e.data["complete"]]
    if not evals:
        return Verdict(False, f"pressed {seq[-1]!r} without evaluating that processing was complete", checks)
    if outcome.status != "SUCCESS":
        return Verdict(False, f"buttons pressed correctly but the tree ended with {outcome.status}", checks,
                       done_at=t_complete)
    n_eval = len(world.events_of("evaluation"))
    return Verdict(True, f"pressed {' -> '.join(seq)}; processing took {world.processing_s:g} s; "
                         f"{n_eval} evaluations", checks)


def assembly_steps(world) -> list[tuple]:
    """Task 9's steps in the description's order: (label, event kind, item, field, value, predecessors).
    Fetch each component in turn onto the tray, deliver them all, assemble, collect the product."""
    steps: list[tuple] = []
    prev: list[int] = []
    for c, st in world.components.items():
        steps.append((f"picked {c} at {st}", "pick", c, "at", st, prev))
        steps.append((f"put {c} on the tray", "drop", c, "to", "tray", [len(steps) - 1]))
        prev = [len(steps) - 1]
    fetched = prev
    delivered = []
    for c in world.components:
        delivered.append(len(steps))
        steps.append((f"delivered {c} to {world.assembly_station}", "drop", c, "at", world.assembly_station, fetched))
    steps.append(("assembled the product", "assembled", None, None, None, delivered))
    steps.append((f"collected the {world.product.lower()} at {world.assembly_station}", "pick", world.product, "at",
                  world.assembly_station, [len(steps) - 1]))
    steps.append((f"put the {world.product.lower()} on the tray", "drop", world.product, "to", "tray",
                  [len(steps) - 1]))
    return steps


def _assembly_order(world) -> tuple[str, dict | None]:
    """('', None) when the steps done so far follow the description's order, else what went wrong and,
    where both steps happened, the order hint (rules.order_hint)."""
    steps = assembly_steps(world)
    first: list = []  # the event of each step's first occurrence, or None
    for _, kind, item, key, value, _ in steps:
        hit = None
        for e in world.events_of(kind):
            if (item is None or e.data.get("item") == item) and (key is None or e.data.get(key) == value):
                if key == "at" and kind == "drop" and e.data.get("to") != "station":
                    continue
                hit = e
                break
        first.append(hit)
    for i, (label, *_rest, preds) in enumerate(steps):
        if first[i] is None:
            continue
        for j in preds:
            if first[j] is None or first[j].t > first[i].t:
                hint = order_hint(first[j], first[i]) if first[j] is not None else None
                return f"wrong order: {label} before the robot {steps[j][0]}", hint
    return "", None


def rule_assembly(task, world, outcome) -> Verdict:
    checks = ["no action the tree made fail by itself (wrong place, wrong item, empty gripper)",
              "the steps in the description's order (A, then B, then deliver both to C, assemble at D, collect)",
              "without failures: finished product delivered to Parking, tree ends with SUCCESS",
              "after an injected failure: robot at Parking with an empty tray and gripper"]
    faults = world.events_of("fault")
    if faults:
        f = faults[0].data
        return Verdict(False, f"the tree's own fault: {f['reason']}", checks)
    order, hint = _assembly_order(world)
    if order:
        return Verdict(False, order, checks, hint)
    st = world.final_state()
    injected = world.events_of("injected_failure")
    if injected:
        why = injected[0].data["reason"]
        if st["robot"]["at"] != world.home:
            return Verdict(False, f"after the failure ({why}) the robot ended at {st['robot']['at'] or 'no station'}, "
                                  f"not at {world.home}", checks)
        if st["tray"]:
            return Verdict(False, f"after the failure ({why}) the tray still holds {', '.join(st['tray'])}", checks)
        if st["gripper"]:
            return Verdict(False, f"after the failure ({why}) the gripper still holds {st['gripper']}", checks)
        return Verdict(True, f"recovered from the injected failure ({why}): back at {world.home}, tray emptied",
                       checks)
    product = st["items"].get(world.product)
    if product is None:
        return Verdict(False, f"the {world.product.lower()} was never assembled " + world.progress_note(), checks)
    if not (product == world.home or (product == "tray" and st["robot"]["at"] == world.home)):
        return Verdict(False, f"the {world.product.lower()} ended at {product}, not delivered to {world.home}", checks)
    if outcome.status != "SUCCESS":
        return Verdict(False, f"product delivered but the tree ended with {outcome.status}", checks,
                       done_at=_last_t(world, "drop"))
    return Verdict(True, f"assembled the product and delivered it to {world.home}", checks)


RULES = {
    "ordered_visits": rule_ordered_visits,
    "priority_visits": rule_priority_visits,
    "skip_unreachable": rule_skip_unreachable,
    "visits_with_arm": rule_visits_with_arm,
    "exploration": rule_exploration,
    "find_and_approach": rule_find_and_approach,
    "pick_and_place": rule_pick_and_place,
    "button_sequence": rule_button_sequence,
    "assembly": rule_assembly,
}


def judge(task: dict, world, outcome: Outcome) -> Verdict:
    kind = task.get("rule", {}).get("kind")
    rule = RULES.get(kind)
    if rule is None:
        raise KeyError(f"task {task.get('id')}: unknown rule kind {kind!r}")
    budget = float(task.get("time_budget_s", 120))
    ended = _tree_ended(outcome, budget)
    v = rule(task, world, outcome)
    if ended:
        # never ending is a failure by itself; say what the world looked like when it was stopped
        v = Verdict(False, ended + ("" if not v.reason else f"; at that point: {v.reason}"), v.checks, v.order,
                    v.done_at)
    if not v.passed and v.done_at is not None:
        v.surplus = surplus_hint(world, v.done_at)
    return v
