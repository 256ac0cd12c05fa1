// Which Python runs the Treewright server, and the managed environment the extension can make for it.
//
// Order: the `treewright.python` setting (or TREEWRIGHT_PYTHON), a `.venv` in the workspace (what
// `bash scripts/setup` makes in Treewright's own repository), the Python extension's selected
// interpreter when it has treewright, `treewright` on PATH, then the managed environment in the
// extension's global storage. Each candidate is probed: it must import treewright's server.
import { spawn } from "child_process";
import * as fs from "fs";
import * as path from "path";
import * as vscode from "vscode";
import { ExtraName, Setting } from "./protocol";

const isWin = process.platform === "win32";
const venvPython = (dir: string) => (isWin ? path.join(dir, "Scripts", "python.exe") : path.join(dir, "bin", "python"));

/** dist/wheel/bundle.json, written at packaging time by extension/scripts/bundle-wheel.mjs. */
export interface Bundle {
  /** the wheel's absolute path inside the installed extension */
  wheel: string;
  version: string;
  /** the wheel's Requires-Python, e.g. ">=3.10" */
  requiresPython: string;
  /** extra name -> its requirements (PEP 508, without the extra marker) */
  extras: Record<string, string[]>;
}

export function readBundle(context: vscode.ExtensionContext): Bundle | undefined {
  const dir = path.join(context.extensionPath, "dist", "wheel");
  try {
    const b = JSON.parse(fs.readFileSync(path.join(dir, "bundle.json"), "utf8"));
    const wheel = path.join(dir, b.wheel);
    if (!fs.existsSync(wheel)) return undefined;
    return { wheel, version: b.version, requiresPython: b.requiresPython ?? "", extras: b.extras ?? {} };
  } catch {
    return undefined;
  }
}

/** What a Python interpreter says about itself and its treewright. */
export interface Probe {
  executable: string;
  python: number[];
  /** treewright's version when its server imports; undefined with `error` otherwise */
  treewright?: string;
  error?: string;
  /** extra name -> requirements of that extra that are not installed */
  missing: Record<string, string[]>;
}

/** extension/python/probe.py, shipped in the .vsix; set by activate() */
let probeScript = "";
export function setExtensionPath(extensionPath: string) {
  probeScript = path.join(extensionPath, "extension", "python", "probe.py");
}

export interface RunResult {
  code: number | null;
  output: string;
  cancelled: boolean;
  spawnError?: string;
}

/** Runs a process; each output line goes to onLine. A cancelled token kills it. */
export function runProcess(
  command: string,
  args: string[],
  opts: { onLine?: (line: string) => void; token?: vscode.CancellationToken; timeoutMs?: number; cwd?: string } = {},
): Promise<RunResult> {
  return new Promise((resolve) => {
    let output = "";
    let cancelled = false;
    let settled = false;
    const finish = (r: RunResult) => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      sub?.dispose();
      resolve(r);
    };
    let proc: ReturnType<typeof spawn>;
    try {
      proc = spawn(command, args, {
        cwd: opts.cwd,
        env: { ...process.env, PYTHONUNBUFFERED: "1", PIP_DISABLE_PIP_VERSION_CHECK: "1" },
        stdio: ["ignore", "pipe", "pipe"],
        detached: !isWin, // its own process group: a cancel also stops what it started (venv runs ensurepip)
      });
    } catch (e) {
      resolve({ code: null, output: "", cancelled: false, spawnError: String(e) });
      return;
    }
    let partial = "";
    const onData = (d: Buffer) => {
      const s = d.toString();
      output += s;
      partial += s;
      let k;
      while ((k = partial.search(/\r?\n|\r/)) >= 0) {
        const line = partial.slice(0, k);
        partial = partial.slice(k + (partial[k] === "\r" && partial[k + 1] === "\n" ? 2 : 1));
        if (line.trim()) opts.onLine?.(line);
      }
    };
    proc.stdout?.on("data", onData);
    proc.stderr?.on("data", onData);
    const signal = (sig: NodeJS.Signals) => {
      try {
        if (!isWin && proc.pid) process.kill(-proc.pid, sig);
        else proc.kill(sig);
      } catch {
        /* gone */
      }
    };
    const kill = () => {
      signal("SIGTERM");
      setTimeout(() => signal("SIGKILL"), 3000).unref();
    };
    const sub = opts.token?.onCancellationRequested(() => {
      cancelled = true;
      kill();
    });
    const timer = setTimeout(() => kill(), opts.timeoutMs ?? 24 * 3600_000);
    proc.on("error", (e) => finish({ code: null, output, cancelled, spawnError: String(e) }));
    proc.on("close", (code) => {
      if (partial.trim()) opts.onLine?.(partial);
      finish({ code, output, cancelled });
    });
  });
}

