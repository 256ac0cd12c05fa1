"""What the language server and the VS Code extension say to each other beyond LSP itself: the
``workspace/executeCommand`` IDs the server registers, the notification it sends, and the shapes of the
arguments and replies. ``extension/src/protocol.ts`` holds the same names (``ServerCommand``,
``MonitorNotification`` and one interface per TypedDict here, field for field, ``?`` where NotRequired);
test/lsp/test_protocol_names.py checks that the two files agree. The framing and lifecycle rules of the
base protocol are in hygiene.py.
"""
# no `from __future__ import annotations`: TypedDict reads NotRequired[...] from evaluated annotations
from typing import Any, Literal, NotRequired, TypedDict

# ---- workspace/executeCommand IDs ------------------------------------------------------------------
FIX_ALL = "treewright.server.fixAll"
TREE_GRAPH = "treewright.server.treeGraph"
TASKS = "treewright.server.tasks"
GENERATE = "treewright.generate"
SIMULATE = "treewright.simulate"
MONITOR_CONNECT = "treewright.monitor.connect"
MONITOR_DISCONNECT = "treewright.monitor.disconnect"
MONITOR_BREAKPOINT = "treewright.monitor.breakpoint"
MONITOR_BLACKBOARD = "treewright.monitor.blackboard"
REPLAY_OPEN = "treewright.replay.open"

#: every command the server registers, under the key protocol.ts's ServerCommand gives it
SERVER_COMMANDS: dict[str, str] = {
    "fixAll": FIX_ALL, "treeGraph": TREE_GRAPH, "tasks": TASKS, "generate": GENERATE, "simulate": SIMULATE,
    "monitorConnect": MONITOR_CONNECT, "monitorDisconnect": MONITOR_DISCONNECT,
    "monitorBreakpoint": MONITOR_BREAKPOINT, "monitorBlackboard": MONITOR_BLACKBOARD, "replayOpen": REPLAY_OPEN,
}

#: the notification carrying live-monitor events (MonitorEvent)
MONITOR_NOTIFICATION = "treewright/monitor"

#: the code action kind of "Fix all Treewright problems" (editor.codeActionsOnSave can name it)
FIX_ALL_KIND = "source.fixAll.treewright"


# ---- shapes ----------------------------------------------------------------------------------------
class LspPosition(TypedDict):
    line: int
    character: int


class LspRange(TypedDict):
    start: LspPosition
    end: LspPosition


class FixAllArgs(TypedDict):
    uri: str


class FixAllReply(TypedDict):
    """treewright.server.fixAll: the titles of the fixes applied and the problems left (or a message when
    there was nothing to do)."""
    applied: list[str]
    remaining: int
    message: NotRequired[str]


class TreeGraphArgs(TypedDict):
    uri: str


class TreeGraphReply(TypedDict):
    """treewright.server.treeGraph: the document's trees as nested nodes (ide.tree_graph) with LSP ranges."""
    trees: list[dict[str, Any]]
    main: str | None
    wellFormed: bool
    truncated: NotRequired[bool]
    version: NotRequired[int | None]
    tooLarge: NotRequired[bool]
    notBehaviorTree: NotRequired[bool]
    message: NotRequired[str]


class GenerateArgs(TypedDict):
    uri: str
    position: LspPosition
    selection: NotRequired[LspRange]
    description: NotRequired[str]
    options: NotRequired[dict[str, Any]]


class NeedDescription(TypedDict):
    """treewright.generate found no description (no Generate comment, no selection): ask for one."""
    needDescription: Literal[True]


class GenerateResult(TypedDict):
    """treewright.generate, after inserting the tree: gen.api.GenerationResult.to_dict less the prompt,
    with the description used and the number of attempts."""
    description: str
    attempts: int
    tree: str
    ok: bool
    diagnostics: list[dict[str, Any]]
    model: dict[str, Any]
    palette_nodes: list[str]
    timing: dict[str, Any]
    tokens: dict[str, Any]
    simulation: dict[str, Any] | None
    selection: dict[str, Any] | None


class SimulateArgs(TypedDict):
    uri: str
    task: NotRequired[str]
    reportDir: str
    seeds: NotRequired[list[int]]


class NeedTask(TypedDict):
    """treewright.simulate found no task (no argument, no task comment): the tasks to pick from."""
    needTask: Literal[True]
    tasks: list[str]


class SeedReport(TypedDict):
    """One seed of a simulation (sim.report.SeedResult.to_dict)."""
    seed: int
    verdict: str
    passed: bool
    reason: str
    checks: list[Any]
    tree_status: str
    timed_out: bool
    sim_time_s: float
    wall_time_s: float
    real_time_factor: float
    ticks: int
    scenario: dict[str, Any]
    error: str | None
    failed_nodes: list[dict[str, Any]]
    final_state: dict[str, Any]
    trace: list[dict[str, Any]]
    trace_omitted: int
    events: list[dict[str, Any]]
    path: list[Any]
    images: dict[str, str]
    order: dict[str, str] | None  # a wrong order's leaves (sim.rules.Verdict.order)
    surplus: dict[str, list[str]] | None  # the leaves that acted after the job was done (Verdict.surplus)


class SimulationReport(TypedDict):
    """treewright.simulate with a task: the report (sim.report.SimulationReport.to_dict, report.json)."""
    task: str
    task_name: str
    verdict: str
    passed: bool
    reason: str
    invalid: bool
    diagnostics: list[dict[str, Any]]
    time_budget_s: float
    seeds: list[SeedReport]
    failed_nodes: list[dict[str, Any]]
    report_dir: str | None


class MonitorConnectArgs(TypedDict):
    host: NotRequired[str]
    port: NotRequired[int]
    uri: NotRequired[str]
    timeout: NotRequired[float]
    blackboard: NotRequired[bool]


class MonitorConnected(TypedDict):
    """treewright.monitor.connect's reply, and the ``connected`` event (monitor.live.Monitor); the graph
    says in ``mapped`` how many of its nodes were found in the document."""
    kind: Literal["connected"]
    endpoint: str
    uuid: str
    graph: dict[str, Any]
    state: dict[str, Any]
    breakpoints: list[int]
    changed: bool
    reconnect: bool
    t: float


class MonitorDisconnectReply(TypedDict):
    disconnected: bool


class BreakpointArgs(TypedDict):
    uid: int
    action: Literal["set", "clear", "continue", "success", "failure"]
    remove: NotRequired[bool]


class BreakpointReply(TypedDict):
    uid: int
    action: str


class ReplayArgs(TypedDict):
    path: str
    uri: NotRequired[str]
    seed: NotRequired[int]


class ReplayReply(TypedDict):
    """treewright.replay.open: a .btlog or a report.json as a timeline (monitor.timeline.Timeline.to_json)."""
    source: str
    graph: dict[str, Any]
    duration: float
    start_epoch: float | None
    notes: list[str]
    transitions: list[dict[str, Any]]
    robot_path: list[Any]


#: every shape above, by the name protocol.ts gives its interface
SHAPES: dict[str, type] = {c.__name__: c for c in (
    LspPosition, LspRange, FixAllArgs, FixAllReply, TreeGraphArgs, TreeGraphReply, GenerateArgs, NeedDescription,
    GenerateResult, SimulateArgs, NeedTask, SeedReport, SimulationReport, MonitorConnectArgs, MonitorConnected,
    MonitorDisconnectReply, BreakpointArgs, BreakpointReply, ReplayArgs, ReplayReply)}
