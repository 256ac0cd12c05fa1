// Treewright for VS Code: finds (or sets up) the Python server, starts it and wires the commands.
import * as path from "path";
import * as vscode from "vscode";
import { ExecuteCommandRequest, LanguageClient, State } from "vscode-languageclient/node";
import { Bundle, Discovery, Found, SetupError, createManaged, discover, installExtra, readBundle, setExtensionPath } from "./environment";
import {
  Command,
  ExtraName,
  Extras,
  FixAllArgs,
  FixAllReply,
  GenerateArgs,
  GenerateReply,
  MonitorEvent,
  MonitorNotification,
  RunCommand,
  ServerCommand,
  Setting,
  SimulateArgs,
  SimulateReply,
} from "./protocol";
import { createClient } from "./server";
import { TreeViewPanel } from "./treeView";
import { showReport } from "./report";
import { LivePanel, connectMonitor, disconnectMonitor, openReplay } from "./live";

let client: LanguageClient | undefined;
let status: vscode.StatusBarItem;
let output: vscode.OutputChannel;
/** the interpreter the running server uses, what it has installed */
let current: Found | undefined;
let bundle: Bundle | undefined;
/** a setup (managed environment, an extra) in progress: one at a time */
let busy: Thenable<unknown> | undefined;
/** the managed environment is updated to the bundled wheel at most once a session */
let updateTried = false;

const log = (s: string) => output.appendLine(`[extension] ${s}`);

function setStatus(text: string, tooltip: string, error = false, command: string = Command.showOutput) {
  status.text = text;
  status.tooltip = tooltip;
  status.command = command;
  status.backgroundColor = error ? new vscode.ThemeColor("statusBarItem.errorBackground") : undefined;
  status.show();
}

async function stopClient() {
  if (!client) return;
  const c = client;
  client = undefined;
  try {
    await c.stop();
  } catch {
    /* already stopped */
  }
  await c.dispose();
}

async function startClient(context: vscode.ExtensionContext) {
  await stopClient();
  setStatus("$(sync~spin) Treewright", "Treewright: looking for a Python with treewright");
  const d = await discover(context, bundle, log);
  for (const t of d.tried) log(`  looked at ${t}`);
  let found = d.found;
  if (!found && d.managedStale && bundle && !updateTried) {
    updateTried = true;
    log(`the managed environment has treewright ${d.managedStale.probe.treewright}; updating it to the bundled ${bundle.version}`);
    if (await setUp(context, `updating Treewright's environment to ${bundle.version}`)) return;
    found = d.managedStale;
  }
  if (!found && d.named && d.managed) {
    found = d.managed;
    void vscode.window.showWarningMessage(
      `Treewright: ${d.named.python} (${d.named.source === "setting" ? "treewright.python" : d.named.source}) cannot run the server: ${d.named.problem}. Using Treewright's own environment instead.`,
    );
  }
  if (!found) {
    offerSetup(context, d);
    return;
  }
  current = found;
  log(`python from ${found.source}: ${found.python} (treewright ${found.probe.treewright}, Python ${found.probe.python.join(".")})`);
  setStatus("$(sync~spin) Treewright", "Treewright: starting the language server");
  const c = createClient(found.python, output, () =>
    setStatus("$(error) Treewright", "Treewright: the server keeps stopping; see the output channel", true),
  );
  client = c;
  c.onNotification(MonitorNotification, (ev: MonitorEvent) => LivePanel.onEvent(ev));
  c.onDidChangeState((e) => {
    if (e.newState === State.Running)
      setStatus("$(check) Treewright", `Treewright: language server running (treewright ${found!.probe.treewright}, ${found!.source}: ${found!.python})`);
    else if (e.newState === State.Starting) setStatus("$(sync~spin) Treewright", "Treewright: starting the language server");
    else setStatus("$(circle-slash) Treewright", "Treewright: language server stopped", true);
  });
  try {
    await c.start();
  } catch (err) {
    output.appendLine(`[extension] the server did not start: ${err}`);
    setStatus("$(error) Treewright", `Treewright: the server did not start: ${err}. Set treewright.python.`, true);
    void vscode.window.showErrorMessage(
      `Treewright: the language server did not start with ${found.python} (${err}). Set "treewright.python" to a Python that has treewright, or run "Treewright: Set up the Python environment".`,
    );
  }
}

const CREATE = "Create environment";
const CHOOSE = "Choose a Python…";
const SHOW_LOG = "Show log";
const RETRY = "Retry";
const SETTINGS = "Open settings";

