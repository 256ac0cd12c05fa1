// Treewright for VS Code: starts the Python language server and wires the commands.
import * as path from "path";
import * as vscode from "vscode";
import { ExecuteCommandRequest, LanguageClient, State } from "vscode-languageclient/node";
import { createClient } from "./server";
import { TreeViewPanel } from "./treeView";
import { showReport } from "./report";
import { LivePanel, connectMonitor, disconnectMonitor, openReplay } from "./live";

let client: LanguageClient | undefined;
let status: vscode.StatusBarItem;
let output: vscode.OutputChannel;

function setStatus(text: string, tooltip: string, error = false) {
  status.text = text;
  status.tooltip = tooltip;
  status.backgroundColor = error ? new vscode.ThemeColor("statusBarItem.errorBackground") : undefined;
  status.show();
}

async function startClient(context: vscode.ExtensionContext) {
  setStatus("$(sync~spin) Treewright", "Treewright: starting the language server");
  const c = createClient(context, output, () =>
    setStatus("$(error) Treewright", "Treewright: the server keeps stopping; see the output channel", true),
  );
  client = c;
  c.onNotification("treewright/monitor", (ev) => LivePanel.onEvent(ev));
  c.onDidChangeState((e) => {
    if (e.newState === State.Running) setStatus("$(check) Treewright", "Treewright: language server running");
    else if (e.newState === State.Starting) setStatus("$(sync~spin) Treewright", "Treewright: starting the language server");
    else setStatus("$(circle-slash) Treewright", "Treewright: language server stopped", true);
  });
  try {
    await c.start();
  } catch (err) {
    output.appendLine(`[extension] the server did not start: ${err}`);
    setStatus("$(error) Treewright", `Treewright: the server did not start: ${err}. Set treewright.python.`, true);
    void vscode.window.showErrorMessage(
      `Treewright: the language server did not start (${err}). Set "treewright.python" to the Python that has treewright installed (bash scripts/setup creates .venv).`,
    );
  }
}

export async function serverCommand<T = any>(command: string, arg: unknown): Promise<T> {
  if (!client || !client.isRunning()) throw new Error("the Treewright language server is not running");
  return client.sendRequest(ExecuteCommandRequest.type, { command, arguments: [arg] }) as Promise<T>;
}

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
    const res = await serverCommand<{ applied: string[]; remaining: number; message?: string }>(
      "treewright.server.fixAll",
      { uri: ed.document.uri.toString() },
    );
    if (res.message) void vscode.window.showInformationMessage(`Treewright: ${res.message}`);
    else
      void vscode.window.showInformationMessage(
        `Treewright: applied ${res.applied.length} fix${res.applied.length === 1 ? "" : "es"}; ${res.remaining} problem${res.remaining === 1 ? "" : "s"} left.`,
      );
  } catch (err) {
    void vscode.window.showErrorMessage(`Treewright: fix all failed: ${errorText(err)}`);
  }
}

async function generate() {
  const ed = activeBtEditor();
  if (!ed) return;
  const uri = ed.document.uri.toString();
  const position = { line: ed.selection.active.line, character: ed.selection.active.character };
  const selection = ed.selection.isEmpty
    ? undefined
    : {
        start: { line: ed.selection.start.line, character: ed.selection.start.character },
        end: { line: ed.selection.end.line, character: ed.selection.end.character },
      };
  try {
    let res = await serverCommand<any>("treewright.generate", { uri, position, selection });
    if (res?.needDescription) {
      const description = await vscode.window.showInputBox({
        title: "Treewright: generate a behavior tree",
        prompt: "Describe what the robot should do (or write <!-- Generate: ... --> in the file)",
        ignoreFocusOut: true,
      });
      if (!description) return;
      res = await serverCommand<any>("treewright.generate", { uri, position, description });
    }
    const problems = Array.isArray(res?.diagnostics) ? res.diagnostics.length : undefined;
    const chosen = typeof res?.selection?.reason === "string" ? ` Chosen: ${res.selection.reason}.` : "";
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
  const uri = ed.document.uri.toString();
  const stamp = new Date().toISOString().replace(/[:.]/g, "-");
  const reportDir = vscode.Uri.joinPath(context.globalStorageUri, "reports", stamp);
  try {
    await vscode.workspace.fs.createDirectory(reportDir);
    let res = await serverCommand<any>("treewright.simulate", { uri, reportDir: reportDir.fsPath });
    if (res?.needTask) {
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
      res = await serverCommand<any>("treewright.simulate", { uri, task, reportDir: reportDir.fsPath });
    }
    showReport(context, res, reportDir, path.basename(ed.document.fileName), ed.document.uri);
    void vscode.window.showInformationMessage(`Treewright: simulation ${res?.passed ? "passed" : "failed"}.`);
  } catch (err) {
    if (/cancelled/i.test(errorText(err))) void vscode.window.showInformationMessage("Treewright: simulation cancelled.");
    else void vscode.window.showErrorMessage(`Treewright: simulation failed: ${errorText(err)}`);
  }
}

export async function activate(context: vscode.ExtensionContext) {
  output = vscode.window.createOutputChannel("Treewright");
  status = vscode.window.createStatusBarItem("treewright.status", vscode.StatusBarAlignment.Right, 100);
  status.name = "Treewright";
  status.command = "treewright.showOutput";
  context.subscriptions.push(output, status);
  context.subscriptions.push(
    vscode.commands.registerCommand("treewright.showOutput", () => output.show(true)),
    vscode.commands.registerCommand("treewright.fixAll", fixAll),
    vscode.commands.registerCommand("treewright.showTree", () => {
      const ed = activeBtEditor();
      if (ed) TreeViewPanel.show(context, ed.document, serverCommand);
    }),
    vscode.commands.registerCommand("treewright.generateTree", generate),
    vscode.commands.registerCommand("treewright.simulateTree", () => simulate(context)),
    vscode.commands.registerCommand("treewright.monitorConnect", (args?: { host?: string; port?: number }) =>
      connectMonitor(context, serverCommand, args),
    ),
    vscode.commands.registerCommand("treewright.monitorDisconnect", () => disconnectMonitor(serverCommand)),
    vscode.commands.registerCommand("treewright.openReplay", (file?: vscode.Uri | string, doc?: vscode.Uri | string) =>
      openReplay(
        context,
        serverCommand,
        typeof file === "string" ? vscode.Uri.file(file) : file,
        typeof doc === "string" ? vscode.Uri.parse(doc) : doc,
      ),
    ),
    vscode.commands.registerCommand("treewright.restartServer", async () => {
      if (client) {
        try {
          await client.stop();
        } catch {
          /* already stopped */
        }
        await client.dispose();
      }
      await startClient(context);
    }),
    vscode.workspace.onDidChangeConfiguration(async (e) => {
      if (e.affectsConfiguration("treewright.python")) {
        await vscode.commands.executeCommand("treewright.restartServer");
      }
    }),
  );
  await startClient(context);
}

export async function deactivate() {
  if (client) await client.stop();
}
