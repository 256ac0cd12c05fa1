// Starting the Python language server: the command and the restart policy (the interpreter comes from environment.ts).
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

/** A client for the server run by `python` (found by environment.ts). */
export function createClient(python: string, output: vscode.OutputChannel, onGiveUp: () => void): LanguageClient {
  const log = (s: string) => output.appendLine(`[extension] ${s}`);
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
  return new LanguageClient("treewright", "Treewright", serverOptions, clientOptions);
}
