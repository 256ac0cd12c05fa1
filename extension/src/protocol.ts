// The one home of the names the extension shares with the Python server and with package.json:
// server command IDs and the shapes of their arguments and replies (the Python side is
// server/treewright/lsp/protocol.py: ServerCommand there is SERVER_COMMANDS, each interface here a TypedDict
// of the same name and fields, `?` where NotRequired; test/lsp/test_protocol_names.py checks that they
// agree), the extension's own command IDs and its setting names.

/** `workspace/executeCommand` IDs the Python server registers. */
export const ServerCommand = {
  fixAll: "treewright.server.fixAll",
  treeGraph: "treewright.server.treeGraph",
  tasks: "treewright.server.tasks",
  generate: "treewright.generate",
  simulate: "treewright.simulate",
  monitorConnect: "treewright.monitor.connect",
  monitorDisconnect: "treewright.monitor.disconnect",
  monitorBreakpoint: "treewright.monitor.breakpoint",
  monitorBlackboard: "treewright.monitor.blackboard",
  replayOpen: "treewright.replay.open",
} as const;
export type ServerCommandId = (typeof ServerCommand)[keyof typeof ServerCommand];

/** The notification the server sends for live-monitor events (MonitorEvent). */
export const MonitorNotification = "treewright/monitor";

export interface LspPosition {
  line: number;
  character: number;
}
export interface LspRange {
  start: LspPosition;
  end: LspPosition;
}

export interface FixAllArgs {
  uri: string;
}
/** `treewright.server.fixAll`: the titles of the fixes applied and the problems left (or a message
 *  when there was nothing to do). */
export interface FixAllReply {
  applied: string[];
  remaining: number;
  message?: string;
}

export interface TreeGraphArgs {
  uri: string;
}
/** `treewright.server.treeGraph`: the document's trees as nested nodes with LSP ranges (media/tree.js draws them). */
export interface TreeGraphReply {
  trees: Record<string, unknown>[];
  main: string | null;
  wellFormed: boolean;
  truncated?: boolean;
  version?: number | null;
  tooLarge?: boolean;
  notBehaviorTree?: boolean;
  message?: string;
}

export interface GenerateArgs {
  uri: string;
  position: LspPosition;
  selection?: LspRange;
  description?: string;
  options?: Record<string, unknown>;
}
/** `treewright.generate` found no description (no Generate comment, no selection): ask for one. */
export interface NeedDescription {
  needDescription: true;
}
/** `treewright.generate`, after inserting the tree. */
export interface GenerateResult {
  needDescription?: undefined;
  description: string;
  attempts: number;
  tree: string;
  ok: boolean;
  diagnostics: Record<string, unknown>[];
  model: Record<string, unknown>;
  palette_nodes: string[];
  timing: Record<string, unknown>;
  tokens: Record<string, unknown>;
  simulation: Record<string, unknown> | null;
  selection: { reason?: string; [key: string]: unknown } | null;
}
export type GenerateReply = NeedDescription | GenerateResult;

export interface SimulateArgs {
  uri: string;
  task?: string;
  reportDir: string;
  seeds?: number[];
}
/** `treewright.simulate` found no task (no argument, no task comment): the tasks to pick from. */
export interface NeedTask {
  needTask: true;
  tasks: string[];
}
/** One seed of a simulation (server/treewright/sim/report.py, SeedResult.to_dict). */
export interface SeedReport {
  seed: number;
  verdict: string;
  passed: boolean;
  reason: string;
  checks: unknown[];
  tree_status: string;
  timed_out: boolean;
  sim_time_s: number;
  wall_time_s: number;
  real_time_factor: number;
  ticks: number;
  scenario: Record<string, unknown>;
  error: string | null;
  failed_nodes: Record<string, unknown>[];
  final_state: Record<string, unknown>;
  trace: Record<string, unknown>[];
  trace_omitted: number;
  events: Record<string, unknown>[];
  path: unknown[];
  images: Record<string, string>;
  order: Record<string, string> | null;
  surplus: Record<string, string[]> | null;
}
/** `treewright.simulate` with a task: the report (SimulationReport.to_dict, also report.json). */
export interface SimulationReport {
  needTask?: undefined;
  task: string;
  task_name: string;
  verdict: string;
  passed: boolean;
  reason: string;
  invalid: boolean;
  diagnostics: Record<string, unknown>[];
  time_budget_s: number;
  seeds: SeedReport[];
  failed_nodes: Record<string, unknown>[];
  report_dir: string | null;
}
export type SimulateReply = NeedTask | SimulationReport;

