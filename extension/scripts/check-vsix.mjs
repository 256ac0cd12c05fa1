// Checks a packaged .vsix offline, as the registries would take it:
//   - ovsx's own checks (the library behind `ovsx publish`): its reading of the package's manifest,
//     validateManifest (publisher, name, version) and isLicenseOk (a licence field or LICENSE file);
//   - what Open VSX and the Marketplace need beyond that: lower-case name, semver version,
//     engines.vscode, a PNG icon of 128x128 or more inside the package, README and CHANGELOG inside,
//     no SVG in the README, the icon and the README's pictures present;
//   - what the extension itself needs: the bundle, the wheel with bundle.json, the probe script,
//     the webview assets; and nothing from the source tree besides.
//
//   node extension/scripts/check-vsix.mjs FILE.vsix      prints one line per check, exits 1 on a failure
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath } from "node:url";

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const require = createRequire(path.join(repo, "package.json"));
const ovsx = require("ovsx");
const { readZip, readVSIXPackage } = require("ovsx/lib/zip");

const vsix = process.argv[2];
if (!vsix) {
  console.error("usage: check-vsix.mjs FILE.vsix");
  process.exit(2);
}
let failed = 0;
const check = (name, ok, detail = "") => {
  if (!ok) failed++;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? `: ${detail}` : ""}`);
};

const files = await readZip(vsix, () => true);
const names = [...files.keys()];
const manifest = await readVSIXPackage(vsix);
let valid = true;
try {
  ovsx.validateManifest(manifest);
} catch (e) {
  valid = String(e.message ?? e);
}
check("ovsx validateManifest (publisher, name, version)", valid === true, valid === true ? `${manifest.publisher}.${manifest.name}@${manifest.version}` : valid);
// isLicenseOk reads package.json and the LICENSE file from a folder: give it the package's own
const fs = await import("node:fs");
const os = await import("node:os");
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "check-vsix-"));
fs.writeFileSync(path.join(tmp, "package.json"), files.get("extension/package.json"));
for (const n of names.filter((n) => /^extension\/licen[cs]e(\.(md|txt))?$/.test(n))) fs.writeFileSync(path.join(tmp, path.basename(n)), files.get(n));
check("ovsx isLicenseOk", await ovsx.isLicenseOk(tmp), `license "${manifest.license}", ${names.filter((n) => /licen[cs]e/.test(n)).join(", ")}`);
fs.rmSync(tmp, { recursive: true, force: true });

check("name is lower-case (Open VSX: namespace.name)", /^[a-z0-9][a-z0-9-]*$/.test(manifest.name) && /^[a-z0-9][a-z0-9-]*$/i.test(manifest.publisher), `${manifest.publisher}.${manifest.name}`);
check("version is semver", /^\d+\.\d+\.\d+(-[0-9A-Za-z.-]+)?$/.test(manifest.version), manifest.version);
check("engines.vscode", typeof manifest.engines?.vscode === "string", manifest.engines?.vscode);
check("repository, categories, keywords", !!manifest.repository && manifest.categories?.length > 0 && manifest.keywords?.length > 0 && manifest.keywords.length <= 30,
  `${manifest.categories?.join(", ")}; ${manifest.keywords?.length} keywords`);
const icon = manifest.icon && files.get(`extension/${manifest.icon}`.toLowerCase());
const png = (buf) => buf && buf.readUInt32BE(0) === 0x89504e47 ? [buf.readUInt32BE(16), buf.readUInt32BE(20)] : null;
const size = png(icon);
check("icon: a PNG of 128x128 or more inside the package", !!size && size[0] >= 128 && size[1] >= 128, `${manifest.icon} ${size?.join("x") ?? "missing"}`);
const readme = files.get("extension/readme.md")?.toString("utf8") ?? "";
check("README inside the package", readme.length > 500, `${readme.length} characters`);
check("README has no SVG", !/\.svg\b|<svg/i.test(readme));
const pics = [...readme.matchAll(/!\[[^\]]*\]\(([^)\s]+)/g)].map((m) => m[1]);
const missing = pics.filter((p) => !/^https:/.test(p) && !files.has(`extension/${p}`.toLowerCase()));
check("README pictures are in the package", pics.length > 0 && !missing.length, `${pics.length} pictures${missing.length ? `, missing ${missing.join(", ")}` : ""}`);
check("CHANGELOG inside the package", names.includes("extension/changelog.md"));
const manifestXml = files.get("extension.vsixmanifest")?.toString("utf8") ?? "";
check("extension.vsixmanifest names the icon and the licence", /Microsoft\.VisualStudio\.Services\.Icons\.Default/.test(manifestXml) && /<License>/.test(manifestXml));
const need = ["extension/dist/extension.js", "extension/dist/wheel/bundle.json", "extension/extension/python/probe.py", "extension/extension/media/tree.js", "extension/extension/media/tree.css"];
check("the extension's own files", need.every((n) => names.includes(n)), need.filter((n) => !names.includes(n)).join(", ") || "bundle, bundle.json, probe.py, webview assets");
let bundle = {};
try {
  bundle = JSON.parse(files.get("extension/dist/wheel/bundle.json").toString("utf8"));
} catch {
  /* checked below */
}
const wheel = bundle.wheel && files.get(`extension/dist/wheel/${bundle.wheel}`.toLowerCase());
check("the Treewright wheel bundle.json names is inside", !!wheel && !!bundle.version,
  `${bundle.wheel} (${wheel ? (wheel.length / 1048576).toFixed(1) : "?"} MiB), wheel ${bundle.version}, extension ${manifest.version}; extras ${Object.keys(bundle.extras ?? {}).join(", ")}`);
const stray = names.filter((n) => /^extension\/(server|test|node_modules|scripts|src|extension\/src|models|tasks|schemas)\//.test(n) || /\.(ts|map|py)$/.test(n) && !n.endsWith("probe.py"));
check("nothing else from the source tree", !stray.length, stray.slice(0, 5).join(", "));
const bytes = fs.statSync(vsix).size;
check("package size", bytes < 50 * 1048576, `${(bytes / 1048576).toFixed(1)} MiB in ${names.length} files`);
console.log(failed ? `check-vsix: ${failed} failed` : "check-vsix: all checks passed");
process.exit(failed ? 1 : 0);
