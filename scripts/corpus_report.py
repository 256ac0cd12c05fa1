"""Check the Ghzouli corpus (594 BehaviorTree.CPP trees from GitHub) and write docs/corpus-findings.md:
counts per code and a sample of findings per code, to read by eye.

    .venv/bin/python scripts/corpus_report.py [path/to/btcpp_final.zip]
"""
import collections
import sys
import time
import zipfile
from pathlib import Path

from treewright.check import check_text

here = Path(__file__).resolve().parents[1]
zpath = Path(sys.argv[1]) if len(sys.argv) > 1 else here / "test" / "data" / "ghzouli" / "btcpp_final.zip"
z = zipfile.ZipFile(zpath)
counts, files_with, samples = collections.Counter(), collections.Counter(), collections.defaultdict(list)
sev = {}
t0 = time.perf_counter()
n = 0
for name in sorted(z.namelist()):
    if not name.endswith(".xml"):
        continue
    n += 1
    text = z.read(name).decode("utf-8", "replace")
    doc, diags = check_text(text)
    for code in {d.code for d in diags}:
        files_with[code] += 1
    for d in diags:
        counts[d.code] += 1
        sev[d.code] = d.severity.label
        if len(samples[d.code]) < 3 and all(s[0] != name for s in samples[d.code]):
            line = doc.parsed.index.position(d.span.start)[0] + 1
            samples[d.code].append((name.rsplit("/", 1)[-1], line, d.message))
elapsed = time.perf_counter() - t0
out = [
    "# Findings on the Ghzouli corpus",
    "",
    f"`scripts/corpus_report.py` checked {n} files (594 BehaviorTree.CPP trees and one Atom feed) with the built-in",
    f"palette only (no project palettes: so most BT030 are project-specific nodes) in {elapsed:.1f} s.",
    "",
    "| code | severity | findings | files | sample (file:line: message) |",
    "|---|---|---|---|---|",
]
for code in sorted(counts):
    s = "<br>".join(f"`{f}`:{ln}: {m[:160]}" for f, ln, m in samples[code])
    out.append(f"| {code} | {sev[code]} | {counts[code]} | {files_with[code]} | {s.replace('|', '/')} |")
# the sections written by hand after the table (## ...) are kept
dest = here / "docs/corpus-findings.md"
old = dest.read_text() if dest.exists() else ""
kept = old[old.index("\n## ") + 1:] if "\n## " in old else ""
dest.write_text("\n".join(out) + "\n" + ("\n" + kept if kept else ""))
print("\n".join(out[:6]))