export async function probe(python: string, bundle: Bundle | undefined): Promise<Probe | undefined> {
  const extras = JSON.stringify(bundle?.extras ?? {});
  const r = await runProcess(python, [probeScript, extras], { timeoutMs: 60_000 });
  if (r.code !== 0) return undefined;
  try {
    const last = r.output.trim().split(/\r?\n/).pop() ?? "";
    return JSON.parse(last) as Probe;
  } catch {
    return undefined;
  }
}

export type Source = "setting" | "TREEWRIGHT_PYTHON" | "workspace .venv" | "Python extension" | "PATH" | "managed environment";

export interface Found {
  python: string;
  source: Source;
  probe: Probe;
}

export interface Discovery {
  found?: Found;
  /** an interpreter the user named (setting or env) that cannot run the server, and why */
  named?: { python: string; source: Source; problem: string };
  /** one line per candidate looked at, for the output channel and the message */
  tried: string[];
  managedDir: string;
  /** the managed environment exists but its treewright differs from the bundled wheel */
  managedStale?: Found;
  /** with `named`: the managed environment, when it can run the server */
  managed?: Found;
}

export function managedDir(context: vscode.ExtensionContext): string {
  return path.join(context.globalStorageUri.fsPath, "env");
}

function expand(p: string): string {
  const folders = vscode.workspace.workspaceFolders ?? [];
  return p.replace(/\$\{workspaceFolder\}/g, folders[0]?.uri.fsPath ?? "").replace(/^~(?=$|[\\/])/, process.env.HOME ?? "~");
}

/** The Python extension's selected interpreter, when that extension is installed (its absence is fine). */
export async function pythonExtensionInterpreter(log: (s: string) => void): Promise<string | undefined> {
  const ext = vscode.extensions.getExtension("ms-python.python");
  if (!ext) {
    log("the Python extension (ms-python.python) is not installed");
    return undefined;
  }
  try {
    const api: any = ext.isActive ? ext.exports : await withTimeout(Promise.resolve(ext.activate()), 15_000);
    const resource = vscode.workspace.workspaceFolders?.[0]?.uri;
    const envs = api?.environments;
    if (envs?.getActiveEnvironmentPath) {
      const active = envs.getActiveEnvironmentPath(resource);
      const resolved: any = envs.resolveEnvironment ? await withTimeout(Promise.resolve(envs.resolveEnvironment(active)), 15_000) : undefined;
      const exe: string | undefined = resolved?.executable?.uri?.fsPath ?? active?.path;
      if (exe) return exe;
    }
    const details = api?.settings?.getExecutionDetails?.(resource);
    const cmd: string[] | undefined = details?.execCommand;
    if (cmd?.length) return cmd[0];
    log("the Python extension has no interpreter selected");
  } catch (e) {
    log(`the Python extension did not answer: ${e}`);
  }
  return undefined;
}

function withTimeout<T>(p: Promise<T>, ms: number): Promise<T | undefined> {
  return Promise.race([p, new Promise<undefined>((r) => setTimeout(() => r(undefined), ms).unref?.())]);
}

/** `treewright` on PATH: the interpreter its launcher runs (the shebang line, or a venv's Scripts folder). */
function treewrightOnPath(): string | undefined {
  const exts = isWin ? (process.env.PATHEXT ?? ".EXE;.CMD").split(";").concat([""]) : [""];
  for (const dir of (process.env.PATH ?? "").split(path.delimiter)) {
    if (!dir) continue;
    for (const e of exts) {
      const cand = path.join(dir, "treewright" + e.toLowerCase());
      if (!fs.existsSync(cand)) continue;
      if (isWin) {
        const py = path.join(dir, "python.exe");
        if (fs.existsSync(py)) return py;
        continue;
      }
      try {
        const head = fs.readFileSync(cand, "utf8").slice(0, 1024).split("\n")[0];
        const m = /^#!\s*(\S+)(?:\s+(\S+))?/.exec(head);
        if (m) return m[1].endsWith("/env") && m[2] ? m[2] : m[1];
      } catch {
        /* a binary launcher */
      }
    }
  }
  return undefined;
}

