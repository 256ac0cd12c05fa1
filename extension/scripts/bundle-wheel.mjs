// Builds the Treewright Python wheel into dist/wheel/ for the .vsix (run by `vscode:prepublish`, so by
// every `vsce package`), with dist/wheel/bundle.json: the file name, version, Requires-Python and extras,
// read from the wheel's own METADATA. The extension installs this wheel into its managed environment.
//
//   node extension/scripts/bundle-wheel.mjs     (python: $TREEWRIGHT_PYTHON, ./.venv/bin/python, python3)
//
// The build uses the interpreter's own setuptools when it has one (no download), else pip's isolated build.
import { execFileSync, spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const out = path.join(repo, "dist", "wheel");
const venvPy = path.join(repo, ".venv", process.platform === "win32" ? "Scripts/python.exe" : "bin/python");
const python = process.env.TREEWRIGHT_PYTHON || (fs.existsSync(venvPy) ? venvPy : "python3");

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
const hasSetuptools =
  spawnSync(python, ["-c", "import setuptools, sys; sys.exit(int(setuptools.__version__.split('.')[0]) < 68)"]).status === 0;
const args = ["-m", "pip", "wheel", "--no-deps", "--disable-pip-version-check", "-q", "-w", out,
  ...(hasSetuptools ? ["--no-build-isolation"] : []), path.join(repo, "server")];
console.error(`bundle-wheel: ${python} ${args.join(" ")}`);
// setuptools leaves build/ and treewright.egg-info/ in server/: removed again when this build made them
const leftovers = ["build", "treewright.egg-info"].map((d) => path.join(repo, "server", d)).filter((d) => !fs.existsSync(d));
try {
  execFileSync(python, args, { stdio: ["ignore", "inherit", "inherit"] });
} finally {
  for (const d of leftovers) fs.rmSync(d, { recursive: true, force: true });
}

const wheels = fs.readdirSync(out).filter((f) => /^treewright-.*\.whl$/.test(f));
if (wheels.length !== 1) throw new Error(`expected one treewright wheel in ${out}, found ${wheels.join(", ") || "none"}`);
const wheel = wheels[0];
const meta = JSON.parse(
  execFileSync(python, ["-c", `
import json, re, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
name = next(n for n in z.namelist() if re.fullmatch(r"[^/]+\\.dist-info/METADATA", n))
from email.parser import HeaderParser
m = HeaderParser().parsestr(z.read(name).decode("utf-8"))
extras = {}
for r in m.get_all("Requires-Dist") or []:
    req, _, marker = r.partition(";")
    x = re.search(r"extra\\s*==\\s*[\\"']([^\\"']+)", marker)
    if x:
        extras.setdefault(x.group(1), []).append(req.strip())
data = [n for n in z.namelist() if n.startswith("treewright/data/")]
print(json.dumps({"version": m["Version"], "requiresPython": m.get("Requires-Python") or "", "extras": extras, "dataFiles": len(data)}))
`, path.join(out, wheel)]).toString(),
);
const bundle = { wheel, ...meta };
fs.writeFileSync(path.join(out, "bundle.json"), JSON.stringify(bundle, null, 2) + "\n");
const size = (fs.statSync(path.join(out, wheel)).size / 1048576).toFixed(1);
console.error(`bundle-wheel: ${wheel} (${size} MiB, ${meta.dataFiles} data files, extras: ${Object.keys(meta.extras).join(", ") || "none"})`);