export interface MonitorConnectArgs {
  host?: string;
  port?: number;
  uri?: string;
  timeout?: number;
  blackboard?: boolean;
}
/** `treewright.monitor.connect`'s reply and the `connected` event; `graph.mapped`: nodes found in the document. */
export interface MonitorConnected {
  kind: "connected";
  endpoint: string;
  uuid: string;
  graph: { mapped?: number; [key: string]: unknown };
  state: Record<string, unknown>;
  breakpoints: number[];
  changed: boolean;
  reconnect: boolean;
  t: number;
}
/** A `treewright/monitor` notification (server/treewright/monitor/live.py). */
export type MonitorEvent =
  | MonitorConnected
  | { kind: "transitions"; items: unknown[] }
  | { kind: "blackboard"; data: unknown }
  | { kind: "breakpoint"; uid: number; name: string }
  | { kind: "disconnected" | "note"; message: string }
  | { kind: "stopped" };
export interface MonitorDisconnectReply {
  disconnected: boolean;
}
export interface BreakpointArgs {
  uid: number;
  action: "set" | "clear" | "continue" | "success" | "failure";
  remove?: boolean;
}
export interface BreakpointReply {
  uid: number;
  action: string;
}
export interface ReplayArgs {
  path: string;
  uri?: string;
  seed?: number;
}
/** `treewright.replay.open`: a .btlog or a report.json as a timeline. */
export interface ReplayReply {
  source: string;
  graph: Record<string, unknown>;
  duration: number;
  start_epoch: number | null;
  notes: string[];
  transitions: Record<string, unknown>[];
  robot_path: unknown[];
}

/** What each server command takes and answers. */
export interface ServerArgs {
  "treewright.server.fixAll": FixAllArgs;
  "treewright.server.treeGraph": TreeGraphArgs;
  "treewright.server.tasks": Record<string, never>;
  "treewright.generate": GenerateArgs;
  "treewright.simulate": SimulateArgs;
  "treewright.monitor.connect": MonitorConnectArgs;
  "treewright.monitor.disconnect": Record<string, never>;
  "treewright.monitor.breakpoint": BreakpointArgs;
  "treewright.monitor.blackboard": Record<string, never>;
  "treewright.replay.open": ReplayArgs;
}
export interface ServerReplies {
  "treewright.server.fixAll": FixAllReply;
  "treewright.server.treeGraph": TreeGraphReply;
  "treewright.server.tasks": string[];
  "treewright.generate": GenerateReply;
  "treewright.simulate": SimulateReply;
  "treewright.monitor.connect": MonitorConnected;
  "treewright.monitor.disconnect": MonitorDisconnectReply;
  "treewright.monitor.breakpoint": BreakpointReply;
  "treewright.monitor.blackboard": Record<string, unknown>;
  "treewright.replay.open": ReplayReply;
}
/** Runs a server command (extension.ts's serverCommand; the panels take it as an argument). */
export type RunCommand = <C extends ServerCommandId>(command: C, arg: ServerArgs[C]) => Promise<ServerReplies[C]>;

/** The extension's own commands (package.json `contributes.commands`). */
export const Command = {
  fixAll: "treewright.fixAll",
  showTree: "treewright.showTree",
  generateTree: "treewright.generateTree",
  simulateTree: "treewright.simulateTree",
  monitorConnect: "treewright.monitorConnect",
  monitorDisconnect: "treewright.monitorDisconnect",
  openReplay: "treewright.openReplay",
  restartServer: "treewright.restartServer",
  setUpEnvironment: "treewright.setUpEnvironment",
  showOutput: "treewright.showOutput",
} as const;

/** Settings the extension itself reads (the server reads the whole `treewright` section). */
export const Setting = {
  section: "treewright",
  python: "python",
  pipArgs: "install.pipArgs",
} as const;

/** The optional parts of the Python package (`pip install "treewright[gen]"`) and what each brings.
 *  Download sizes: the wheels pip fetches for server/requirements-*.txt on Linux x86_64, CPython 3.11
 *  (sim: pybullet 103 MB, numpy 17 MB, matplotlib 10 MB, pillow 7 MB and their small dependencies;
 *  gen: torch with its CUDA runtime wheels about 5.4 GB (measured when the stack was set up), plus sim). */
export const Extras = {
  gen: {
    feature: "Generate BT from description",
    brings: "PyTorch, transformers, the embedded Gemma 3 270M model and the simulator",
    download: "about 5.5 GB",
  },
  sim: {
    feature: "Simulate tree",
    brings: "PyBullet, NumPy, Matplotlib and Pillow",
    download: "about 145 MB",
  },
} as const;
export type ExtraName = keyof typeof Extras;