/** No usable interpreter: say what was looked at and offer the managed environment. */
function offerSetup(context: vscode.ExtensionContext, d: Discovery) {
  current = undefined;
  setStatus("$(warning) Treewright: set up", "Treewright: no Python with treewright found; click to set one up", true, Command.setUpEnvironment);
  const what = d.named
    ? `"${d.named.source === "setting" ? "treewright.python" : d.named.source}" names ${d.named.python}, which cannot run the Treewright server: ${d.named.problem}.`
    : 'its language server needs a Python with treewright, and it found none (no "treewright.python" setting, no Python extension interpreter with treewright, no treewright on PATH).';
  const offer = bundle
    ? ` Create an environment for it in VS Code's storage? It installs the bundled treewright ${bundle.version} with lxml, pygls, lsprotocol and pyzmq from PyPI (about 7 MB).`
    : "";
  const buttons = bundle ? [CREATE, CHOOSE, SHOW_LOG] : [CHOOSE, SHOW_LOG];
  void vscode.window.showWarningMessage(`Treewright: ${what}${offer}`, ...buttons).then((pick) => onSetupChoice(context, pick));
}

async function onSetupChoice(context: vscode.ExtensionContext, pick: string | undefined) {
  if (pick === CREATE || pick === RETRY) await setUp(context);
  else if (pick === SHOW_LOG) output.show(true);
  else if (pick === SETTINGS) await vscode.commands.executeCommand("workbench.action.openSettings", "treewright.");
  else if (pick === CHOOSE) {
    const files = await vscode.window.showOpenDialog({ title: "Treewright: the Python that has treewright installed", canSelectMany: false });
    if (files?.length)
      await vscode.workspace.getConfiguration(Setting.section).update(Setting.python, files[0].fsPath, vscode.ConfigurationTarget.Global);
  }
}

/** Makes or updates the managed environment (progress, cancel, log), then starts the server with it. */
async function setUp(context: vscode.ExtensionContext, title = "setting up its Python environment"): Promise<boolean> {
  if (busy) {
    void vscode.window.showInformationMessage("Treewright: a setup is already running (see the Treewright output).");
    return false;
  }
  const job = vscode.window.withProgress(
    { location: vscode.ProgressLocation.Notification, title: `Treewright: ${title}`, cancellable: true },
    (progress, token) => createManaged(context, bundle, log, progress, token),
  );
  busy = job;
  try {
    const python = await job;
    log(`the managed environment is ready: ${python}`);
    void vscode.window.showInformationMessage(`Treewright: the Python environment is ready (treewright ${bundle?.version}).`);
    busy = undefined;
    await startClient(context);
    return true;
  } catch (err) {
    busy = undefined;
    const e = err as SetupError;
    log(`setup stopped: ${e.message}`);
    setStatus("$(warning) Treewright: set up", "Treewright: no Python with treewright; click to set one up", true, Command.setUpEnvironment);
    if (e.kind === "cancelled") {
      void vscode.window.showInformationMessage("Treewright: setup cancelled.", RETRY).then((p) => onSetupChoice(context, p));
    } else {
      const buttons = e.kind === "registry" ? [RETRY, SHOW_LOG, SETTINGS] : [RETRY, SHOW_LOG];
      void vscode.window.showErrorMessage(`Treewright: setup failed: ${e.message}`, ...buttons).then((p) => onSetupChoice(context, p));
    }
    return false;
  } finally {
    busy = undefined;
  }
}

/** Before Generate or Simulate: the extra it needs, offered with its download size. True: go on. */
async function ensureExtra(context: vscode.ExtensionContext, extra: ExtraName): Promise<boolean> {
  const missing = current?.probe.missing?.[extra] ?? [];
  if (!current || !missing.length) return true;
  const info = Extras[extra];
  const where = current.source === "managed environment" ? "Treewright's environment" : current.python;
  const pick = await vscode.window.showInformationMessage(
    `Treewright: ${info.feature} needs treewright[${extra}] (${info.brings}): ${info.download} to download. Install it into ${where}?`,
    "Install",
    "Not now",
  );
  if (pick !== "Install") return false;
  if (busy) {
    void vscode.window.showInformationMessage("Treewright: a setup is already running (see the Treewright output).");
    return false;
  }
  const python = current.python;
  const job = vscode.window.withProgress(
    { location: vscode.ProgressLocation.Notification, title: `Treewright: installing treewright[${extra}] (${info.download})`, cancellable: true },
    (progress, token) => installExtra(python, extra, missing, log, progress, token),
  );
  busy = job;
  try {
    await job;
    busy = undefined;
    await startClient(context);
    void vscode.window.showInformationMessage(`Treewright: treewright[${extra}] is installed.`);
    return true;
  } catch (err) {
    const e = err as SetupError;
    log(`installing treewright[${extra}] stopped: ${e.message}`);
    if (e.kind === "cancelled") void vscode.window.showInformationMessage(`Treewright: installing treewright[${extra}] cancelled.`);
    else void vscode.window.showErrorMessage(`Treewright: installing treewright[${extra}] failed: ${e.message}`, SHOW_LOG).then((p) => onSetupChoice(context, p));
    return false;
  } finally {
    busy = undefined;
  }
}

