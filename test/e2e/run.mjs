// End-to-end test of the packaged Treewright extension in a real VS Code (code-server 4.139.1),
// driven by Debian's Chromium through playwright-core. Run by scripts/e2e, which installs the tools.
//
//   node test/e2e/run.mjs --vsix X.vsix --out DIR --python PY
//
// Prints one line per check and closes with "N passed, N failed"; exits 1 on any failure.
// Screenshots of each step land in DIR for people to look at.
import { execFileSync, spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, "..", "..");
const args = Object.fromEntries(
  process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith("--") ? [...acc, [a.slice(2), all[i + 1]]] : acc), []),
);
const tools = process.env.TREEWRIGHT_E2E_TOOLS ?? path.join(process.env.TREEWRIGHT_CACHE ?? path.join(os.homedir(), ".cache", "treewright"), "e2e-tools");
const require = createRequire(path.join(tools, "package.json"));
const { chromium } = require("playwright-core");
const codeServer = path.join(tools, "node_modules", ".bin", "code-server");
const out = path.resolve(args.out ?? path.join(repo, "build", "e2e"));
const python = args.python ?? path.join(repo, ".venv", "bin", "python");
const vsix = args.vsix;
const chromiumPath = process.env.CHROMIUM ?? "/usr/bin/chromium";

const results = [];
let shot = 0;
let serverProc = null; // code-server, in its own process group
const t0 = Date.now();
function record(name, ok, detail = "") {
  results.push({ name, ok, detail });
  const t = ((Date.now() - t0) / 1000).toFixed(1).padStart(6);
  console.log(`${ok ? "PASS" : "FAIL"} [${t} s] ${name}${detail ? `: ${detail}` : ""}`);
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on("error", reject);
  });
}

async function freePortPair() {
  const canListen = (p) => new Promise((resolve) => {
    const s = net.createServer();
    s.once("error", () => resolve(false));
    s.listen(p, "0.0.0.0", () => s.close(() => resolve(true)));
  });
  for (let i = 0; i < 50; i++) {
    const p = 20000 + Math.floor(Math.random() * 40000);
    if ((await canListen(p)) && (await canListen(p + 1))) return p;
  }
  throw new Error("no free port pair for the live monitor");
}

/** test/monitor/bt_runner.py: a BehaviorTree.CPP tree with a Groot2Publisher (and a FileLogger2 writing `log`
 * unless it is "-"); send(cmd) answers a line. */
function startRunner(tree, port, log = "-") {
  const proc = spawn(python, ["-u", path.join(repo, "test", "monitor", "bt_runner.py"), tree, String(port), log],
    { stdio: ["pipe", "pipe", "ignore"] });
  let buf = "";
  const waiters = [];
  proc.stdout.on("data", (d) => {
    buf += d.toString();
    let k;
    while ((k = buf.indexOf("\n")) >= 0) {
      const line = buf.slice(0, k);
      buf = buf.slice(k + 1);
      const w = waiters.findIndex((x) => line.startsWith(x.prefix));
      if (w >= 0) waiters.splice(w, 1)[0].resolve(line);
    }
  });
  const expect = (prefix, ms = 20_000) => new Promise((resolve) => {
    const w = { prefix, resolve };
    waiters.push(w);
    setTimeout(() => {
      const k = waiters.indexOf(w); // a waiter that timed out takes no later line
      if (k >= 0) waiters.splice(k, 1);
      resolve(null);
    }, ms);
  });
  const ready = expect("ready");
  return {
    ready,
    send: (cmd, answer, ms) => {
      const p = answer ? expect(answer, ms) : Promise.resolve(null);
      proc.stdin.write(cmd + "\n");
      return p;
    },
    stop: () => { try { proc.stdin.write("quit\n"); } catch { /* gone */ } setTimeout(() => proc.kill("SIGKILL"), 2000).unref(); },
    exited: new Promise((resolve) => proc.on("exit", resolve)),
  };
}

/** A real FileLogger2 log of data/tree1.xml: four single ticks 0.8 s apart (a replay that lasts 2.4 s), then
 * quit (the logger's destructor writes what is left; no flush() racing its writer thread). */
async function writeBtlog(file) {
  const r = startRunner(path.join(repo, "test", "monitor", "data", "tree1.xml"), await freePortPair(), file);
  try {
    if (!(await r.ready)) throw new Error("bt_runner did not start");
    for (let i = 0; i < 4; i++) {
      if (i) await new Promise((res) => setTimeout(res, 800));
      if (!(await r.send("tick", "ticked"))) throw new Error("bt_runner did not tick");
    }
  } finally {
    r.stop();
  }
  await r.exited;
}

/** What the server's Timeline says each node's status is at each time of a replay (0, every transition's
 * time, the end), as the panel writes it in data-status ("STATUS" or "IDLE/LAST"), and the robot path. */
function replaySpecs(files) {
  const code = `
import json, sys
from treewright.monitor import open_replay
out = {}
for p in sys.argv[1:]:
    tl = open_replay(p)
    js = tl.to_json()
    times = sorted({0.0, js["duration"]} | {x["t"] for x in js["transitions"]})
    st = lambda t: {str(u): s["status"] + ("/" + s["last"] if s["last"] else "") for u, s in tl.state_at(t + 5e-7).items()}
    out[p] = {"duration": js["duration"], "times": times, "states": [st(t) for t in times], "path": js["robot_path"],
              "transitions": len(js["transitions"]), "notes": js["notes"]}
print(json.dumps(out))`;
  return JSON.parse(execFileSync(python, ["-c", code, ...files]).toString());
}

async function waitHealthy(port, ms) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    try {
      const r = await fetch(`http://127.0.0.1:${port}/healthz`);
      if (r.ok) return true;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 250));
  }
  return false;
}

/** What the Python checker says about the fixture: the counts the Problems item must show. */
function expectedCounts(ws) {
  const code = `
import json, sys, glob
from treewright.bt.palette import Palette
from treewright.check import check_text
from treewright.check.diagnostic import Severity
pal = Palette.from_files(sorted(glob.glob(sys.argv[2])))
_, ds = check_text(open(sys.argv[1]).read(), pal)
print(json.dumps({"errors": sum(d.severity == Severity.ERROR for d in ds), "warnings": sum(d.severity == Severity.WARNING for d in ds),
  "codes": [d.code for d in ds]}))`;
  return JSON.parse(execFileSync(python, ["-c", code, path.join(ws, "broken.xml"), path.join(ws, "palettes", "*.xml")]).toString());
}