export async function discover(context: vscode.ExtensionContext, bundle: Bundle | undefined, log: (s: string) => void): Promise<Discovery> {
  const tried: string[] = [];
  const mdir = managedDir(context);
  const check = async (python: string, source: Source): Promise<Found | string> => {
    const p = await probe(python, bundle);
    if (!p) return `${python} does not run`;
    const [maj, min] = minPython(bundle?.requiresPython ?? "");
    if (p.python[0] < maj || (p.python[0] === maj && p.python[1] < min))
      return `${python} is Python ${p.python.join(".")}; Treewright needs ${maj}.${min} or newer`;
    if (!p.treewright) return `${python} has no treewright (${p.error ?? "not installed"})`;
    return { python, source, probe: p };
  };
  const named: [string, Source][] = [];
  const setting = (vscode.workspace.getConfiguration(Setting.section).get<string>(Setting.python) ?? "").trim();
  if (setting) named.push([expand(setting), "setting"]);
  const env = (process.env.TREEWRIGHT_PYTHON ?? "").trim();
  if (env) named.push([env, "TREEWRIGHT_PYTHON"]);
  if (named.length) {
    const [python, source] = named[0];
    const r = await check(python, source);
    if (typeof r !== "string") return { found: r, tried: [`${source}: ${python}`], managedDir: mdir };
    log(`${source === "setting" ? "treewright.python" : source}: ${r}`);
    const mpy = venvPython(mdir);
    const m = fs.existsSync(mpy) ? await check(mpy, "managed environment") : undefined;
    return { named: { python, source, problem: r }, tried: [r], managedDir: mdir, managed: typeof m === "object" ? m : undefined };
  }
  const candidates: [() => Promise<string | undefined>, Source][] = [
    [
      async () => {
        if (!vscode.workspace.isTrusted) return undefined; // a folder's own .venv runs only in a trusted folder
        for (const f of vscode.workspace.workspaceFolders ?? []) {
          for (const dir of [f.uri.fsPath, path.dirname(f.uri.fsPath)]) {
            const cand = venvPython(path.join(dir, ".venv"));
            if (fs.existsSync(cand)) return cand;
          }
        }
        return undefined;
      },
      "workspace .venv",
    ],
    [() => pythonExtensionInterpreter(log), "Python extension"],
    [async () => treewrightOnPath(), "PATH"],
  ];
  for (const [get, source] of candidates) {
    const python = await get();
    if (!python) {
      tried.push(`${source}: none`);
      continue;
    }
    const r = await check(python, source);
    if (typeof r !== "string") return { found: r, tried, managedDir: mdir };
    tried.push(`${source}: ${r}`);
  }
  const mpy = venvPython(mdir);
  if (fs.existsSync(mpy)) {
    const r = await check(mpy, "managed environment");
    if (typeof r !== "string") {
      if (bundle && r.probe.treewright !== bundle.version) return { tried, managedDir: mdir, managedStale: r };
      return { found: r, tried, managedDir: mdir };
    }
    tried.push(`managed environment: ${r}`);
  } else {
    tried.push(`managed environment: none yet (${mdir})`);
  }
  return { tried, managedDir: mdir };
}

// --- the managed environment ------------------------------------------------------------------

export class SetupError extends Error {
  constructor(message: string, readonly kind: "cancelled" | "registry" | "python" | "venv" | "pip" | "bundle") {
    super(message);
  }
}

function minPython(requires: string): [number, number] {
  const m = />=\s*(\d+)\.(\d+)/.exec(requires);
  const req: [number, number] = m ? [Number(m[1]), Number(m[2])] : [3, 10];
  return req[0] === 3 && req[1] < 10 ? [3, 10] : req;
}

/** A Python to make the venv with: the Python extension's interpreter, then python3 / python, then python3.14 ... python3.10 on PATH. */
async function basePython(bundle: Bundle, log: (s: string) => void): Promise<{ python: string; version: number[] }> {
  const [maj, min] = minPython(bundle.requiresPython);
  const cands: string[] = [];
  const fromExt = await pythonExtensionInterpreter(() => {});
  if (fromExt) cands.push(fromExt);
  cands.push(...(isWin ? ["py", "python"] : ["python3", "python"]));
  for (let v = 14; v >= 10; v--) cands.push(`python3.${v}`);
  const seen: string[] = [];
  for (const c of cands) {
    const r = await runProcess(c, ["-c", "import sys, venv; print(sys.executable); print(*sys.version_info[:3])"], { timeoutMs: 30_000 });
    if (r.code !== 0) continue;
    const lines = r.output.trim().split(/\r?\n/);
    const version = (lines.pop() ?? "").split(" ").map(Number);
    const exe = lines.pop() ?? c;
    seen.push(`${exe} (${version.join(".")})`);
    if (version[0] === maj && version[1] >= min) {
      log(`base interpreter for the managed environment: ${exe} (Python ${version.join(".")})`);
      return { python: exe, version };
    }
  }
  throw new SetupError(
    `Treewright needs Python ${maj}.${min} or newer to make its environment; found ${seen.length ? seen.join(", ") : "no Python on PATH"}. Install Python ${maj}.${min}+ (python.org, or your system's package manager), then run "Treewright: Set up the Python environment".`,
    "python",
  );
}