export const serverCommand: RunCommand = async (command, arg) => {
  if (!client || !client.isRunning())
    throw new Error(current ? "the Treewright language server is not running" : 'the Treewright language server is not set up (run "Treewright: Set up the Python environment")');
  return client.sendRequest(ExecuteCommandRequest.type, { command, arguments: [arg] });
};

function activeBtEditor(): vscode.TextEditor | undefined {
  const ed = vscode.window.activeTextEditor;
  if (!ed) {
    void vscode.window.showWarningMessage("Treewright: open a BehaviorTree.CPP XML file first.");
    return undefined;
  }
  return ed;
}

function errorText(err: unknown): string {
  const e = err as { message?: string };
  return e?.message ?? String(err);
}

async function fixAll() {
  const ed = activeBtEditor();
  if (!ed) return;
  try {
    const args: FixAllArgs = { uri: ed.document.uri.toString() };
    const res: FixAllReply = await serverCommand(ServerCommand.fixAll, args);
    if (res.message) void vscode.window.showInformationMessage(`Treewright: ${res.message}`);
    else
      void vscode.window.showInformationMessage(
        `Treewright: applied ${res.applied.length} fix${res.applied.length === 1 ? "" : "es"}; ${res.remaining} problem${res.remaining === 1 ? "" : "s"} left.`,
      );
  } catch (err) {
    void vscode.window.showErrorMessage(`Treewright: fix all failed: ${errorText(err)}`);
  }
}

async function generate(context: vscode.ExtensionContext) {
  const ed = activeBtEditor();
  if (!ed) return;
  if (!(await ensureExtra(context, "gen"))) return;
  const uri = ed.document.uri.toString();
  const position = { line: ed.selection.active.line, character: ed.selection.active.character };
  const selection = ed.selection.isEmpty
    ? undefined
    : {
        start: { line: ed.selection.start.line, character: ed.selection.start.character },
        end: { line: ed.selection.end.line, character: ed.selection.end.character },
      };
  try {
    const first: GenerateArgs = { uri, position, selection };
    let res: GenerateReply = await serverCommand(ServerCommand.generate, first);
    if (res.needDescription) {
      const description = await vscode.window.showInputBox({
        title: "Treewright: generate a behavior tree",
        prompt: "Describe what the robot should do (or write <!-- Generate: ... --> in the file)",
        ignoreFocusOut: true,
      });
      if (!description) return;
      const again: GenerateArgs = { uri, position, description };
      res = await serverCommand(ServerCommand.generate, again);
    }
    if (res.needDescription) return;
    const problems = Array.isArray(res.diagnostics) ? res.diagnostics.length : undefined;
    const chosen = typeof res.selection?.reason === "string" ? ` Chosen: ${res.selection.reason}.` : "";
    void vscode.window.showInformationMessage(
      `Treewright: inserted a generated tree${problems !== undefined ? ` (${problems} remaining problem${problems === 1 ? "" : "s"})` : ""}.${chosen}`,
    );
  } catch (err) {
    if (/cancelled/i.test(errorText(err))) void vscode.window.showInformationMessage("Treewright: generation cancelled.");
    else void vscode.window.showErrorMessage(`Treewright: generation failed: ${errorText(err)}`);
  }
}