async function main() {
  if (!vsix || !fs.existsSync(vsix)) throw new Error(`no .vsix at ${vsix}`);
  fs.mkdirSync(out, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "treewright-e2e-"));
  const ws = path.join(tmp, "workspace");
  fs.cpSync(path.join(here, "workspace"), ws, { recursive: true });
  const settingsFile = path.join(ws, ".vscode", "settings.json");
  const settings = JSON.parse(fs.readFileSync(settingsFile, "utf8"));
  settings["treewright.python"] = python;
  // generation with a tiny offline model (the generation tests' builder): the real code path, in seconds
  const tiny = path.join(tmp, "tiny-model");
  execFileSync(python, ["-c", "import sys; sys.path.insert(0, sys.argv[1]); from tiny import build_tiny_model; build_tiny_model(sys.argv[2])",
    path.join(repo, "test", "gen"), tiny], { stdio: ["ignore", "ignore", "inherit"] });
  settings["treewright.model"] = tiny;
  settings["treewright.generateOptions"] = { max_new_tokens: 160, repair: 0 };
  settings["treewright.simulationSeeds"] = [1, 2];
  // live monitor: a real BehaviorTree.CPP process (behaviortreepy) with a Groot2 publisher on a free port pair
  const livePort = await freePortPair();
  settings["treewright.monitor.host"] = "127.0.0.1";
  settings["treewright.monitor.port"] = livePort;
  fs.copyFileSync(path.join(repo, "test", "monitor", "data", "tree1.xml"), path.join(ws, "live.xml"));
  // replay: a real .btlog of the same tree, and a simulation report.json from the CLI (seed 2; the editor's own
  // simulation below shows seed 1, so a robot path left over from that replay would have the wrong length)
  const btlog = path.join(ws, "replay.btlog");
  await writeBtlog(btlog);
  const simDir = path.join(ws, "sim");
  const sim = spawnSync(python, ["-m", "treewright", "simulate", path.join(ws, "nav.xml"), "--seed", "2", "--report", simDir],
    { encoding: "utf8" });
  if (!fs.existsSync(path.join(simDir, "report.json"))) throw new Error(`treewright simulate wrote no report: ${sim.stderr}`);
  const specs = replaySpecs([btlog, path.join(simDir, "report.json")]);
  const logSpec = specs[btlog], simSpec = specs[path.join(simDir, "report.json")];
  console.log(`replay fixtures: ${logSpec.transitions} transitions in ${logSpec.duration} s; report ${simSpec.transitions} transitions, ${simSpec.path.length} path samples`);
  fs.writeFileSync(settingsFile, JSON.stringify(settings, null, 2));
  const userData = path.join(tmp, "user-data");
  const extDir = path.join(tmp, "extensions");
  const env = {
    ...process.env,
    XDG_CONFIG_HOME: path.join(tmp, "xdg-config"),
    XDG_DATA_HOME: path.join(tmp, "xdg-data"),
    XDG_CACHE_HOME: path.join(tmp, "xdg-cache"),
  };
  const userSettings = path.join(userData, "User");
  fs.mkdirSync(userSettings, { recursive: true });
  fs.writeFileSync(path.join(userSettings, "settings.json"), JSON.stringify({ "workbench.colorTheme": "Default Dark Modern", "telemetry.telemetryLevel": "off" }));
  const expected = expectedCounts(ws);
  console.log(`fixture: ${JSON.stringify(expected)}`);

  execFileSync(codeServer, ["--user-data-dir", userData, "--extensions-dir", extDir, "--install-extension", vsix], { env, stdio: "inherit" });
  const installed = fs.readdirSync(extDir).some((d) => d.startsWith("treewright.treewright"));
  record("vsix installs into code-server", installed, fs.readdirSync(extDir).join(", "));

  const port = await freePort();
  const cfg = path.join(tmp, "config.yaml");
  fs.writeFileSync(cfg, "auth: none\n");
  const logFile = fs.openSync(path.join(out, "code-server.log"), "w");
  const server = (serverProc = spawn(
    codeServer,
    ["--bind-addr", `127.0.0.1:${port}`, "--auth", "none", "--disable-telemetry", "--disable-update-check",
     "--disable-workspace-trust", "--user-data-dir", userData, "--extensions-dir", extDir, "--config", cfg, ws],
    { env, detached: true, stdio: ["ignore", logFile, logFile] },
  ));
  let browser;
  try {
    if (!(await waitHealthy(port, 60_000))) throw new Error("code-server did not become healthy in 60 s");
    browser = await chromium.launchPersistentContext(path.join(tmp, "chromium"), {
      executablePath: chromiumPath,
      headless: true,
      viewport: { width: 1400, height: 900 },
      args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
             "--disable-component-update", "--disable-sync"],
    });
    const page = browser.pages()[0] ?? (await browser.newPage());
    const snap = async (name) => page.screenshot({ path: path.join(out, `${String(++shot).padStart(2, "0")}-${name}.png`) }).catch(() => {});
    await page.goto(`http://127.0.0.1:${port}/?folder=${encodeURIComponent(ws)}`);
    await page.locator(".monaco-workbench").waitFor({ timeout: 60_000 });
    await page.locator(".explorer-folders-view .monaco-list-row", { hasText: "broken.xml" }).first().click({ timeout: 60_000 });
    const editor = page.locator(".part.editor .monaco-editor").first();
    await editor.waitFor({ timeout: 30_000 });

    // 1. squiggles and the Problems count
    const squiggle = page.locator(".part.editor .squiggly-error");
    let ok = await squiggle.first().waitFor({ timeout: 90_000 }).then(() => true, () => false);
    await snap("squiggles");
    record("error squiggle appears", ok);
    const problems = page.locator("#status\\.problems");
    const label = async () => (await problems.getAttribute("aria-label", { timeout: 1000 }).catch(() => "")) ?? "";
    const errorsIn = (s) => Number((/Errors?: (\d+)/.exec(s) ?? [0, 0])[1]);
    let lab = "";
    for (let i = 0; i < 100 && errorsIn(lab) !== expected.errors; i++) {
      lab = await label();
      await page.waitForTimeout(200);
    }
    record("Problems count matches the checker", errorsIn(lab) === expected.errors, `status bar "${lab}", expected ${expected.errors} errors`);
    const statusItem = page.locator('[id$="treewright.status"]');
    const statusText = (await statusItem.innerText({ timeout: 5000 }).catch(() => "")) ?? "";
    record("status bar shows the server state", /Treewright/.test(statusText), statusText.trim());

    // 2. quick fix: the rename fixes the text and its squiggle goes
    await editor.click();
    await page.keyboard.press("Control+G");
    await page.keyboard.type("4:10");
    await page.keyboard.press("Enter");
    await page.waitForTimeout(300);
    await page.keyboard.press("Control+.");
    const fixItem = page.locator(".action-widget .monaco-list-row", { hasText: "Rename to RetryUntilSuccessful" }).first();
    ok = await fixItem.waitFor({ timeout: 20_000 }).then(() => true, () => false);
    await snap("quick-fix-menu");
    record("quick fix offered at the squiggle", ok);
    if (ok) await fixItem.click();
    const viewText = async () =>
      ((await page.locator(".part.editor .view-lines").first().innerText({ timeout: 5000 }).catch(() => "")) ?? "").replace(/\u00a0/g, " ");
    let text = "";
    for (let i = 0; i < 50 && !/RetryUntilSuccessful num_attempts/.test(text); i++) {
      text = await viewText();
      await page.waitForTimeout(200);
    }
    record("quick fix changes the text", /RetryUntilSuccessful num_attempts/.test(text) && !/RetryUntilSuccesful /.test(text));
    for (let i = 0; i < 100 && errorsIn(lab) !== expected.errors - 1; i++) {
      lab = await label();
      await page.waitForTimeout(200);
    }
    await snap("after-quick-fix");
    record("its squiggle goes (one error fewer)", errorsIn(lab) === expected.errors - 1, `"${lab}"`);

    // 3. completion lists palette nodes where a child may go (the blank line 8)
    await page.keyboard.press("Control+G");
    await page.keyboard.type("8:7");
    await page.keyboard.press("Enter");
    await page.waitForTimeout(300);
    await page.keyboard.type("<");
    const suggest = page.locator(".part.editor .suggest-widget .monaco-list-row");
    ok = await suggest.first().waitFor({ timeout: 20_000 }).then(() => true, () => false);
    if (!ok) {
      await page.keyboard.press("Control+Space");
      ok = await suggest.first().waitFor({ timeout: 20_000 }).then(() => true, () => false);
    }
    await page.keyboard.type("Hov");
    const hover = page.locator(".part.editor .suggest-widget .monaco-list-row", { hasText: "HoverInPlace" });
    const hasPalette = await hover.first().waitFor({ timeout: 10_000 }).then(() => true, () => false);
    await snap("completion");
    record("completion shows palette nodes", ok && hasPalette);
    if (hasPalette) {
      await page.keyboard.press("Enter");
      for (let i = 0; i < 30 && !/<HoverInPlace seconds=""/.test(text); i++) {
        text = await viewText();
        await page.waitForTimeout(200);
      }
      record("accepting it inserts the node with its required port", /<HoverInPlace seconds=""\/>/.test(text), text.split("\n").find((l) => l.includes("HoverInPlace")) ?? "");
    } else {
      await page.keyboard.press("Escape");
    }

    // 4. the tree view
    await page.keyboard.press("Escape");
    await page.keyboard.press("F1");
    await page.keyboard.type("Treewright: Show tree");
    await page.waitForTimeout(500);
    await page.keyboard.press("Enter");
    const tab = page.locator(".tab", { hasText: "Tree: broken.xml" });
    ok = await tab.first().waitFor({ timeout: 20_000 }).then(() => true, () => false);
    let nodes = 0;
    let types = [];
    for (let i = 0; i < 100 && nodes === 0; i++) {
      for (const f of page.frames()) {
        try {
          const n = await f.locator("svg.graph g.node").count();
          if (n > 0) {
            nodes = n;
            types = await f.locator("svg.graph g.node").evaluateAll((els) => els.map((e) => e.dataset.type));
          }
        } catch {
          /* frame gone */
        }
      }
      if (!nodes) await page.waitForTimeout(200);
    }
    await snap("tree-view");
    record("tree view opens and draws the nodes", ok && nodes > 0 && types.includes("RetryUntilSuccessful"), `${nodes} nodes: ${types.join(", ")}`);

    const graphFrame = async () => {
      for (const f of page.frames()) {
        try {
          if (await f.locator("svg.graph g.node").count()) return f;
        } catch {
          /* frame gone */
        }
      }
      return null;
    };
    // clicking a node reveals it in the editor
    let gf = await graphFrame();
    if (gf) await gf.locator('svg.graph g.node[data-type="FlyTo"]').first().click({ timeout: 10_000 }).catch(() => {});
    const cursor = page.locator("#status\\.editor\\.selection");
    let where = "";
    for (let i = 0; i < 50 && !/Ln 7,/.test(where); i++) {
      where = (await cursor.innerText({ timeout: 1000 }).catch(() => "")) ?? "";
      await page.waitForTimeout(200);
    }
    record("clicking a node reveals it in the editor", /Ln 7,/.test(where), where);
    // the view is redrawn as the document changes: delete the HoverInPlace line
    await page.keyboard.press("Control+G");
    await page.keyboard.type("8");
    await page.keyboard.press("Enter");
    await page.keyboard.press("Control+Shift+K");
    let now = nodes;
    for (let i = 0; i < 50 && now === nodes; i++) {
      await page.waitForTimeout(200);
      gf = await graphFrame();
      now = gf ? await gf.locator("svg.graph g.node").count() : 0;
    }
    await snap("tree-view-redrawn");
    record("the tree view is redrawn after an edit", now === nodes - 1, `${nodes} -> ${now} nodes`);
    await page.keyboard.press("Control+Z");

    // 5. Fix all problems from the command palette
    await page.locator(".part.editor .monaco-editor").first().click();
    await page.keyboard.press("F1");
    await page.keyboard.type("Treewright: Fix all problems");
    await page.waitForTimeout(500);
    await page.keyboard.press("Enter");
    const toast = page.locator(".notifications-toasts", { hasText: /Treewright: applied \d+ fix/ });
    ok = await toast.first().waitFor({ timeout: 20_000 }).then(() => true, () => false);
    await snap("fix-all");
    record("Fix all problems runs and reports", ok, ok ? (await toast.first().innerText()).split("\n")[0] : "");

    const openFile = async (name) => {
      await page.locator(".explorer-folders-view .monaco-list-row", { hasText: name }).first().click();
      await page.locator(".tab.active", { hasText: name }).first().waitFor({ timeout: 20_000 });
      await page.waitForTimeout(500);
      await page.locator(".part.editor .editor-group-container.active .monaco-editor").first().click();
    };
    const runCommand = async (title) => {
      await page.keyboard.press("F1");
      await page.keyboard.type(title);
      await page.waitForTimeout(500);
      await page.keyboard.press("Enter");
    };
    const frameText = async (selector) => {
      for (const f of page.frames()) {
        try {
          if (await f.locator(selector).count()) return await f.locator(selector).first().innerText();
        } catch {
          /* frame gone */
        }
      }
      return null;
    };

    // the Live tree panel (live monitor and replay): the one webview with a timeline slider
    const liveFrame = async () => {
      for (const f of page.frames()) {
        try {
          if (await f.locator("#cursor").count()) return f;
        } catch {
          /* frame gone */
        }
      }
      return null;
    };
    const waitLiveFrame = async (ms = 20_000) => {
      const end = Date.now() + ms;
      for (;;) {
        const f = await liveFrame();
        if (f && (await f.locator("svg.graph g.node[data-uid]").count().catch(() => 0))) return f;
        if (Date.now() > end) return null;
        await page.waitForTimeout(200);
      }
    };
    /** uid -> data-status ("RUNNING", "IDLE/SUCCESS", ...) of every drawn node */
    const statusMap = async (f) => f.locator("svg.graph g.node[data-uid]").evaluateAll(
      (els) => Object.fromEntries(els.map((e) => [e.dataset.uid, e.dataset.status ?? ""])));
    const differences = (got, want) => Object.keys(want).filter((u) => got[u] !== want[u]).map((u) => `[${u}] ${got[u]} != ${want[u]}`);
    /** polls until the panel shows `want` (or ms pass); the differences left, [] when it does */
    const waitStatus = async (f, want, ms = 3000) => {
      const end = Date.now() + ms;
      for (;;) {
        const d = differences(await statusMap(f).catch(() => ({})), want);
        if (!d.length || Date.now() > end) return d;
        await page.waitForTimeout(150);
      }
    };
    const expectedAt = (spec, t) => {
      let i = 0;
      while (i + 1 < spec.times.length && spec.times[i + 1] <= t + 1e-9) i++;
      return spec.states[i];
    };
    const cursorAt = async (f) => Number(await f.locator("#cursor").getAttribute("data-t"));
    const dot = async (f) => {
      const c = f.locator("#plot circle.robot-dot");
      return (await c.count()) ? `${await c.getAttribute("cx")},${await c.getAttribute("cy")}` : null;
    };
    /** drags on the timeline with the mouse: press at a fraction of the track (0: the start, 1: the end; the
     * thumb jumps there), move a few pixels (further out at the ends), release */
    const dragTo = async (f, frac) => {
      const slider = f.locator("#cursor");
      await slider.scrollIntoViewIfNeeded().catch(() => {});
      const box = await slider.boundingBox();
      const y = box.y + box.height / 2;
      const x = box.x + 2 + (box.width - 4) * Math.min(1, Math.max(0, frac));
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(frac <= 0 ? x - 3 : x + 3, y, { steps: 3 });
      await page.mouse.up();
      await page.waitForTimeout(200);
    };
    /** code-server's own file dialog (a quick input): type the path and accept. When the dialog only went to
     * the file's folder (it does, at times, as the path is typed), pick the file from its list. */
    const pickFile = async (file) => {
      const widget = page.locator(".quick-input-widget");
      const input = widget.locator("input").first();
      for (let i = 0; i < 100; i++) {
        if ((await input.isVisible().catch(() => false)) && (await input.inputValue().catch(() => "")).startsWith("/")) break;
        await page.waitForTimeout(200);
      }
      for (let attempt = 0; attempt < 3; attempt++) {
        await input.fill(file);
        await page.waitForTimeout(1000);
        if ((await input.inputValue().catch(() => file)) !== file) {
          const row = widget.locator(".monaco-list-row", { hasText: path.basename(file) }).first();
          if (await row.count().catch(() => 0)) await row.click({ timeout: 5000 }).catch(() => {});
          await page.waitForTimeout(1000);
          if (!(await widget.isVisible().catch(() => false))) return;
        }
        await page.keyboard.press("Enter");
        await page.waitForTimeout(1000);
        if (!(await widget.isVisible().catch(() => false))) return;
      }
    };
    const fmt = (m) => Object.entries(m).map(([u, st]) => `${u}:${st}`).join(" ");

    // 6. Simulate tree: the task comes from the file's comment; a report panel; info diagnostics on failed nodes
    await page.locator(".notifications-toasts .codicon-notifications-clear-all, .notifications-toasts .codicon-close").first().click({ timeout: 2000 }).catch(() => {});
    await openFile("nav.xml");
    await runCommand("Treewright: Simulate tree");
    const simTab = page.locator(".tab", { hasText: "Simulation: nav.xml" });
    ok = await simTab.first().waitFor({ timeout: 120_000 }).then(() => true, () => false);
    let verdict = null;
    for (let i = 0; i < 50 && verdict === null; i++) {
      verdict = await frameText("#verdict");
      if (verdict === null) await page.waitForTimeout(200);
    }
    await snap("simulation-report");
    record("Simulate tree opens the report panel", ok && /FAILED/.test(verdict ?? ""), verdict ?? "no report");
    await openFile("nav.xml");
    const info = page.locator(".part.editor .editor-group-container.active .squiggly-info");
    ok = await info.first().waitFor({ timeout: 20_000 }).then(() => true, () => false);
    await snap("simulation-diagnostics");
    record("failed nodes get information diagnostics", ok);

    // 6a. the report panel's Replay button: the run's trace in the Live tree panel, mapped onto nav.xml
    await simTab.first().click().catch(() => {});
    let replayLink = null;
    for (let i = 0; i < 50 && !replayLink; i++) {
      for (const f of page.frames()) {
        try {
          if (await f.locator("a#replay").count()) replayLink = f.locator("a#replay").first();
        } catch {
          /* frame gone */
        }
      }
      if (!replayLink) await page.waitForTimeout(200);
    }
    if (replayLink) await replayLink.click({ timeout: 10_000 }).catch(() => {});
    const reportTab = page.locator(".tab", { hasText: "Replay: report.json" });
    ok = !!replayLink && (await reportTab.first().waitFor({ timeout: 30_000 }).then(() => true, () => false));
    let lf = ok ? await waitLiveFrame() : null;
    const simNodes = lf ? await statusMap(lf) : {};
    const plotShown = lf ? await lf.locator("#plot").isVisible() : false;
    await snap("replay-button");
    record("the report's Replay button opens the run in the Live tree panel", ok && Object.keys(simNodes).length === 3 && plotShown
      && /RUNNING/.test(simNodes["2"] ?? ""), replayLink ? `nodes ${fmt(simNodes)}, robot path ${plotShown ? "drawn" : "missing"}` : "no Replay button");
    // the replay redraws its graph as it plays, and the webview's frame can be replaced: find the node in the
    // frames at each try (as the live test does) and click it again if a click landed on a node being redrawn
    where = "";
    let clicks = 0;
    for (let attempt = 0; attempt < 5 && !/Ln 6,/.test(where); attempt++) {
      for (const f of lf ? [lf, ...page.frames()] : page.frames()) {
        try {
          const n = f.locator('svg.graph g.node[data-uid="3"]');
          if (await n.count()) { await n.first().click({ timeout: 5000 }); clicks++; break; }
        } catch {
          /* frame gone */
        }
      }
      for (let i = 0; i < 10 && !/Ln 6,/.test(where); i++) {
        where = (await cursor.innerText({ timeout: 1000 }).catch(() => "")) ?? "";
        await page.waitForTimeout(200);
      }
    }
    record("clicking a replayed node reveals it in nav.xml", /Ln 6,/.test(where), `${where} (${clicks} click${clicks === 1 ? "" : "s"})`);

    // 6b. live monitor: a running BT.CPP tree coloured by status in the Live tree panel, mapped onto the open file
    const runner = startRunner(path.join(ws, "live.xml"), livePort);
    try {
      const up = await runner.ready;
      await openFile("live.xml");
      await runCommand("Treewright: Connect live monitor");
      const liveTab = page.locator(".tab", { hasText: `Live: 127.0.0.1:${livePort}` });
      ok = !!up && (await liveTab.first().waitFor({ timeout: 30_000 }).then(() => true, () => false));
      const classesOf = async (uid) => {
        for (const f of page.frames()) {
          try {
            const n = f.locator(`svg.graph g.node[data-uid="${uid}"]`);
            if (await n.count()) return (await n.first().getAttribute("class")) ?? "";
          } catch {
            /* frame gone */
          }
        }
        return null;
      };
      let drawn = null;
      for (let i = 0; i < 100 && drawn === null; i++) {
        drawn = await classesOf(3);
        // the panel showed the report's replay just before: wait for the live tree (uid 3 is w1, a Work)
        const lfr = drawn === null ? null : await liveFrame();
        if (lfr && (await lfr.locator('svg.graph g.node[data-uid="3"]').first().getAttribute("data-type").catch(() => "")) !== "Work") drawn = null;
        if (drawn === null) await page.waitForTimeout(200);
      }
      record("Connect live monitor draws the running tree", ok && drawn !== null, drawn ?? "no live node drawn");
      await runner.send("tick", "ticked");
      let seq = "", script = "";
      for (let i = 0; i < 50 && !(/st-RUNNING/.test(seq) && /st-SUCCESS/.test(script)); i++) {
        await page.waitForTimeout(200);
        seq = (await classesOf(1)) ?? "";
        script = (await classesOf(2)) ?? "";
      }
      await snap("live-running");
      record("live colours: a running node and a finished one", /st-RUNNING/.test(seq) && /st-SUCCESS/.test(script) && !/faded/.test(script),
        `seq "${seq}", Script "${script}"`);
      await runner.send("run", "done");
      let fail = "", root = "";
      for (let i = 0; i < 50 && !(/st-FAILURE faded|faded.*st-FAILURE/.test(fail) && /st-SUCCESS/.test(root) && /faded/.test(root)); i++) {
        await page.waitForTimeout(200);
        fail = (await classesOf(9)) ?? "";
        root = (await classesOf(1)) ?? "";
      }
      await snap("live-done");
      record("live colours: nodes gone IDLE keep their last result, faded", /st-FAILURE/.test(fail) && /faded/.test(fail) && /st-SUCCESS/.test(root) && /faded/.test(root),
        `Fail "${fail}", seq "${root}"`);
      for (const f of page.frames()) {
        try {
          const n = f.locator('svg.graph g.node[data-uid="3"]');
          if (await n.count()) { await n.first().click({ timeout: 5000 }); break; }
        } catch {
          /* frame gone */
        }
      }
      let at = "";
      for (let i = 0; i < 50 && !/Ln 5,/.test(at); i++) {
        at = (await cursor.innerText({ timeout: 1000 }).catch(() => "")) ?? "";
        await page.waitForTimeout(200);
      }
      record("clicking a live node reveals it in the open XML", /Ln 5,/.test(at), at);

      // 6c. breakpoints: right-click w1, the tree stops before it; Continue ticks it (Work: RUNNING) and BT.CPP
      // stops again at its next tick; Return SUCCESS finishes it without a tick and the run goes on
      lf = await waitLiveFrame();
      const w1 = lf.locator('svg.graph g.node[data-uid="3"]').first();
      await w1.click({ button: "right", timeout: 5000 }).catch(() => {});
      const marked = /\bbp\b/.test((await w1.getAttribute("class").catch(() => "")) ?? "");
      await page.waitForTimeout(1500); // the hook reaches the publisher (the monitor's next poll)
      let finished = null;
      const runDone = runner.send("run", "done", 90_000).then((line) => (finished = line));
      const bar = lf.locator("#break");
      const barText = async () => ((await bar.isVisible().catch(() => false)) ? ((await bar.innerText().catch(() => "")) ?? "") : "");
      let stopped = "";
      for (let i = 0; i < 100 && !/Stopped before \[3\] w1/.test(stopped); i++) {
        await page.waitForTimeout(200);
        stopped = await barText();
      }
      await page.waitForTimeout(1000); // it stays stopped
      let st1 = await statusMap(lf);
      await snap("breakpoint-hit");
      record("a breakpoint set by right-click stops the tree before the node", marked && /Stopped before \[3\] w1/.test(stopped)
        && /^IDLE/.test(st1["3"] ?? "") && st1["1"] === "RUNNING" && st1["2"] === "SUCCESS" && finished === null,
        `marked ${marked}, bar "${stopped.replace(/\s+/g, " ").trim()}", ${fmt(st1)}, runner ${finished ?? "waiting"}`);
      await bar.locator("button", { hasText: "Continue" }).click({ timeout: 5000 }).catch(() => {});
      let again = "";
      for (let i = 0; i < 100 && !(st1["3"] === "RUNNING" && /Stopped before \[3\] w1/.test(again)); i++) {
        await page.waitForTimeout(200);
        st1 = await statusMap(lf);
        again = await barText();
      }
      record("Continue ticks the node (RUNNING) and it stops again at its next tick", st1["3"] === "RUNNING"
        && /Stopped before \[3\] w1/.test(again) && finished === null, `${fmt(st1)}, bar "${again.replace(/\s+/g, " ").trim()}"`);
      await bar.locator("button", { hasText: "Return SUCCESS" }).click({ timeout: 5000 }).catch(() => {});
      await Promise.race([runDone, new Promise((r) => setTimeout(r, 20_000))]);
      st1 = await statusMap(lf);
      for (let i = 0; i < 50 && !(st1["1"] === "IDLE/SUCCESS" && st1["3"] === "IDLE/SUCCESS"); i++) {
        await page.waitForTimeout(200);
        st1 = await statusMap(lf);
      }
      await snap("breakpoint-done");
      record("Return SUCCESS finishes the node and the run goes on", finished === "done SUCCESS" && st1["1"] === "IDLE/SUCCESS"
        && st1["3"] === "IDLE/SUCCESS" && !(await bar.isVisible()), `runner "${finished}", ${fmt(st1)}`);
      await w1.click({ button: "right", timeout: 5000 }).catch(() => {}); // clear it
      const cleared = !/\bbp\b/.test((await w1.getAttribute("class").catch(() => "")) ?? "");
      await page.waitForTimeout(1000);

      // 6d. replay of a real .btlog (opened while the monitor is still connected: its events stay out of the replay)
      await openFile("live.xml");
      await runCommand("Treewright: Replay a .btlog or simulation report");
      await pickFile(btlog);
      const logTab = page.locator(".tab", { hasText: "Replay: replay.btlog" });
      ok = await logTab.first().waitFor({ timeout: 30_000 }).then(() => true, () => false);
      lf = ok ? await waitLiveFrame() : null;
      let d = lf ? await waitStatus(lf, expectedAt(logSpec, 0)) : ["no panel"];
      const noPlot = lf ? !(await lf.locator("#plot").isVisible()) && !(await lf.locator("#bb").isVisible()) : false;
      await snap("replay-btlog");
      record("Replay opens a .btlog: the tree at the start of the log, all IDLE", ok && !d.length && noPlot,
        d.length ? d.join(", ") : `${logSpec.transitions} transitions, ${noPlot ? "no robot plot, no blackboard" : "a robot plot or the live blackboard left over"}`);
      // step: from transition to transition, the colours as the log says
      const steps = [];
      if (lf) {
        const before = (await statusMap(lf))["1"];
        for (let k = 1; k <= 3; k++) {
          await lf.locator("#fwd").click({ timeout: 5000 });
          const t = await cursorAt(lf);
          steps.push({ t, want: logSpec.times[k], d: await waitStatus(lf, expectedAt(logSpec, logSpec.times[k])) });
        }
        const after = await statusMap(lf);
        await lf.locator("#back").click({ timeout: 5000 });
        const tb = await cursorAt(lf);
        const db = await waitStatus(lf, expectedAt(logSpec, logSpec.times[2]));
        await snap("replay-btlog-steps");
        record("Step moves the cursor from transition to transition, colours as the log says",
          steps.every((x) => Math.abs(x.t - x.want) < 1e-9 && !x.d.length) && Math.abs(tb - logSpec.times[2]) < 1e-9 && !db.length
          && before === "IDLE" && after["1"] === "RUNNING" && /st-RUNNING/.test((await lf.locator('g.node[data-uid="1"]').getAttribute("class")) ?? ""),
          `seq ${before} -> ${after["1"]}; ${steps.map((x) => `t=${x.t} ${x.d.join(",") || "ok"}`).join("; ")}; back t=${tb} ${db.join(",") || "ok"}`);
        // drag: to the middle (the state at the cursor), then to the end (every node's final status)
        await dragTo(lf, 0.5);
        const tm = await cursorAt(lf);
        const dm = await waitStatus(lf, expectedAt(logSpec, tm));
        await dragTo(lf, 1);
        const te = await cursorAt(lf);
        const de = await waitStatus(lf, logSpec.states[logSpec.states.length - 1]);
        const fin = await statusMap(lf);
        await snap("replay-btlog-end");
        record("dragging the timeline: the middle, then the end shows the final statuses",
          tm > 0 && tm < logSpec.duration && !dm.length && te === logSpec.duration && !de.length && fin["9"] === "IDLE/FAILURE",
          `middle t=${tm.toFixed(3)} ${dm.join(",") || "ok"}; end t=${te} ${de.join(",") || fmt(fin)}`);
        // play at 0.25x from the start, pause: the cursor moved by itself, at that speed, and stays
        await dragTo(lf, 0);
        await lf.locator("#speed").selectOption("0.25");
        const t0p = Date.now();
        await lf.locator("#play").click();
        await page.waitForTimeout(1200);
        const playing = (await lf.locator("#play").innerText()).trim();
        await lf.locator("#play").click();
        const elapsed = (Date.now() - t0p) / 1000;
        const tp = await cursorAt(lf);
        const paused = (await lf.locator("#play").innerText()).trim();
        await page.waitForTimeout(1000);
        const tp2 = await cursorAt(lf);
        const dp = await waitStatus(lf, expectedAt(logSpec, tp));
        record("Play advances the cursor by itself (at the chosen speed), Pause stops it",
          playing === "Pause" && paused === "Play" && tp > 0 && tp <= 0.25 * elapsed + 0.15 && tp2 === tp && !dp.length,
          `${tp.toFixed(3)} s of log in ${elapsed.toFixed(2)} s at 0.25x, then ${tp2.toFixed(3)} s; ${dp.join(",") || "colours ok"}`);
        // play to the end at 16x: it stops there by itself
        await lf.locator("#speed").selectOption("16");
        await lf.locator("#play").click();
        let tEnd = 0, label2 = "";
        for (let i = 0; i < 50 && !(tEnd === logSpec.duration && label2 === "Play"); i++) {
          await page.waitForTimeout(200);
          tEnd = await cursorAt(lf);
          label2 = (await lf.locator("#play").innerText()).trim();
        }
        const dEnd = await waitStatus(lf, logSpec.states[logSpec.states.length - 1]);
        record("Play runs to the end of the log and stops", tEnd === logSpec.duration && label2 === "Play" && !dEnd.length,
          `t=${tEnd}, button "${label2}" ${dEnd.join(",")}`);
        // the monitor is still connected: a live run of the same tree does not paint the replay
        await dragTo(lf, 0);
        const atStart = await statusMap(lf);
        const liveRun = await runner.send("run", "done");
        await page.waitForTimeout(1500);
        const dl = differences(await statusMap(lf), atStart);
        record("a connected monitor's events stay out of a replay", cleared && liveRun === "done SUCCESS" && !dl.length
          && Object.values(atStart).every((x) => x === "IDLE"), `breakpoint cleared ${cleared}, live run "${liveRun}", ${dl.join(", ") || "replay unchanged"}`);
      }
      await openFile("live.xml");
      await runCommand("Treewright: Disconnect live monitor");
    } finally {
      runner.stop();
    }

    // 6e. replay of a simulation report.json (the CLI's): the robot's path with a dot on the same time cursor
    await openFile("nav.xml");
    await runCommand("Treewright: Replay a .btlog or simulation report");
    await pickFile(path.join(simDir, "report.json"));
    ok = await page.locator(".tab", { hasText: "Replay: report.json" }).first().waitFor({ timeout: 30_000 }).then(() => true, () => false);
    lf = ok ? await waitLiveFrame() : null;
    if (lf) {
      const points = ((await lf.locator("#plot polyline").getAttribute("points").catch(() => "")) ?? "").trim().split(/\s+/).filter(Boolean).length;
      const d0 = await waitStatus(lf, expectedAt(simSpec, 0));
      const p0 = await dot(lf);
      await lf.locator("#fwd").click({ timeout: 5000 });
      const t1 = await cursorAt(lf);
      const d1 = await waitStatus(lf, expectedAt(simSpec, simSpec.times[1]));
      const p1 = await dot(lf);
      await snap("replay-report-step");
      record("Replay opens a report.json: its robot path, colours as its trace says", points === simSpec.path.length && !d0.length
        && Math.abs(t1 - simSpec.times[1]) < 1e-9 && !d1.length, `${points} of ${simSpec.path.length} path points; t=${t1} ${[...d0, ...d1].join(",") || "ok"}`);
      await dragTo(lf, 0.5);
      const pm = await dot(lf);
      const tm = await cursorAt(lf);
      await dragTo(lf, 1);
      const pe = await dot(lf);
      const de = await waitStatus(lf, simSpec.states[simSpec.states.length - 1]);
      await dragTo(lf, 0);
      const pz = await dot(lf);
      await snap("replay-report-dot");
      record("the robot's dot follows the time cursor", !!p0 && p0 !== p1 && pm !== p0 && pm !== pe && pz === p0 && !de.length,
        `t=0 (${p0}), t=${t1} (${p1}), t=${tm.toFixed(2)} (${pm}), end (${pe}), back at 0 (${pz}) ${de.join(",")}`);
    } else {
      record("Replay opens a report.json: its robot path, colours as its trace says", false, "no Replay tab");
    }

    // 7. Generate BT from description: the tree goes below the <!-- Generate: ... --> comment, as one edit
    await openFile("gen.xml");
    await page.keyboard.press("Control+G");
    await page.keyboard.type("2:20");
    await page.keyboard.press("Enter");
    await page.waitForTimeout(300);
    const before = await page.locator(".part.editor .editor-group-container.active .view-lines").first().innerText();
    await runCommand("Treewright: Generate BT from description");
    const genToast = page.locator(".notifications-toasts", { hasText: /Treewright: inserted a generated tree|generation failed/ });
    ok = await genToast.first().waitFor({ timeout: 180_000 }).then(() => true, () => false);
    const genMsg = ok ? (await genToast.first().innerText()).split("\n")[0] : "no toast";
    const after = await page.locator(".part.editor .editor-group-container.active .view-lines").first().innerText();
    await snap("generated");
    const lines = after.replace(/\u00a0/g, " ").split("\n");
    const commentAt = lines.findIndex((l) => l.includes("<!-- Generate:"));
    record("Generate inserts a tree below the comment", ok && /inserted/.test(genMsg) && after.length > before.length
      && commentAt >= 0 && /^\s+</.test(lines[commentAt + 1] ?? ""), genMsg);

    // 8. the server dies: the extension restarts it and diagnostics come back
    const serverPids = () => fs.readdirSync("/proc").filter((p) => /^\d+$/.test(p)).filter((p) => {
      try {
        return fs.readlinkSync(`/proc/${p}/cwd`) === ws &&
          fs.readFileSync(`/proc/${p}/cmdline`, "utf8").split("\0").join(" ").includes("treewright serve --stdio");
      } catch {
        return false;
      }
    }).map(Number);
    const killed = serverPids();
    for (const pid of killed) process.kill(pid, "SIGKILL");
    let restarted = [];
    for (let i = 0; i < 100 && !restarted.length; i++) {
      await page.waitForTimeout(200);
      restarted = serverPids().filter((p) => !killed.includes(p));
    }
    await openFile("broken.xml");
    await page.keyboard.press("Control+End");
    await page.keyboard.type("\n");
    ok = await page.locator(".part.editor .editor-group-container.active .squiggly-error").first().waitFor({ timeout: 30_000 }).then(() => true, () => false);
    const st = (await statusItem.innerText({ timeout: 5000 }).catch(() => "")) ?? "";
    await snap("after-restart");
    record("a killed server is restarted and diagnoses again", killed.length === 1 && restarted.length === 1 && ok,
      `killed ${killed.join(",") || "none"}, new ${restarted.join(",") || "none"}, status "${st.trim()}"`);
  } finally {
    await shutDown(browser, userData, "treewright-output.log", server, tmp);
  }
}

