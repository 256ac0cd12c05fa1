// "Treewright: Show tree": a webview drawing the document's trees as a graph (local assets only,
// strict Content-Security-Policy). Redrawn when the document changes; clicking a node reveals it.
import * as crypto from "crypto";
import * as vscode from "vscode";
import { LspRange, RunCommand, ServerCommand } from "./protocol";


/** The page of a tree panel (this one and the Live tree): tree.js and tree.css from media/, a strict
 * content security policy with a fresh nonce, the shared toolbar, then ``body``. */
export function treePageHtml(w: vscode.Webview, media: vscode.Uri, title: string, body: string): string {
  const nonce = crypto.randomBytes(16).toString("base64");
  const script = w.asWebviewUri(vscode.Uri.joinPath(media, "tree.js"));
  const style = w.asWebviewUri(vscode.Uri.joinPath(media, "tree.css"));
  return `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src ${w.cspSource} data:; style-src ${w.cspSource}; script-src 'nonce-${nonce}';">
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="stylesheet" href="${style}"><title>${title}</title></head>
<body><div id="toolbar"><span id="title"></span><span id="state"></span></div>${body}
<script nonce="${nonce}" src="${script}"></script></body></html>`;
}

export class TreeViewPanel {
  private static panels = new Map<string, TreeViewPanel>();
  private timer: NodeJS.Timeout | undefined;
  private disposables: vscode.Disposable[] = [];

  static show(context: vscode.ExtensionContext, document: vscode.TextDocument, run: RunCommand) {
    const key = document.uri.toString();
    const existing = TreeViewPanel.panels.get(key);
    if (existing) {
      existing.panel.reveal(vscode.ViewColumn.Beside);
      existing.refresh();
      return;
    }
    const media = vscode.Uri.joinPath(context.extensionUri, "extension", "media");
    const panel = vscode.window.createWebviewPanel(
      "treewright.tree",
      `Tree: ${document.uri.path.split("/").pop()}`,
      { viewColumn: vscode.ViewColumn.Beside, preserveFocus: true },
      { enableScripts: true, localResourceRoots: [media], retainContextWhenHidden: false },
    );
    TreeViewPanel.panels.set(key, new TreeViewPanel(panel, document, media, run));
  }

  private constructor(
    private readonly panel: vscode.WebviewPanel,
    private readonly document: vscode.TextDocument,
    media: vscode.Uri,
    private readonly run: RunCommand,
  ) {
    const webview = panel.webview;
    webview.html = treePageHtml(webview, media, "Behavior tree", `<div id="legend"></div><div id="graph"></div>`);
    this.disposables.push(
      webview.onDidReceiveMessage((msg) => this.onMessage(msg)),
      vscode.workspace.onDidChangeTextDocument((e) => {
        if (e.document.uri.toString() === this.document.uri.toString()) this.schedule();
      }),
      panel.onDidDispose(() => this.dispose()),
    );
  }

  private schedule() {
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.refresh(), 150);
  }

  async refresh() {
    try {
      const graph = await this.run(ServerCommand.treeGraph, { uri: this.document.uri.toString() });
      await this.panel.webview.postMessage({ type: "graph", graph, file: this.document.uri.path.split("/").pop() });
    } catch (err) {
      await this.panel.webview.postMessage({ type: "error", message: String((err as Error)?.message ?? err) });
    }
  }

  private async onMessage(msg: { type: string; range?: LspRange }) {
    if (msg.type === "ready") {
      await this.refresh();
    } else if (msg.type === "reveal" && msg.range) {
      const r = msg.range;
      const range = new vscode.Range(r.start.line, r.start.character, r.end.line, r.end.character);
      const visible = vscode.window.visibleTextEditors.find((e) => e.document.uri.toString() === this.document.uri.toString());
      const editor = await vscode.window.showTextDocument(this.document, {
        viewColumn: visible?.viewColumn ?? vscode.ViewColumn.One,
        preserveFocus: false,
      });
      const start = range.start;
      editor.selection = new vscode.Selection(start, start);
      editor.revealRange(range, vscode.TextEditorRevealType.InCenterIfOutsideViewport);
    }
  }

  private dispose() {
    TreeViewPanel.panels.delete(this.document.uri.toString());
    if (this.timer) clearTimeout(this.timer);
    this.disposables.forEach((d) => d.dispose());
  }
}
