// The simulation report panel: verdict, per-seed results, snapshots (no scripts, strict CSP).
import * as crypto from "crypto";
import * as path from "path";
import * as vscode from "vscode";
import { Command, SimulationReport } from "./protocol";

const esc = (s: unknown) =>
  String(s ?? "").replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]!);

function images(obj: unknown, out: string[] = []): string[] {
  if (typeof obj === "string") {
    if (/\.(png|jpe?g|gif|svg)$/i.test(obj)) out.push(obj);
  } else if (Array.isArray(obj)) obj.forEach((v) => images(v, out));
  else if (obj && typeof obj === "object") Object.values(obj).forEach((v) => images(v, out));
  return out;
}

export function showReport(context: vscode.ExtensionContext, report: SimulationReport, reportDir: vscode.Uri, file: string, doc?: vscode.Uri) {
  const panel = vscode.window.createWebviewPanel(
    "treewright.report",
    `Simulation: ${file}`,
    { viewColumn: vscode.ViewColumn.Beside, preserveFocus: true },
    { enableScripts: false, enableCommandUris: [Command.openReplay], localResourceRoots: [reportDir, context.globalStorageUri] },
  );
  const nonce = crypto.randomBytes(16).toString("base64");
  const w = panel.webview;
  const seeds = report.seeds ?? [];
  const rows = seeds
    .map((r) => {
      const verdict = r.verdict ?? (r.passed ? "passed" : "failed");
      return `<tr><td>${esc(r.seed)}</td><td class="${/pass|success/i.test(String(verdict)) ? "ok" : "bad"}">${esc(
        verdict,
      )}</td><td>${esc(r.reason ?? "")}</td></tr>`;
    })
    .join("");
  const imgs = images(report)
    .map((p) => {
      const abs = path.isAbsolute(p) ? p : path.join(reportDir.fsPath, p);
      return `<figure><img src="${w.asWebviewUri(vscode.Uri.file(abs))}" alt="${esc(path.basename(p))}"><figcaption>${esc(
        path.basename(p),
      )}</figcaption></figure>`;
    })
    .join("");
  // "Replay": the trace of the headline seed in the Live tree panel, with the robot's path on the same time cursor
  const replayArgs = encodeURIComponent(JSON.stringify([vscode.Uri.joinPath(reportDir, "report.json").fsPath, doc?.toString()]));
  const replay = seeds.some((r) => Array.isArray(r.trace) && r.trace.length)
    ? `<p><a id="replay" class="button" href="command:${Command.openReplay}?${replayArgs}" title="Replay the run in the tree view, with a timeline">Replay</a></p>`
    : "";
  w.html = `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src ${w.cspSource}; style-src 'nonce-${nonce}';">
<style nonce="${nonce}">
body{font-family:var(--vscode-font-family);color:var(--vscode-foreground);padding:1em}
.ok{color:#3fb950}.bad{color:#f85149}table{border-collapse:collapse}td,th{padding:.2em .8em;border-bottom:1px solid #8884;text-align:left}
.button{display:inline-block;padding:.3em 1em;background:var(--vscode-button-background);color:var(--vscode-button-foreground);text-decoration:none;border-radius:2px}
figure{display:inline-block;margin:.5em}img{max-width:320px;border:1px solid #8886}pre{white-space:pre-wrap;font-size:90%}
</style><title>Simulation report</title></head><body>
<h2 id="verdict" class="${report.passed ? "ok" : "bad"}">${report.passed ? "PASSED" : "FAILED"} — ${esc(report.task ?? "")}</h2>
${replay}
${rows ? `<table><tr><th>seed</th><th>verdict</th><th>reason</th></tr>${rows}</table>` : ""}
${imgs ? `<h3>Snapshots</h3>${imgs}` : ""}
<details><summary>Full report (JSON)</summary><pre>${esc(JSON.stringify(report, null, 2))}</pre></details>
</body></html>`;
  return panel;
}
