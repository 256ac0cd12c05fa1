// "Live tree": a running BehaviorTree.CPP tree (Groot2 publisher) or a replay (.btlog, report.json), drawn
// by the same webview script as "Show tree" (media/tree.js) with node status colours, breakpoints, the
// blackboard and a timeline. The server does the protocol work; this file only moves messages.
import * as vscode from "vscode";
import { BreakpointArgs, LspRange, MonitorConnected, MonitorEvent, RunCommand, ServerCommand } from "./protocol";
import { treePageHtml } from "./treeView";

/** What the panel's script (media/tree.js) posts. */
type PanelMessage =
  | { type: "ready" }
  | { type: "reveal"; range?: LspRange }
  | { type: "breakpoint"; uid: number; action: BreakpointArgs["action"] };

export class LivePanel {
  private static current: LivePanel | undefined;
  private docUri: vscode.Uri | undefined;
  /** What the panel shows: a monitor's events are drawn only while it shows the live tree, not a replay. */
  mode: "live" | "replay" = "live";
  private ready: Promise<void>;
  private markReady!: () => void;

  static get(context: vscode.ExtensionContext, run: RunCommand, title: string): LivePanel {
    if (LivePanel.current) {
      LivePanel.current.panel.title = title;
      // in its own column: Beside would move it next to the active group, a new group each time it has focus
      LivePanel.current.panel.reveal(LivePanel.current.panel.viewColumn, true);
      return LivePanel.current;
    }
    const media = vscode.Uri.joinPath(context.extensionUri, "extension", "media");
    const panel = vscode.window.createWebviewPanel(
      "treewright.live",
      title,
      { viewColumn: vscode.ViewColumn.Beside, preserveFocus: true },
      { enableScripts: true, localResourceRoots: [media], retainContextWhenHidden: true },
    );
    LivePanel.current = new LivePanel(panel, media, run);
    return LivePanel.current;
  }

  private constructor(
    readonly panel: vscode.WebviewPanel,
    media: vscode.Uri,
    private readonly run: RunCommand,
  ) {
    this.ready = new Promise((r) => (this.markReady = r));
    const w = panel.webview;
    w.html = treePageHtml(w, media, "Live tree", `
<div id="break" hidden></div>
<div id="controls" hidden><button id="back" title="previous transition">◀ Step</button><button id="play">Play</button>
<button id="fwd" title="next transition">Step ▶</button><input id="cursor" type="range" min="0" value="0">
<span id="time"></span><select id="speed" title="playback speed"><option value="0.25">0.25×</option><option value="1" selected>1×</option><option value="4">4×</option><option value="16">16×</option></select></div>
<div id="legend"></div><div id="side"><div id="plot" hidden></div><div id="bb" hidden><h3>Blackboard</h3><pre></pre></div></div><div id="graph"></div>`);
    w.onDidReceiveMessage((m) => this.onMessage(m));
    panel.onDidDispose(() => {
      if (LivePanel.current === this) LivePanel.current = undefined;
    });
  }

  async post(msg: unknown) {
    await this.ready;
    await this.panel.webview.postMessage(msg);
  }

  setDocument(uri: vscode.Uri | undefined) {
    this.docUri = uri;
  }

  private async onMessage(msg: PanelMessage) {
    if (msg.type === "ready") this.markReady();
    else if (msg.type === "reveal" && msg.range && this.docUri) {
      const r = msg.range;
      const doc = await vscode.workspace.openTextDocument(this.docUri);
      const visible = vscode.window.visibleTextEditors.find((e) => e.document.uri.toString() === this.docUri!.toString());
      const ed = await vscode.window.showTextDocument(doc, { viewColumn: visible?.viewColumn ?? vscode.ViewColumn.One });
      const range = new vscode.Range(r.start.line, r.start.character, r.end.line, r.end.character);
      ed.selection = new vscode.Selection(range.start, range.start);
      ed.revealRange(range, vscode.TextEditorRevealType.InCenterIfOutsideViewport);
    } else if (msg.type === "breakpoint") {
      try {
        await this.run(ServerCommand.monitorBreakpoint, { uid: msg.uid, action: msg.action });
      } catch (err) {
        void vscode.window.showErrorMessage(`Treewright: breakpoint: ${(err as Error)?.message ?? err}`);
      }
    }
  }