/** Copies the Treewright output channel(s) that code-server wrote under `userData` into DIR/NAME, for people. */
// the end of a scenario: the browser closed, the Treewright output kept, code-server's process group
// ended (TERM, then KILL), its folder removed
async function shutDown(browser, userData, logName, server, tmp) {
  if (browser) await browser.close().catch(() => {});
  keepOutputLog(userData, logName);
  try {
    process.kill(-server.pid, "SIGTERM");
  } catch {
    /* gone */
  }
  await new Promise((r) => setTimeout(r, 1500));
  try {
    process.kill(-server.pid, "SIGKILL");
  } catch {
    /* gone */
  }
  fs.rmSync(tmp, { recursive: true, force: true, maxRetries: 3 });
}

function keepOutputLog(userData, name) {
  const found = [];
  const walk = (d) => {
    for (const e of fs.readdirSync(d, { withFileTypes: true })) {
      const p = path.join(d, e.name);
      if (e.isDirectory()) walk(p);
      else if (/Treewright\.log$/.test(e.name)) found.push(p);
    }
  };
  try {
    walk(path.join(userData, "logs"));
    fs.writeFileSync(path.join(out, name), found.map((f) => `== ${f}\n${fs.readFileSync(f, "utf8")}`).join("\n"));
  } catch {
    /* no logs */
  }
}