async function simulate(context: vscode.ExtensionContext) {
  const ed = activeBtEditor();
  if (!ed) return;
  if (!(await ensureExtra(context, "sim"))) return;
  const uri = ed.document.uri.toString();
  const stamp = new Date().toISOString().replace(/[:.]/g, "-");
  const reportDir = vscode.Uri.joinPath(context.globalStorageUri, "reports", stamp);
  try {
    await vscode.workspace.fs.createDirectory(reportDir);
    const first: SimulateArgs = { uri, reportDir: reportDir.fsPath };
    let res: SimulateReply = await serverCommand(ServerCommand.simulate, first);
    if (res.needTask) {
      const tasks: string[] = res.tasks ?? [];
      if (!tasks.length) {
        void vscode.window.showErrorMessage("Treewright: no simulation tasks found (tasks/<id>/task.json).");
        return;
      }
      const task = await vscode.window.showQuickPick(tasks, {
        title: "Treewright: simulate against which task?",
        placeHolder: "Tip: a <!-- treewright-task: ID --> comment in the file skips this question",
      });
      if (!task) return;
      const again: SimulateArgs = { uri, task, reportDir: reportDir.fsPath };
      res = await serverCommand(ServerCommand.simulate, again);
    }
    if (res.needTask) return;
    showReport(context, res, reportDir, path.basename(ed.document.fileName), ed.document.uri);
    void vscode.window.showInformationMessage(`Treewright: simulation ${res.passed ? "passed" : "failed"}.`);
  } catch (err) {
    if (/cancelled/i.test(errorText(err))) void vscode.window.showInformationMessage("Treewright: simulation cancelled.");
    else void vscode.window.showErrorMessage(`Treewright: simulation failed: ${errorText(err)}`);
  }
}

/** Restarts the server when the Python extension's selected interpreter changes (it is one of the candidates). */
function watchPythonExtension(context: vscode.ExtensionContext) {
  const ext = vscode.extensions.getExtension("ms-python.python");
  if (!ext) return;
  Promise.resolve(ext.isActive ? ext.exports : ext.activate())
    .then((api: any) => {
      const ev = api?.environments?.onDidChangeActiveEnvironmentPath;
      if (typeof ev !== "function") return;
      context.subscriptions.push(
        ev(() => {
          if (current?.source === "setting" || current?.source === "TREEWRIGHT_PYTHON") return;
          log("the Python extension's interpreter changed; looking again");
          void startClient(context);
        }),
      );
    })
    .catch((e: unknown) => log(`the Python extension did not activate: ${e}`));
}

export async function activate(context: vscode.ExtensionContext) {
  output = vscode.window.createOutputChannel("Treewright");
  status = vscode.window.createStatusBarItem("treewright.status", vscode.StatusBarAlignment.Right, 100);
  status.name = "Treewright";
  status.command = Command.showOutput;
  context.subscriptions.push(output, status);
  setExtensionPath(context.extensionPath);
  bundle = readBundle(context);
  log(bundle ? `bundled wheel: ${bundle.wheel} (treewright ${bundle.version}, Requires-Python ${bundle.requiresPython || "any"})` : "this build carries no Treewright wheel");
  context.subscriptions.push(
    vscode.commands.registerCommand(Command.showOutput, () => output.show(true)),
    vscode.commands.registerCommand(Command.fixAll, fixAll),
    vscode.commands.registerCommand(Command.showTree, () => {
      const ed = activeBtEditor();
      if (ed) TreeViewPanel.show(context, ed.document, serverCommand);
    }),
    vscode.commands.registerCommand(Command.generateTree, () => generate(context)),
    vscode.commands.registerCommand(Command.simulateTree, () => simulate(context)),
    vscode.commands.registerCommand(Command.monitorConnect, (args?: { host?: string; port?: number }) =>
      connectMonitor(context, serverCommand, args),
    ),
    vscode.commands.registerCommand(Command.monitorDisconnect, () => disconnectMonitor(serverCommand)),
    vscode.commands.registerCommand(Command.openReplay, (file?: vscode.Uri | string, doc?: vscode.Uri | string) =>
      openReplay(
        context,
        serverCommand,
        typeof file === "string" ? vscode.Uri.file(file) : file,
        typeof doc === "string" ? vscode.Uri.parse(doc) : doc,
      ),
    ),
    vscode.commands.registerCommand(Command.restartServer, () => startClient(context)),
    vscode.commands.registerCommand(Command.setUpEnvironment, () => setUp(context)),
    vscode.workspace.onDidChangeConfiguration(async (e) => {
      if (e.affectsConfiguration(`${Setting.section}.${Setting.python}`)) await startClient(context);
    }),
  );
  watchPythonExtension(context);
  await startClient(context);
}

export async function deactivate() {
  if (client) await client.stop();
}