  /** A `treewright/monitor` notification from the server. */
  static onEvent(ev: MonitorEvent) {
    const p = LivePanel.current;
    if (!p || !ev || p.mode !== "live") return;
    if (ev.kind === "transitions") void p.post({ type: "transitions", items: ev.items });
    else if (ev.kind === "connected")
      void p.post({ type: "graph", graph: ev.graph, state: ev.state, breakpoints: ev.breakpoints, live: true, file: ev.endpoint, note: connectedNote(ev) });
    else if (ev.kind === "blackboard") void p.post({ type: "blackboard", data: ev.data });
    else if (ev.kind === "breakpoint") void p.post({ type: "breakpoint", uid: ev.uid, name: ev.name });
    else if (ev.kind === "disconnected" || ev.kind === "note") void p.post({ type: "note", message: ev.message });
    else if (ev.kind === "stopped") void p.post({ type: "note", message: "monitor stopped" });
  }
}

function connectedNote(ev: MonitorConnected): string {
  const n = Object.keys(ev.state ?? {}).length;
  const mapped = ev.graph?.mapped ?? 0;
  const what = ev.changed ? "a new tree" : ev.reconnect ? "reconnected" : "live";
  return `${what}: ${n} nodes${mapped ? `, ${mapped} found in the open file` : ""} (right-click a node for a breakpoint)`;
}

function btDocument(): vscode.Uri | undefined {
  const ed = vscode.window.activeTextEditor;
  return ed && /\.(xml|btproj)$/i.test(ed.document.fileName) ? ed.document.uri : undefined;
}

export async function connectMonitor(context: vscode.ExtensionContext, run: RunCommand, args?: { host?: string; port?: number }) {
  const cfg = vscode.workspace.getConfiguration("treewright.monitor");
  const host = args?.host ?? cfg.get<string>("host") ?? "localhost";
  const port = args?.port ?? cfg.get<number>("port") ?? 1667;
  const doc = btDocument();
  try {
    const res = await vscode.window.withProgress(
      { location: vscode.ProgressLocation.Window, title: `Treewright: connecting to ${host}:${port}` },
      () => run(ServerCommand.monitorConnect, { host, port, uri: doc?.toString() }),
    );
    const p = LivePanel.get(context, run, `Live: ${host}:${port}`);
    p.setDocument(doc);
    p.mode = "live";
    await p.post({ type: "graph", graph: res.graph, state: res.state, breakpoints: res.breakpoints, live: true, file: `${host}:${port}`, note: connectedNote(res) });
    return res;
  } catch (err) {
    void vscode.window.showErrorMessage(`Treewright: live monitor: ${(err as Error)?.message ?? err}`);
    return undefined;
  }
}

export async function disconnectMonitor(run: RunCommand) {
  try {
    await run(ServerCommand.monitorDisconnect, {});
    await LivePanel.onEvent({ kind: "stopped" });
  } catch (err) {
    void vscode.window.showErrorMessage(`Treewright: ${(err as Error)?.message ?? err}`);
  }
}

export async function openReplay(context: vscode.ExtensionContext, run: RunCommand, file?: vscode.Uri, doc?: vscode.Uri) {
  if (!file) {
    const pick = await vscode.window.showOpenDialog({
      title: "Treewright: replay a BehaviorTree.CPP log or a simulation report",
      filters: { "BT.CPP log or Treewright report": ["btlog", "json"] },
    });
    if (!pick?.length) return undefined;
    file = pick[0];
  }
  doc = doc ?? btDocument();
  try {
    const res = await run(ServerCommand.replayOpen, { path: file.fsPath, uri: doc?.toString() });
    const p = LivePanel.get(context, run, `Replay: ${file.path.split("/").pop()}`);
    p.setDocument(doc);
    p.mode = "replay"; // a connected monitor's events no longer reach the panel (Connect shows them again)
    const notes = (res.notes ?? []).join("; ");
    await p.post({ type: "graph", graph: res.graph, live: false, file: file.path.split("/").pop(), note: notes });
    await p.post({ type: "timeline", transitions: res.transitions, duration: res.duration, robot_path: res.robot_path });
    return res;
  } catch (err) {
    void vscode.window.showErrorMessage(`Treewright: replay: ${(err as Error)?.message ?? err}`);
    return undefined;
  }
}