const REGISTRY_RE =
  /NewConnectionError|Failed to establish a new connection|Temporary failure in name resolution|Name or service not known|nodename nor servname|Network is unreachable|Connection refused|ConnectTimeout|Read timed out|ProxyError|SSLError|Could not fetch URL|No matching distribution found|Could not find a version that satisfies/;

export function registryMessage(): string {
  return (
    "the package registry could not be reached, or it lacks treewright's requirements (pip looked for lxml, pygls, lsprotocol and pyzmq in PyPI or the index in your pip settings). " +
    'Check the network or proxy (pip.conf, PIP_INDEX_URL, HTTPS_PROXY), or point "treewright.install.pipArgs" at a folder of wheels, e.g. ["--no-index", "--find-links", "/path/to/wheels"]. The full log is in the Treewright output.'
  );
}

function pipArgs(): string[] {
  const v = vscode.workspace.getConfiguration(Setting.section).get<unknown>(Setting.pipArgs);
  return Array.isArray(v) ? v.filter((x): x is string => typeof x === "string").map(expand) : [];
}

/** `python -m pip install ARGS`, with pip's lines in the log and as progress. */
export async function pipInstall(
  python: string,
  args: string[],
  log: (s: string) => void,
  progress: vscode.Progress<{ message?: string; increment?: number }>,
  token: vscode.CancellationToken,
): Promise<void> {
  const full = ["-m", "pip", "install", "--disable-pip-version-check", "--progress-bar", "off", ...pipArgs(), ...args];
  log(`$ ${python} ${full.map((a) => (/\s/.test(a) ? JSON.stringify(a) : a)).join(" ")}`);
  const r = await runProcess(python, full, {
    token,
    onLine: (line) => {
      log(`  ${line}`);
      const m = /^(Collecting|Downloading|Processing|Installing collected packages|Successfully installed|Building wheel)\b\s*(.*)/.exec(line.trim());
      if (m) progress.report({ message: `${m[1]} ${m[2]}`.slice(0, 120) });
    },
  });
  if (r.cancelled) throw new SetupError("cancelled", "cancelled");
  if (r.spawnError) throw new SetupError(`pip did not start: ${r.spawnError}`, "pip");
  if (r.code !== 0) {
    if (REGISTRY_RE.test(r.output)) throw new SetupError(registryMessage(), "registry");
    const last = r.output.trim().split(/\r?\n/).filter((l) => /error/i.test(l)).pop() ?? `exit code ${r.code}`;
    throw new SetupError(`pip install failed: ${last.trim()} (the full log is in the Treewright output)`, "pip");
  }
}

/** Makes (or updates) the managed environment and installs the bundled wheel into it; returns its python. */
export async function createManaged(
  context: vscode.ExtensionContext,
  bundle: Bundle | undefined,
  log: (s: string) => void,
  progress: vscode.Progress<{ message?: string; increment?: number }>,
  token: vscode.CancellationToken,
): Promise<string> {
  if (!bundle) throw new SetupError("this build of the extension carries no Treewright wheel (dist/wheel/bundle.json is missing)", "bundle");
  const dir = managedDir(context);
  const py = venvPython(dir);
  log(`managed environment: ${dir}`);
  if (!fs.existsSync(py)) {
    progress.report({ message: "looking for Python" });
    const base = await basePython(bundle, log);
    if (token.isCancellationRequested) throw new SetupError("cancelled", "cancelled");
    progress.report({ message: `creating a virtual environment with Python ${base.version.join(".")}` });
    fs.mkdirSync(path.dirname(dir), { recursive: true });
    log(`$ ${base.python} -m venv ${dir}`);
    const r = await runProcess(base.python, ["-m", "venv", dir], { token, onLine: (l) => log(`  ${l}`) });
    if (r.cancelled || r.code !== 0 || !fs.existsSync(py)) {
      fs.rmSync(dir, { recursive: true, force: true });
      if (r.cancelled) throw new SetupError("cancelled", "cancelled");
      const hint = /ensurepip|No module named venv/.test(r.output)
        ? " The venv module or ensurepip is missing: on Debian/Ubuntu install python3-venv (sudo apt install python3-venv)."
        : "";
      throw new SetupError(`making the virtual environment failed (exit code ${r.code}).${hint} The log is in the Treewright output.`, "venv");
    }
  }
  progress.report({ message: `installing treewright ${bundle.version}` });
  await pipInstall(py, [bundle.wheel], log, progress, token);
  return py;
}

/** Installs an extra's missing requirements into `python`. */
export async function installExtra(
  python: string,
  extra: ExtraName,
  missing: string[],
  log: (s: string) => void,
  progress: vscode.Progress<{ message?: string; increment?: number }>,
  token: vscode.CancellationToken,
): Promise<void> {
  log(`installing treewright[${extra}] into ${python}: ${missing.join(" ")}`);
  await pipInstall(python, missing, log, progress, token);
}
