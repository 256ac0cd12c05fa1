"""What a Python interpreter says about itself and its treewright, as one JSON line on stdout.

Run by the VS Code extension (extension/src/environment.ts) on each candidate interpreter:
    python probe.py '{"gen": [...], "sim": [...]}'
The argument holds the bundled wheel's extras (requirement strings), used when the interpreter's
treewright has no installed metadata (a source checkout on sys.path, as scripts/setup's .venv).
Keys: executable, python [major, minor, micro], treewright (version, when its server imports) or error,
missing {extra: [requirements of that extra that are not installed]}.
"""
import importlib.metadata as md
import json
import re
import sys

out = {"executable": sys.executable, "python": list(sys.version_info[:3]), "missing": {}}
extras = json.loads(sys.argv[1]) if len(sys.argv) > 1 else {}
try:
    import treewright
    import treewright.lsp.server  # noqa: F401  the server's own imports (pygls, lsprotocol)

    try:
        out["treewright"] = md.version("treewright")
    except md.PackageNotFoundError:  # a source checkout on sys.path
        out["treewright"] = str(getattr(treewright, "__version__", "unknown"))
except Exception as e:  # any failure means: this interpreter cannot run the server
    out["error"] = f"{type(e).__name__}: {e}"

try:
    found = {}
    for r in md.requires("treewright") or []:
        req, _, marker = r.partition(";")
        m = re.search(r"extra\s*==\s*[\"']([^\"']+)", marker)
        if m:
            found.setdefault(m.group(1), []).append(req.strip())
    if found:
        extras = found
except md.PackageNotFoundError:
    pass


def flat(name, seen=()):
    """The requirements of an extra, with the extras it includes (treewright[sim]) expanded."""
    for r in extras.get(name, []):
        own = re.match(r"\s*treewright\s*\[([^\]]+)\]", r)
        if own:
            for x in own.group(1).split(","):
                if x.strip() not in seen:
                    yield from flat(x.strip(), seen + (name,))
        else:
            yield r


for name in extras:
    miss = []
    for r in dict.fromkeys(flat(name)):
        dist = re.match(r"[A-Za-z0-9._-]+", r)
        try:
            md.version(dist.group(0))
        except md.PackageNotFoundError:
            miss.append(r)
    out["missing"][name] = miss
print(json.dumps(out))
