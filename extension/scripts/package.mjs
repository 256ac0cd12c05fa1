// Packages the extension: `vsce package` (whose vscode:prepublish step bundles the TypeScript and builds the
// Python wheel into dist/wheel/), with the marketplace README, then checks the .vsix (check-vsix.mjs).
//
//   node extension/scripts/package.mjs [--out FILE.vsix]      (default build/treewright.vsix; Node 22+)
//
// README pictures are relative links into extension/images/: VS Code and Open VSX show them from the
// package. For the Visual Studio Marketplace web page, which needs absolute URLs, set
// TREEWRIGHT_IMAGES_URL to the public folder that holds extension/images/ (vsce --baseImagesUrl).
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const argv = process.argv.slice(2);
const k = argv.indexOf("--out");
const out = path.resolve(k >= 0 ? argv[k + 1] : path.join(repo, "build", "treewright.vsix"));
if (Number(process.versions.node.split(".")[0]) < 22) {
  console.error(`package: vsce 4 needs Node 22 or newer (this is ${process.version}); scripts/e2e brings Node 24`);
  process.exit(1);
}
fs.mkdirSync(path.dirname(out), { recursive: true });
const vsce = path.join(repo, "node_modules", "@vscode", "vsce", "vsce");
const images = process.env.TREEWRIGHT_IMAGES_URL;
const args = ["package", "--no-dependencies", "--readme-path", "extension/README.md", "-o", out,
  ...(images ? ["--baseImagesUrl", images] : ["--no-rewrite-relative-links"])];
execFileSync(process.execPath, [vsce, ...args], { cwd: repo, stdio: "inherit" });
try {
  execFileSync(process.execPath, [path.join(repo, "extension", "scripts", "check-vsix.mjs"), out], { cwd: repo, stdio: "inherit" });
} catch {
  process.exit(1); // check-vsix said which check failed
}
