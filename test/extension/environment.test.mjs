// Which Python the extension picks (extension/src/environment.ts), outside VS Code: the module is bundled
// with a stand-in for `vscode` and run against real interpreters (this repo's .venv with treewright,
// python3 without it), a fake `treewright` launcher on PATH and fake Python extensions.
//
//   node --test test/extension/environment.test.mjs   (needs ./.venv from scripts/setup and node_modules from npm ci)
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import { createRequire } from "node:module";
import os from "node:os";
import path from "node:path";
import test from "node:test";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, "..", "..");
const venvPy = path.join(repo, ".venv", "bin", "python");
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "treewright-env-test-"));
const bundle = path.join(tmp, "environment.cjs");
execFileSync(path.join(repo, "node_modules", ".bin", "esbuild"), [path.join(repo, "extension", "src", "environment.ts"),
  "--bundle", "--platform=node", "--format=cjs", `--outfile=${bundle}`, "--external:vscode", "--log-level=warning"]);
// the bundle's require("vscode") finds the stand-in
fs.mkdirSync(path.join(tmp, "node_modules", "vscode"), { recursive: true });
fs.copyFileSync(path.join(here, "vscode-stub.cjs"), path.join(tmp, "node_modules", "vscode", "index.js"));
const require = createRequire(bundle);
const env = require(bundle);
const vscode = require("vscode");
const state = vscode.__state;
env.setExtensionPath(repo);
const context = { globalStorageUri: { fsPath: path.join(tmp, "storage") } };
const logs = [];
const log = (s) => logs.push(s);
const pythonWithout = execFileSync("python3", ["-c", "import sys; print(sys.executable)"]).toString().trim();
const realPath = process.env.PATH;
const emptyBin = path.join(tmp, "empty-bin");
fs.mkdirSync(emptyBin);

function reset() {
  state.settings = {};
  state.folders = [path.join(tmp, "ws")];
  state.trusted = true;
  state.extensions = {};
  delete process.env.TREEWRIGHT_PYTHON;
  process.env.PATH = `${emptyBin}${path.delimiter}${path.dirname(pythonWithout)}`; // python3 without treewright, no treewright
  logs.length = 0;
}
const pythonExtension = (interpreter, { throws = false } = {}) => ({
  isActive: false,
  activate: async () => {
    if (throws) throw new Error("activation failed");
    return { environments: { getActiveEnvironmentPath: () => ({ id: "x", path: interpreter }),
      resolveEnvironment: async () => ({ executable: { uri: { fsPath: interpreter } } }) } };
  },
});

test.after(() => {
  process.env.PATH = realPath;
  fs.rmSync(tmp, { recursive: true, force: true });
});

test("the treewright.python setting comes first and is probed", async () => {
  reset();
  state.settings["treewright.python"] = venvPy;
  state.extensions["ms-python.python"] = pythonExtension(pythonWithout);
  const d = await env.discover(context, undefined, log);
  assert.equal(d.found?.source, "setting");
  assert.equal(d.found.python, venvPy);
  assert.match(d.found.probe.treewright, /^\d+\.\d+/);
});

test("a setting naming a Python without treewright is reported, not passed over", async () => {
  reset();
  state.settings["treewright.python"] = pythonWithout;
  const d = await env.discover(context, undefined, log);
  assert.equal(d.found, undefined);
  assert.equal(d.named.source, "setting");
  assert.match(d.named.problem, /has no treewright/);
});

test("the Python extension's selected interpreter is used when it has treewright", async () => {
  reset();
  state.extensions["ms-python.python"] = pythonExtension(venvPy);
  const d = await env.discover(context, undefined, log);
  assert.equal(d.found?.source, "Python extension");
  assert.equal(d.found.python, venvPy);
});

test("a Python extension interpreter without treewright, or a failing Python extension, is passed over for PATH", async () => {
  const bin = path.join(tmp, "bin");
  fs.mkdirSync(bin, { recursive: true });
  fs.writeFileSync(path.join(bin, "treewright"), `#!${venvPy}\nimport sys\n`, { mode: 0o755 });
  for (const ext of [pythonExtension(pythonWithout), pythonExtension(venvPy, { throws: true })]) {
    reset();
    process.env.PATH = `${bin}${path.delimiter}${process.env.PATH}`;
    state.extensions["ms-python.python"] = ext;
    const d = await env.discover(context, undefined, log);
    assert.equal(d.found?.source, "PATH", JSON.stringify(d.tried));
    assert.equal(d.found.python, venvPy);
  }
  assert.ok(logs.some((l) => /Python extension did not answer: Error: activation failed/.test(l)), logs.join("\n"));
});

test("without the Python extension and with nothing on PATH, nothing is found and the managed environment is named", async () => {
  reset();
  const d = await env.discover(context, undefined, log);
  assert.equal(d.found, undefined);
  assert.equal(d.named, undefined);
  assert.equal(d.managedDir, path.join(tmp, "storage", "env"));
  assert.deepEqual(d.tried.map((t) => t.split(":")[0]), ["workspace .venv", "Python extension", "PATH", "managed environment"]);
  assert.ok(logs.some((l) => /ms-python.python\) is not installed/.test(l)));
});

test("a workspace .venv with treewright is used in a trusted folder only", async () => {
  reset();
  state.folders = [repo]; // this repository's own .venv
  let d = await env.discover(context, undefined, log);
  assert.equal(d.found?.source, "workspace .venv");
  state.trusted = false;
  d = await env.discover(context, undefined, log);
  assert.equal(d.found, undefined);
});

test("the probe names the missing requirements of each extra, with included extras expanded", async () => {
  reset();
  const b = { wheel: "x.whl", version: "0", requiresPython: ">=3.11", extras: { sim: ["no-such-dist-tw>=1"], gen: ["treewright[sim]", "another-missing-tw"] } };
  const p = await env.probe(pythonWithout, b);
  assert.equal(p.treewright, undefined);
  assert.match(p.error, /ModuleNotFoundError/);
  assert.deepEqual(p.missing, { sim: ["no-such-dist-tw>=1"], gen: ["no-such-dist-tw>=1", "another-missing-tw"] });
});

test("pip that cannot reach the package index ends in the registry message", async () => {
  reset();
  state.settings["treewright.install.pipArgs"] = ["--index-url", "http://127.0.0.1:9/simple", "--retries", "0", "--timeout", "2"];
  const token = { isCancellationRequested: false, onCancellationRequested: () => ({ dispose() {} }) };
  const lines = [];
  await assert.rejects(
    env.pipInstall(pythonWithout, ["--dry-run", "--target", path.join(tmp, "t"), "no-such-dist-tw"], (l) => lines.push(l), { report() {} }, token),
    (e) => e.kind === "registry" && /package registry could not be reached/.test(e.message) && /install\.pipArgs/.test(e.message),
  );
  assert.ok(lines.some((l) => l.includes("--index-url http://127.0.0.1:9/simple")), lines.join("\n"));
});

test("a cancelled pip is stopped and reported as cancelled", async () => {
  reset();
  let cancel;
  const token = { isCancellationRequested: false, onCancellationRequested: (f) => ((cancel = f), { dispose() {} }) };
  const t0 = Date.now();
  const run = env.runProcess(pythonWithout, ["-c", "import time; print('started', flush=True); time.sleep(60)"], {
    token, onLine: (l) => l === "started" && cancel(),
  });
  const r = await run;
  assert.equal(r.cancelled, true);
  assert.ok(Date.now() - t0 < 20_000);
});