/** A TCP server on the loopback that accepts connections and never answers: a package index that cannot be reached. */
function blackhole() {
  return new Promise((resolve) => {
    const socks = new Set();
    const srv = net.createServer((sock) => {
      socks.add(sock);
      sock.on("error", () => {});
      sock.on("close", () => socks.delete(sock));
    });
    srv.listen(0, "127.0.0.1", () => resolve({ port: srv.address().port, close: () => { for (const x of socks) x.destroy(); srv.close(); } }));
  });
}

/** The .vsix as a new user gets it: a fresh profile, a folder outside this repository, no treewright.python, no
 * Treewright on PATH, no Python extension. The extension offers its own environment; Cancel stops the setup; an
 * index that does not answer gives a plain message; with a folder of wheels (treewright.install.pipArgs) the
 * bundled wheel installs; then diagnostics and a quick fix come from that environment, and Simulate and Generate
 * offer their extras with the download size. */
async function managedRun() {
  fs.mkdirSync(out, { recursive: true });
  const wheelhouse = process.env.TREEWRIGHT_E2E_WHEELHOUSE;
  if (!wheelhouse || !fs.existsSync(wheelhouse)) throw new Error(`no wheelhouse at ${wheelhouse} (scripts/e2e fills it)`);
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "treewright-e2e-new-user-"));
  const ws = path.join(tmp, "robot_ws");
  fs.cpSync(path.join(here, "workspace"), ws, { recursive: true });
  const expected = expectedCounts(ws);
  const userData = path.join(tmp, "user-data");
  const extDir = path.join(tmp, "extensions");
  const userSettingsFile = path.join(userData, "User", "settings.json");
  fs.mkdirSync(path.dirname(userSettingsFile), { recursive: true });
  fs.writeFileSync(userSettingsFile, JSON.stringify({ "workbench.colorTheme": "Default Dark Modern", "telemetry.telemetryLevel": "off" }));
  // treewright.install.pipArgs is machine-scoped: in code-server (a remote window) it lives in the Machine settings
  const machineSettingsFile = path.join(userData, "Machine", "settings.json");
  fs.mkdirSync(path.dirname(machineSettingsFile), { recursive: true });
  const hole = await blackhole();
  const userSettings = (pipArgs) => fs.writeFileSync(machineSettingsFile, JSON.stringify({ "treewright.install.pipArgs": pipArgs }, null, 2));
  // first an index that never answers (pip gives up after 8 s)
  userSettings(["--index-url", `http://127.0.0.1:${hole.port}/simple`, "--timeout", "8", "--retries", "0"]);
  // no Treewright anywhere: PATH without this repo and without any folder that has a treewright command
  const PATH = (process.env.PATH ?? "").split(path.delimiter)
    .filter((d) => d && !path.resolve(d).startsWith(repo) && !fs.existsSync(path.join(d, "treewright"))).join(path.delimiter);
  const env = Object.fromEntries(Object.entries(process.env).filter(([k]) => !/^(TREEWRIGHT_|PIP_|VIRTUAL_ENV$|PYTHONPATH$|PYTHONHOME$)/.test(k)));
  Object.assign(env, { PATH, XDG_CONFIG_HOME: path.join(tmp, "xdg-config"), XDG_DATA_HOME: path.join(tmp, "xdg-data"), XDG_CACHE_HOME: path.join(tmp, "xdg-cache") });
  execFileSync(codeServer, ["--user-data-dir", userData, "--extensions-dir", extDir, "--install-extension", vsix], { env, stdio: "inherit" });
  const port = await freePort();
  const cfg = path.join(tmp, "config.yaml");
  fs.writeFileSync(cfg, "auth: none\n");
  const logFile = fs.openSync(path.join(out, "code-server-new-user.log"), "w");
  const server = (serverProc = spawn(codeServer,
    ["--bind-addr", `127.0.0.1:${port}`, "--auth", "none", "--disable-telemetry", "--disable-update-check",
     "--disable-workspace-trust", "--user-data-dir", userData, "--extensions-dir", extDir, "--config", cfg, ws],
    { env, detached: true, stdio: ["ignore", logFile, logFile] }));
  let browser;
  try {
    if (!(await waitHealthy(port, 60_000))) throw new Error("code-server did not become healthy in 60 s");
    browser = await chromium.launchPersistentContext(path.join(tmp, "chromium"), {
      executablePath: chromiumPath, headless: true, viewport: { width: 1400, height: 900 },
      args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
             "--disable-component-update", "--disable-sync"],
    });
    const page = browser.pages()[0] ?? (await browser.newPage());
    const snap = async (name) => page.screenshot({ path: path.join(out, `${String(++shot).padStart(2, "0")}-new-user-${name}.png`) }).catch(() => {});
    await page.goto(`http://127.0.0.1:${port}/?folder=${encodeURIComponent(ws)}`);
    await page.locator(".monaco-workbench").waitFor({ timeout: 60_000 });
    await page.locator(".explorer-folders-view .monaco-list-row", { hasText: "broken.xml" }).first().click({ timeout: 60_000 });
    await page.locator(".part.editor .monaco-editor").first().waitFor({ timeout: 30_000 });
    const toast = (text) => page.locator(".notifications-toasts .notification-toast", { hasText: text }).first();
    const button = (text, label) => toast(text).locator(".monaco-button", { hasText: label }).first();
    const seen = (loc, ms) => loc.waitFor({ timeout: ms }).then(() => true, () => false);
    const toastText = async (text) => ((await toast(text).innerText({ timeout: 2000 }).catch(() => "")) ?? "").replace(/\s+/g, " ").trim();

    // 1. nothing found: the extension says what it looked for and offers its own environment
    let ok = await seen(button(/found none/, "Create environment"), 60_000);
    const offer = await toastText(/found none/);
    await snap("offer");
    record("new user: no Treewright found, the extension offers to create its environment", ok && /bundled treewright \d/.test(offer), offer.slice(0, 200));

    // 2. Create, then Cancel while it works: the setup stops and says so
    const managed = path.join(userData, "User", "globalStorage", "treewright.treewright", "env");
    const managedPy = path.join(managed, "bin", "python");
    await button(/found none/, "Create environment").click();
    ok = await seen(button(/setting up its Python environment/, "Cancel"), 30_000);
    for (let i = 0; i < 150 && !fs.existsSync(managedPy); i++) await page.waitForTimeout(200);
    const madeVenv = fs.existsSync(managedPy);
    await snap("progress");
    await button(/setting up its Python environment/, "Cancel").click({ timeout: 5000 }).catch(() => {});
    const cancelled = await seen(button(/setup cancelled/, "Retry"), 30_000);
    record("Cancel stops the setup while it runs", ok && madeVenv && cancelled, `progress with Cancel ${ok}, venv made ${madeVenv}, "${await toastText(/setup cancelled/)}"`);

    // 3. Retry against an index that does not answer: a plain message about the registry
    const retried = await button(/setup cancelled/, "Retry").click({ timeout: 5000 }).then(() => true, (e) => String(e).split("\n")[0]);
    const tRetry = Date.now();
    ok = await seen(button(/registry could not be reached/, "Retry"), 90_000);
    const regMsg = await toastText(/registry could not be reached/);
    await snap("registry-unreachable");
    record("an unreachable package index gives a clear message", ok && /install\.pipArgs/.test(regMsg),
      `Retry clicked: ${retried}; after ${((Date.now() - tRetry) / 1000).toFixed(1)} s: ${regMsg.slice(0, 220)}`);

    // 4. a folder of wheels instead (offline), Retry: the bundled wheel installs and the server starts from it
    userSettings(["--no-index", "--find-links", wheelhouse]);
    await page.waitForTimeout(2000); // the settings file is read again
    await button(/registry could not be reached/, "Retry").click({ timeout: 5000 }).catch(() => {});
    const squiggle = page.locator(".part.editor .squiggly-error");
    ok = await seen(squiggle.first(), 180_000);
    const installed = fs.existsSync(managedPy)
      ? execFileSync(managedPy, ["-c", "import importlib.metadata as m, treewright; print(m.version('treewright'), treewright.__file__)"]).toString().trim() : "";
    const serverExe = fs.readdirSync("/proc").filter((p) => /^\d+$/.test(p)).map((p) => {
      try {
        if (fs.readlinkSync(`/proc/${p}/cwd`) !== ws) return null;
        const cmd = fs.readFileSync(`/proc/${p}/cmdline`, "utf8").split("\0");
        return cmd.join(" ").includes("treewright serve --stdio") ? cmd[0] : null;
      } catch {
        return null;
      }
    }).find(Boolean) ?? "";
    await snap("squiggles");
    record("after the managed install: diagnostics from the server in the extension's storage", ok && serverExe === managedPy
      && installed.includes(managed) && !installed.includes(repo), `server ${serverExe || "not found"}; ${installed}`);
    const problems = page.locator("#status\\.problems");
    const errorsIn = (s) => Number((/Errors?: (\d+)/.exec(s) ?? [0, 0])[1]);
    let lab = "";
    for (let i = 0; i < 100 && errorsIn(lab) !== expected.errors; i++) {
      lab = (await problems.getAttribute("aria-label", { timeout: 1000 }).catch(() => "")) ?? "";
      await page.waitForTimeout(200);
    }
    record("new user: the Problems count matches the checker", errorsIn(lab) === expected.errors, `"${lab}", expected ${expected.errors}`);

    // 5. a quick fix from that server
    await page.locator(".part.editor .monaco-editor").first().click();
    await page.keyboard.press("Control+G");
    await page.keyboard.type("4:10");
    await page.keyboard.press("Enter");
    await page.waitForTimeout(300);
    await page.keyboard.press("Control+.");
    const fixItem = page.locator(".action-widget .monaco-list-row", { hasText: "Rename to RetryUntilSuccessful" }).first();
    ok = await seen(fixItem, 20_000);
    await snap("quick-fix");
    if (ok) await fixItem.click();
    for (let i = 0; i < 100 && errorsIn(lab) !== expected.errors - 1; i++) {
      lab = (await problems.getAttribute("aria-label", { timeout: 1000 }).catch(() => "")) ?? "";
      await page.waitForTimeout(200);
    }
    const text = ((await page.locator(".part.editor .view-lines").first().innerText().catch(() => "")) ?? "").replace(/\u00a0/g, " ");
    record("new user: the quick fix applies and its error goes", ok && /RetryUntilSuccessful num_attempts/.test(text) && errorsIn(lab) === expected.errors - 1, `"${lab}"`);

    // 6. Simulate and Generate offer the extra they need, with its download size
    await page.locator(".notifications-toasts .codicon-notifications-clear-all, .notifications-toasts .codicon-close").first().click({ timeout: 2000 }).catch(() => {});
    await page.keyboard.press("F1");
    await page.keyboard.type("Treewright: Simulate tree");
    await page.waitForTimeout(500);
    await page.keyboard.press("Enter");
    ok = await seen(button(/needs treewright\[sim\]/, "Not now"), 20_000);
    const simOffer = await toastText(/needs treewright\[sim\]/);
    await snap("extra-offer");
    if (ok) await button(/needs treewright\[sim\]/, "Not now").click();
    await page.keyboard.press("F1");
    await page.keyboard.type("Treewright: Generate BT from description");
    await page.waitForTimeout(500);
    await page.keyboard.press("Enter");
    const genOk = await seen(button(/needs treewright\[gen\]/, "Install"), 20_000);
    const genOffer = await toastText(/needs treewright\[gen\]/);
    if (genOk) await button(/needs treewright\[gen\]/, "Not now").click().catch(() => {});
    record("Simulate and Generate offer their extra with its download size", ok && /about [\d.]+ MB/.test(simOffer) && genOk && /about [\d.]+ GB/.test(genOffer),
      `${simOffer.slice(0, 120)} | ${genOffer.slice(0, 120)}`);
  } finally {
    hole.close();
    await shutDown(browser, userData, "treewright-output-new-user.log", server, tmp);
  }
}

let crashed = null;
// a watchdog: whatever hangs, the run ends with its summary line
const limitS = Number(process.env.TREEWRIGHT_E2E_TIMEOUT_S ?? 900);
const watchdog = setTimeout(() => {
  record("e2e run completed", false, `stopped by the ${limitS} s watchdog`);
  const passed = results.filter((r) => r.ok).length;
  console.log(`${passed} passed, ${results.length - passed} failed`);
  try {
    if (serverProc) process.kill(-serverProc.pid, "SIGKILL");
  } catch {
    /* gone */
  }
  process.exit(1);
}, limitS * 1000);
watchdog.unref();
// TREEWRIGHT_E2E_ONLY=new-user runs the new-user part alone (while working on it)
const only = process.env.TREEWRIGHT_E2E_ONLY ?? "";
try {
  if (only !== "new-user") await main();
} catch (e) {
  crashed = e;
  record("e2e run completed", false, String(e?.stack ?? e));
}
try {
  await managedRun();
} catch (e) {
  crashed = e;
  record("new-user run completed", false, String(e?.stack ?? e));
}
const passed = results.filter((r) => r.ok).length;
const failed = results.length - passed;
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed || crashed ? 1 : 0);
