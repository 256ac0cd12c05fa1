// Starting the Python language server: which interpreter, which command, restart policy.
import * as fs from "fs";
import * as path from "path";
import * as vscode from "vscode";
import {
  CloseAction,
  CloseHandlerResult,
  ErrorAction,
  ErrorHandler,
  ErrorHandlerResult,
  LanguageClient,
  LanguageClientOptions,
  Message,
  ServerOptions,
} from "vscode-languageclient/node";

/** The interpreter, in this order: setting `treewright.python`, env TREEWRIGHT_PYTHON,
 *  `.venv/bin/python` in a workspace folder (what `bash scripts/setup` creates), then `python3`. */
export function findPython(log: (s: string) => void): string {
  const cfg = vscode.workspace.getConfiguration("treewright");
  const folders = vscode.workspace.workspaceFolders ?? [];
  const expand = (p: string) =>
    p.replace(/\$\{workspaceFolder\}/g, folders[0]?.uri.fsPath ?? "").replace(/^~(?=$|\/)/, process.env.HOME ?? "~");
  const setting = (cfg.get<string>("python") ?? "").trim();
  if (setting) {
    log(`python from setting treewright.python: ${expand(setting)}`);
    return expand(setting);
  }
  const env = (process.env.TREEWRIGHT_PYTHON ?? "").trim();
  if (env) {
    log(`python from TREEWRIGHT_PYTHON: ${env}`);
    return env;
  }
  const bin = process.platform === "win32" ? path.join("Scripts", "python.exe") : path.join("bin", "python");
  for (const f of folders) {
    for (const dir of [f.uri.fsPath, path.dirname(f.uri.fsPath)]) {
      const cand = path.join(dir, ".venv", bin);
      if (fs.existsSync(cand)) {
        log(`python from the workspace's virtualenv: ${cand}`);
        return cand;
      }
    }
  }
  log("python: no setting and no .venv found; using python3 from PATH");
  return process.platform === "win32" ? "python" : "python3";
}

class RestartingErrorHandler implements ErrorHandler {
  private restarts: number[] = [];
  constructor(private readonly onGiveUp: () => void, private readonly log: (s: string) => void) {}

  error(_error: Error, _message: Message | undefined, count: number | undefined): ErrorHandlerResult {
    return { action: count && count <= 3 ? ErrorAction.Continue : ErrorAction.Shutdown };
  }

  closed(): CloseHandlerResult {
    const now = Date.now();
    this.restarts = this.restarts.filter((t) => now - t < 180_000);
    this.restarts.push(now);
    if (this.restarts.length > 5) {
      this.onGiveUp();
      return {
        action: CloseAction.DoNotRestart,
        message: "The Treewright server stopped 5 times in 3 minutes; see the Treewright output. Run 'Treewright: Restart language server' after fixing it.",
      };
    }
    this.log("server process ended; restarting it");
    return { action: CloseAction.Restart, handled: true };
  }
}

export function createClient(
  context: vscode.ExtensionContext,
  output: vscode.OutputChannel,
  onGiveUp: () => void,
): LanguageClient {
  const log = (s: string) => output.appendLine(`[extension] ${s}`);
  const python = findPython(log);
  const env = { ...process.env, PYTHONUNBUFFERED: "1" };
  const serverOptions: ServerOptions = {
    command: python,
    args: ["-m", "treewright", "serve", "--stdio"],
    options: { env, cwd: vscode.workspace.workspaceFolders?.[0]?.uri.fsPath },
  };
  const clientOptions: LanguageClientOptions = {
    documentSelector: [
      { scheme: "file", language: "xml" },
      { scheme: "untitled", language: "xml" },
      { scheme: "file", pattern: "**/*.btproj" },
    ],
    synchronize: { configurationSection: "treewright" },
    outputChannel: output,
    errorHandler: new RestartingErrorHandler(onGiveUp, log),
    initializationOptions: { settings: vscode.workspace.getConfiguration("treewright") },
  };
  void context;
  return new LanguageClient("treewright", "Treewright", serverOptions, clientOptions);
}
