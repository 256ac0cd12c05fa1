"""The data engine's composed jobs (gen/compose.py): nested idioms on random palettes, each tree valid,
every named action, value and structure cue of its description in it, and the nesting the words ask for."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET

from treewright.bt.palette import resolve
from treewright.check import check_text
from treewright.gen.compose import composed_examples
from treewright.gen.data import LeakGuard
from treewright.gen.rank import coverage

EXS = composed_examples(400, seed=3)


def _palette(e, tmp_path, i):
    f = tmp_path / f"p{i}.xml"
    f.write_text(e["palette"])
    return resolve([str(f)])[0]


def test_composed_jobs_are_deterministic_and_varied():
    assert len(EXS) == 400
    again = composed_examples(400, seed=3)
    assert [e["tree"] for e in again] == [e["tree"] for e in EXS]
    assert [e["description"] for e in composed_examples(50, seed=4)] != [e["description"] for e in EXS[:50]]
    tags = {t for e in EXS for t in re.findall(r"<([A-Z]\w+)", e["tree"])}
    assert {"Repeat", "RetryUntilSuccessful", "Fallback", "Inverter", "Sequence"} <= tags
    assert len({e["description"] for e in EXS}) == 400


def test_every_tree_is_valid_and_covers_its_description(tmp_path):
    for i, e in enumerate(EXS):
        pal = _palette(e, tmp_path, i)
        _doc, diags = check_text(e["tree"], pal)
        assert not [d for d in diags if d.severity.label == "error"], (e["tree"], diags)
        cov = coverage(e["description"], pal, e["tree"])
        assert cov.score == 1.0, (e["description"], cov.to_dict())
        # no value in the tree that the description does not state (ports of the palette's nodes)
        for el in ET.fromstring(e["tree"]).iter():
            if el.tag in pal.user:
                for v in el.attrib.values():
                    assert v in e["description"], (v, e["description"])


def _children(el):
    return [c for c in el]


def test_the_nesting_follows_the_words():
    seen = set()
    for e in EXS:
        d, root = e["description"], ET.fromstring(e["tree"]).find("BehaviorTree")
        if "Before each move" in d or "Before every move" in d or "before moving" in d:
            # each move comes after a Fallback(condition, alternative) in its own Sequence
            stops = [s for s in root.iter("Sequence") if len(s) == 2 and s[0].tag == "Fallback"]
            assert stops and all(len(s[0]) == 2 for s in stops)
            seen.add("guard")
        m = re.search(r"At each \w+, if ", d)
        if m:
            inv = [f for f in root.iter("Fallback") if len(f) == 2 and f[0].tag == "Inverter"]
            n_stops = sum(1 for s in root.iter("Sequence") if any(c.tag == "Fallback" and c[0].tag == "Inverter" for c in s))
            assert inv and n_stops == len(inv) >= 2
            seen.add("conditional")
        if "If it still fails" in d:
            fb = root[0]
            assert fb.tag == "Fallback" and fb[0].tag == "RetryUntilSuccessful" and len(fb) == 2
            n = re.search(r"up to (\w+) attempts", d).group(1)
            assert fb[0].get("num_attempts") == {"two": "2", "three": "3", "four": "4", "five": "5"}.get(n, n)
            seen.add("retry-then")
        if re.search(r"\buntil\b", d):
            loop = next(root.iter("RetryUntilSuccessful"))
            assert loop.get("num_attempts") == "-1" and loop[0].tag == "Sequence"
            seen.add("until")
    assert seen == {"guard", "conditional", "retry-then", "until"}


def test_composed_jobs_stay_clear_of_the_evaluation_tasks():
    guard = LeakGuard()
    assert not [e for e in EXS if guard.leaks(e)]
