// The one home of the names the extension shares with the Python server and with package.json:
// server command IDs (server/treewright/lsp/server.py, live.py) and the shapes of their replies,
// the extension's own command IDs and its setting names.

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
  replayOpen: "treewright.replay.open",
} as const;
export type ServerCommandId = (typeof ServerCommand)[keyof typeof ServerCommand];

/** The notification the server sends for live-monitor events. */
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

export interface GenerateArgs {
  uri: string;
  position: LspPosition;
  selection?: LspRange;
  description?: string;
  options?: Record<string, unknown>;
}
/** `treewright.generate`: either a request for a description, or what was inserted. */
export type GenerateReply =
  | { needDescription: true }
  | {
      needDescription?: undefined;
      description: string;
      attempts: number;
      diagnostics?: unknown[];
      selection?: { reason?: string };
      [key: string]: unknown;
    };

export interface SimulateArgs {
  uri: string;
  task?: string;
  reportDir: string;
  seeds?: number[];
}
/** `treewright.simulate`: either a request for a task, or the report (see server/treewright/sim/report.py). */
export type SimulateReply =
  | { needTask: true; tasks: string[] }
  | { needTask?: undefined; passed: boolean; [key: string]: unknown };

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
