"""Checking a task.json against schemas/task.schema.json (JSON Schema draft 2020-12).

jsonschema is not a dependency, so this interprets the subset of keywords the schema uses (KEYWORDS;
test/sim/test_task_paths.py checks that the schema uses no other). Errors are (where, what) pairs:
where is a path into the document such as world.scenarios.2.blocked or rule.locations[1].
"""
from __future__ import annotations

import json
import re
from functools import lru_cache

from .. import SCHEMAS

SCHEMA_FILE = SCHEMAS / "task.schema.json"

#: the keywords validate() understands; annotations (title, description, ...) are ignored
KEYWORDS = {"type", "enum", "const", "required", "properties", "patternProperties", "additionalProperties",
            "items", "minItems", "maxItems", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
            "minLength", "allOf", "if", "then", "$ref"}
ANNOTATIONS = {"$schema", "$id", "$defs", "$comment", "title", "description", "default", "examples"}


@lru_cache(maxsize=1)
def schema() -> dict:
    return json.loads(SCHEMA_FILE.read_text(encoding="utf-8"))


_TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    "integer": lambda v: (isinstance(v, int) and not isinstance(v, bool)) or (isinstance(v, float) and v.is_integer()),
}


def _kind(v) -> str:
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, (int, float)):
        return "a number"
    return {dict: "an object", list: "an array", str: "a string"}.get(type(v), type(v).__name__)


def _show(v) -> str:
    s = json.dumps(v)
    return s if len(s) <= 40 else s[:37] + "..."


def _key(path: str, k: str) -> str:
    return f"{path}.{k}" if path else k


def _resolve(ref: str, root: dict) -> dict:
    if not ref.startswith("#/"):
        raise ValueError(f"only local $ref are supported, not {ref!r}")
    node = root
    for part in ref[2:].split("/"):
        node = node[part.replace("~1", "/").replace("~0", "~")]
    return node


def validate(doc, sch: dict | None = None) -> list[tuple[str, str]]:
    """Every (where, what) problem of doc against the schema (the task schema by default)."""
    root = schema() if sch is None else sch
    out: list[tuple[str, str]] = []
    _check(doc, root, root, "", out)
    return out


def _check(v, s: dict, root: dict, path: str, out: list) -> None:
    if "$ref" in s:
        _check(v, _resolve(s["$ref"], root), root, path, out)
    t = s.get("type")
    if t is not None:
        types = [t] if isinstance(t, str) else list(t)
        if not any(_TYPES[x](v) for x in types):
            want = " or ".join(("an " if x[0] in "aeiou" else "a ") + x if x != "null" else "null" for x in types)
            out.append((path, f"must be {want}, not {_kind(v)} ({_show(v)})"))
            return  # the other keywords would only repeat it
    if "const" in s and v != s["const"]:
        out.append((path, f"must be {_show(s['const'])}, not {_show(v)}"))
    if "enum" in s and v not in s["enum"]:
        out.append((path, f"{_show(v)} is not one of: {', '.join(_show(e) for e in s['enum'])}"))
    if _TYPES["number"](v):
        if "minimum" in s and v < s["minimum"]:
            out.append((path, f"must be at least {s['minimum']}, not {_show(v)}"))
        if "maximum" in s and v > s["maximum"]:
            out.append((path, f"must be at most {s['maximum']}, not {_show(v)}"))
        if "exclusiveMinimum" in s and v <= s["exclusiveMinimum"]:
            out.append((path, f"must be more than {s['exclusiveMinimum']}, not {_show(v)}"))
        if "exclusiveMaximum" in s and v >= s["exclusiveMaximum"]:
            out.append((path, f"must be less than {s['exclusiveMaximum']}, not {_show(v)}"))
    if isinstance(v, str) and "minLength" in s and len(v) < s["minLength"]:
        out.append((path, "must not be empty" if s["minLength"] == 1 else f"must have at least {s['minLength']} characters"))
    if isinstance(v, list):
        if "minItems" in s and len(v) < s["minItems"]:
            out.append((path, f"must have at least {s['minItems']} items, not {len(v)}"))
        if "maxItems" in s and len(v) > s["maxItems"]:
            out.append((path, f"must have at most {s['maxItems']} items, not {len(v)}"))
        if isinstance(s.get("items"), dict):
            for i, x in enumerate(v):
                _check(x, s["items"], root, f"{path}[{i}]", out)
    if isinstance(v, dict):
        for k in s.get("required", []):
            if k not in v:
                out.append((path or "(top level)", f"missing required key {k!r}"))
        props = s.get("properties", {})
        pats = s.get("patternProperties", {})
        for k, x in v.items():
            matched = False
            if k in props:
                matched = True
                _check(x, props[k], root, _key(path, k), out)
            for pat, ps in pats.items():
                if re.search(pat, k):
                    matched = True
                    _check(x, ps, root, _key(path, k), out)
            if not matched:
                extra = s.get("additionalProperties", True)
                if extra is False:
                    allowed = ", ".join(sorted(props)) or "none"
                    out.append((_key(path, k), f"unknown key (allowed: {allowed})"))
                elif isinstance(extra, dict):
                    _check(x, extra, root, _key(path, k), out)
    for sub in s.get("allOf", []):
        _check(v, sub, root, path, out)
    if "if" in s:
        probe: list = []
        _check(v, s["if"], root, path, probe)
        if not probe and "then" in s:
            _check(v, s["then"], root, path, out)


def unknown_keywords(sch: dict | None = None) -> set[str]:
    """Keywords the schema uses that validate() does not interpret (should be none)."""
    root = schema() if sch is None else sch
    found: set[str] = set()

    def walk(s, in_props=False):
        if isinstance(s, dict):
            for k, x in s.items():
                if in_props:
                    walk(x)
                    continue
                if k not in KEYWORDS and k not in ANNOTATIONS:
                    found.add(k)
                if k in ("properties", "patternProperties", "$defs"):
                    walk(x, in_props=True)
                elif k not in ("enum", "const", "required", "default", "examples"):
                    walk(x)
        elif isinstance(s, list):
            for x in s:
                walk(x)

    walk(root)
    return found
