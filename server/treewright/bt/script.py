"""BehaviorTree.CPP 4 scripting language: tokenizer, Pratt parser, interpreter.

Follows BT.CPP 4.10 (src/script_tokenizer.cpp, src/script_parser.cpp,
include/behaviortree_cpp/scripting/operators.hpp):

- statements separated by ``;``; the value of a script is its last statement;
- literals: integers (decimal, ``0x`` hex; int64), reals (``1.5``, ``1e3``),
  ``true``/``false`` (the number 1.0 / 0.0), ``'strings'`` (single quotes);
- names are blackboard keys (``@key`` = root blackboard) or enums;
- operators by binding power, loosest first: assignment ``:= = += -= *= /=``
  (non-associative), ternary ``? :``, ``||``, ``&&``, comparisons
  ``== != < > <= >=`` (chainable: ``1 < x < 3``), ``| ^``, ``&``,
  ``+ - ..``, ``* /``, prefix ``- ~ !``;
- arithmetic on numbers gives a double; ``+`` on two strings and ``..`` on
  strings/numbers concatenate; ``&& ||`` evaluate both sides (no
  short-circuit) and give 1.0/0.0; bitwise operators need integral values;
- comparing a string with a number converts the string to a number;
- ``:=`` creates an entry, ``=`` requires an existing one; assigning to a
  typed entry converts the value (a string through the entry's type).

Values are Python ``int`` (int64), ``float`` (double), ``bool`` and ``str``;
anything else a leaf put on the blackboard is passed through untouched.

Bounded: a script nests at most ``MAX_NESTING`` levels (parentheses, prefix operators, chained
``:=`` and ``?:``), past which it is refused as a syntax error, so neither the parser nor the
interpreter can exhaust Python's stack; runs of one operator level (``1+1+...+1``) are one flat
node, evaluated in a loop, whatever their length. Integer literals are int64, as in BT.CPP: a
literal that does not fit is a syntax error.

Public API: ``parse_script(text) -> Script`` (raises ``ScriptSyntaxError``),
``Script.evaluate(env)`` (raises ``ScriptError``), ``validate_script(text)``,
``to_bool(value)``, ``format_value(value)``. ``env`` is anything with the
small blackboard protocol used here: ``get_entry(key)``, ``create_entry(key)``
returning an object with ``value`` and ``type`` attributes and a ``touch()``
(or a ``treewright.sim.engine.blackboard.Blackboard``), plus an optional ``enums``
mapping name -> int.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache

from .types import python_kind
from .values import STRING_TYPES, convert_from_string, convert_value, format_value, is_number  # noqa: F401 (API)

__all__ = [
    "ScriptError",
    "ScriptSyntaxError",
    "Script",
    "parse_script",
    "validate_script",
    "to_bool",
    "format_value",
    "is_number",
]

_EPS = 1.1920928955078125e-07  # std::numeric_limits<float>::epsilon()


class ScriptError(Exception):
    """A script failed at run time (unknown variable, type mismatch, ...)."""


class ScriptSyntaxError(ScriptError):
    """A script could not be parsed; ``pos`` is the character offset in the script."""

    def __init__(self, message: str, pos: int = 0):
        super().__init__(message)
        self.pos = pos


# ---------------------------------------------------------------------------
# tokenizer

_TWO = {"..", "&&", "||", "==", "!=", "<=", ">=", ":=", "+=", "-=", "*=", "/="}
_ONE = set("+-*/&|^~!<>=?:();")
_IDENT_START = re.compile(r"[A-Za-z_@]")
_HEX = re.compile(r"0[xX]([0-9A-Fa-f]*)")
_DEC = re.compile(r"\d+")


@dataclass(frozen=True)
class Token:
    kind: str  # int real str bool ident op end error
    text: str
    pos: int


def tokenize(src: str) -> list[Token]:
    out: list[Token] = []
    i, n = 0, len(src)
    while i < n:
        c = src[i]
        if c in " \t\n\r":
            i += 1
            continue
        start = i
        if c == "'":
            j = src.find("'", i + 1)
            if j < 0:
                out.append(Token("error", src[i:], start))
                i = n
            else:
                out.append(Token("str", src[i + 1 : j], start))
                i = j + 1
            continue
        if c.isdigit() and c.isascii():
            m = _HEX.match(src, i)
            if m:
                i = m.end()
                err = not m.group(1)
                if i < n and (src[i] == "." or src[i].isalnum() or src[i] == "_"):
                    err = True
                    while i < n and (src[i].isalnum() or src[i] in "_."):
                        i += 1
                out.append(Token("error" if err else "int", src[start:i], start))
                continue
            i = _DEC.match(src, i).end()
            real = err = False
            if i < n and src[i] == ".":
                if i + 1 < n and src[i + 1] == ".":
                    pass  # "65.." = 65 then ..
                elif i + 1 < n and src[i + 1].isdigit():
                    real = True
                    i = _DEC.match(src, i + 1).end()
                else:
                    err = True
                    i += 1
                    while i < n and (src[i].isalnum() or src[i] in "_."):
                        i += 1
            if not err and i < n and src[i] in "eE":
                real = True
                i += 1
                if i < n and src[i] in "+-":
                    i += 1
                if i < n and src[i].isdigit():
                    i = _DEC.match(src, i).end()
                else:
                    err = True
            if not err and i < n and _IDENT_START.match(src[i]):
                err = True
                while i < n and (src[i].isalnum() or src[i] == "_"):
                    i += 1
            kind = "error" if err else ("real" if real else "int")
            out.append(Token(kind, src[start:i], start))
            continue
        if _IDENT_START.match(c):
            i += 1
            while i < n and (src[i].isalnum() or src[i] == "_") and src[i].isascii():
                i += 1
            text = src[start:i]
            out.append(Token("bool" if text in ("true", "false") else "ident", text, start))
            continue
        two = src[i : i + 2]
        if two in _TWO:
            out.append(Token("op", two, start))
            i += 2
            continue
        if c in _ONE:
            out.append(Token("op", c, start))
            i += 1
            continue
        out.append(Token("error", c, start))
        i += 1
    out.append(Token("end", "", n))
    return out


# ---------------------------------------------------------------------------
# values

def _num(v) -> float:
    return float(v)


_NUM_STR = re.compile(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?\s*$")


def string_to_double(s: str, enums=None) -> float:
    if s == "true":
        return 1.0
    if s == "false":
        return 0.0
    if enums and s in enums:
        return float(enums[s])
    if _NUM_STR.match(s):
        return float(s)
    raise ScriptError(f"can't convert the string '{s}' to a number")


def to_bool(v) -> bool:
    """Any value as a condition (ScriptCondition, _skipIf, ...)."""
    if isinstance(v, str):
        if v in ("true", "True", "TRUE", "1"):
            return True
        if v in ("false", "False", "FALSE", "0"):
            return False
        raise ScriptError(f"can't convert the string '{v}' to bool")
    if is_number(v):
        return v != 0
    if v is None:
        raise ScriptError("the value is not initialized")
    return bool(v)


def _to_int64(v) -> int:
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, int):
        return v
    if isinstance(v, float) and v.is_integer():
        return int(v)
    raise ScriptError("Binary operators are not allowed if one of the operands is not an integer")


# ---------------------------------------------------------------------------
# AST

class Expr:
    __slots__ = ()

    def evaluate(self, env):  # pragma: no cover - abstract
        raise NotImplementedError


class Literal(Expr):
    __slots__ = ("value",)

    def __init__(self, value):
        self.value = value

    def evaluate(self, env):
        return self.value


class Name(Expr):
    __slots__ = ("name",)

    def __init__(self, name):
        self.name = name

    def evaluate(self, env):
        enums = getattr(env, "enums", None)
        if enums and self.name in enums:
            return float(enums[self.name])
        entry = env.get_entry(self.name)
        if entry is None or entry.value is None:
            raise ScriptError(f"Variable not found: {self.name}")
        return entry.value


class Unary(Expr):
    __slots__ = ("op", "rhs")

    def __init__(self, op, rhs):
        self.op, self.rhs = op, rhs

    def evaluate(self, env):
        v = self.rhs.evaluate(env)
        if is_number(v):
            if self.op == "-":
                return -float(v)
            if self.op == "~":
                return float(~_to_int64(v))
            return float(not v)
        if isinstance(v, str):
            raise ScriptError(f"Invalid operator [{self.op}] for std::string")
        raise ScriptError(f"operator [{self.op}] not supported for this operand")


def _initialized(op: str, lv, rv) -> None:
    """BT.CPP's error for a binary operator with an operand not set."""
    if lv is None:
        raise ScriptError(f"The left operand of the operator [{op}] is not initialized")
    if rv is None:
        raise ScriptError(f"The right operand of the operator [{op}] is not initialized")


class Binary(Expr):
    """A left-associative run of operators of one binding power: ``a + b - c`` is
    ``Binary(["+", "-"], [a, b, c])``, evaluated left to right exactly as nested pairs would be,
    but in a loop (a thousand-term sum needs no deep recursion)."""

    __slots__ = ("ops", "operands")

    def __init__(self, ops, operands):
        self.ops, self.operands = ops, operands

    @property
    def op(self):
        return self.ops[-1]

    def evaluate(self, env):
        operands = self.operands
        lv = operands[0].evaluate(env)
        for op, rexpr in zip(self.ops, operands[1:]):
            lv = _binary(op, lv, rexpr.evaluate(env))
        return lv


def _binary(op, lv, rv):
    _initialized(op, lv, rv)
    ln, rn = is_number(lv), is_number(rv)
    if ln and rn:
        if op == "+":
            return float(lv) + float(rv)
        if op == "-":
            return float(lv) - float(rv)
        if op == "*":
            return float(lv) * float(rv)
        if op == "/":
            d = float(rv)
            if d == 0.0:
                n = float(lv)
                return math.nan if n == 0 else math.copysign(math.inf, n) * math.copysign(1.0, d)
            return float(lv) / d
        if op in ("&", "|", "^"):
            a, b = _to_int64(lv), _to_int64(rv)
            return float(a & b if op == "&" else a | b if op == "|" else a ^ b)
        if op == "&&":
            return float(bool(lv) and bool(rv))
        if op == "||":
            return float(bool(lv) or bool(rv))
    ls, rs = isinstance(lv, str), isinstance(rv, str)
    if ls and rs and op == "+":
        return _concat(lv, rv)
    if op == ".." and ((ls and rs) or (ls and rn) or (ln and rs)):
        return _concat(format_value(lv), format_value(rv))
    raise ScriptError(
        f"Operation [{op}] not permitted between {type_name(lv)} and {type_name(rv)}"
    )


#: the longest string a script may build (characters): a script that doubles a string on every tick
#: would otherwise take all memory within a few dozen ticks
MAX_STRING = 1 << 20


def _concat(a: str, b: str) -> str:
    n = len(a) + len(b)
    if n > MAX_STRING:
        raise ScriptError(f"the string would be {n:,} characters long: Treewright's simulator caps strings a "
                          f"script builds at {MAX_STRING:,} characters (does the script grow a string on every tick?)")
    return a + b


def type_name(v) -> str:
    """A script value's type as BT.CPP's script errors name it (std::string, bool, int64, double)."""
    k = python_kind(v)
    return ("std::string" if k == "string" else k) if k else type(v).__name__


def _same(a, b) -> bool:
    if isinstance(a, float) or isinstance(b, float):
        return abs(a - b) <= _EPS
    return a == b


def _cmp(op, a, b) -> bool:
    if op == "==":
        return _same(a, b)
    if op == "!=":
        return not _same(a, b)
    if op == "<":
        return a < b
    if op == ">":
        return a > b
    if op == "<=":
        return a <= b
    return a >= b


class Comparison(Expr):
    __slots__ = ("ops", "operands")

    def __init__(self, ops, operands):
        self.ops, self.operands = ops, operands

    def evaluate(self, env):
        enums = getattr(env, "enums", None)
        lv = self.operands[0].evaluate(env)
        for op, rexpr in zip(self.ops, self.operands[1:]):
            rv = rexpr.evaluate(env)
            _initialized(op, lv, rv)
            ln, rn = is_number(lv), is_number(rv)
            if ln and rn:
                ok = _cmp(op, float(lv), float(rv))
            elif isinstance(lv, str) and isinstance(rv, str):
                ok = _cmp(op, lv, rv)
            elif isinstance(lv, str) and rn:
                ok = _cmp(op, string_to_double(lv, enums), float(rv))
            elif ln and isinstance(rv, str):
                ok = _cmp(op, float(lv), string_to_double(rv, enums))
            elif op in ("==", "!=") and type(lv) is type(rv):
                ok = (lv == rv) == (op == "==")
            else:
                raise ScriptError(
                    f"Can't mix different types in Comparison. Left operand [{type_name(lv)}] "
                    f"right operand [{type_name(rv)}]"
                )
            if not ok:
                return 0.0
            lv = rv
        return 1.0


class Ternary(Expr):
    __slots__ = ("cond", "then", "other")

    def __init__(self, cond, then, other):
        self.cond, self.then, self.other = cond, then, other

    def evaluate(self, env):
        v = self.cond.evaluate(env)
        if isinstance(v, str):
            valid = len(v) > 0
        elif v is None:
            raise ScriptError("The condition of the operator [?] is not initialized")
        else:
            valid = float(v) != 0.0 if is_number(v) else bool(v)
        return self.then.evaluate(env) if valid else self.other.evaluate(env)


class Assignment(Expr):
    __slots__ = ("op", "target", "rhs")

    def __init__(self, op, target, rhs):
        self.op, self.target, self.rhs = op, target, rhs

    def evaluate(self, env):
        if not isinstance(self.target, Name):
            raise ScriptError("Assignment left operand not a blackboard entry")
        key = self.target.name
        op = self.op
        entry = env.get_entry(key)
        if entry is None:
            if op == ":=":
                entry = env.create_entry(key)
            else:
                raise ScriptError(
                    f"The blackboard entry [{key}] doesn't exist, yet. If you want to create a "
                    f"new one, use the operator [:=] instead of [=]"
                )
        value = self.rhs.evaluate(env)
        if value is None:
            raise ScriptError(f"The right operand of the operator [{op}] is not initialized")
        if op in (":=", "="):
            new = assign_value(entry, value, key, getattr(env, "enums", None))
        else:
            cur = entry.value
            if cur is None:
                raise ScriptError(f"The left operand of the operator [{op}] is not initialized")
            if is_number(value):
                if not is_number(cur):
                    raise ScriptError("This Assignment operator can't be used with a non-numeric type")
                a, b = float(cur), float(value)
                tmp = a + b if op == "+=" else a - b if op == "-=" else a * b if op == "*=" else (
                    a / b if b != 0 else (math.nan if a == 0 else math.copysign(math.inf, a))
                )
            elif isinstance(value, str):
                if op != "+=":
                    raise ScriptError("Operator not supported for strings")
                tmp = _concat(format_value(cur), value)
            else:
                raise ScriptError(f"operator [{op}] not supported for {type_name(value)}")
            new = coerce_like(cur, tmp, key)
        entry.value = new
        entry.touch()
        return new


def coerce_like(cur, value, key):
    """Any::copyInto: keep the destination's type."""
    if isinstance(cur, bool):
        if is_number(value) and float(value) in (0.0, 1.0):
            return bool(value)
        raise ScriptError(f"Error assigning a value to entry [{key}] with type [bool]")
    if isinstance(cur, int):
        if isinstance(value, (int, bool)):
            return int(value)
        if isinstance(value, float) and value.is_integer():
            return int(value)
        raise ScriptError(
            f"Error assigning a value to entry [{key}] with type [int64]: "
            f"Invalid floating point to integer conversion ({format_value(value)})"
        )
    if isinstance(cur, float):
        if is_number(value):
            return float(value)
        raise ScriptError(f"Error assigning a value to entry [{key}] with type [double]")
    if isinstance(cur, str):
        if isinstance(value, str):
            return value
        raise ScriptError(
            f"Error assigning a value to entry [{key}] with type [std::string]. The right "
            f"operand has type [{type_name(value)}] and can't be converted to [std::string]"
        )
    return value


def assign_value(entry, value, key, enums=None):
    """The value ``:=``/``=`` stores into ``entry`` (BT.CPP's typing rules)."""
    cur = entry.value
    etype = getattr(entry, "type", None)
    if cur is None and not etype:
        return value
    if isinstance(value, str) and not isinstance(cur, str):
        if etype and etype not in STRING_TYPES:
            try:
                return convert_from_string(value, etype)
            except ValueError as e:
                raise ScriptError(f"Error assigning a value to entry [{key}] with type [{etype}]: {e}")
        if is_number(cur):
            return coerce_like(cur, string_to_double(value, enums), key)
        if cur is None:
            return value
        raise ScriptError(
            f"Error assigning a value to entry [{key}]: the right operand is a string, "
            f"can't convert to {type_name(cur)}"
        )
    if cur is None:
        try:
            return convert_value(value, etype)
        except ValueError as e:
            raise ScriptError(f"Error assigning a value to entry [{key}] with type [{etype}]: {e}")
    return coerce_like(cur, value, key)




# ---------------------------------------------------------------------------
# parser (Pratt, binding powers as BT.CPP 4.10)

_ASSIGN = {":=", "=", "+=", "-=", "*=", "/="}
_COMPARE = {"==", "!=", "<", ">", "<=", ">="}
_LBP = {
    ":=": 2, "=": 2, "+=": 2, "-=": 2, "*=": 2, "/=": 2,
    "?": 4, "||": 6, "&&": 8,
    "==": 10, "!=": 10, "<": 10, ">": 10, "<=": 10, ">=": 10,
    "|": 12, "^": 12, "&": 14, "+": 16, "-": 16, "..": 16, "*": 18, "/": 18,
}
_PREFIX_BP = 20

#: how deeply a script may nest (parentheses, prefix operators, chained := and ?:, operator levels);
#: real scripts nest a handful of levels, and a bound keeps parser and interpreter off Python's stack limit
MAX_NESTING = 100
_INT64_MAX = 2 ** 63 - 1


class _Parser:
    def __init__(self, src: str):
        self.src = src
        self.toks = tokenize(src)
        self.i = 0
        self.depth = 0

    def peek(self) -> Token:
        return self.toks[self.i]

    def advance(self) -> Token:
        t = self.toks[self.i]
        if t.kind != "end":
            self.i += 1
        return t

    def error(self, msg: str, tok: Token):
        got = tok.text if tok.kind != "end" else "end of script"
        raise ScriptSyntaxError(f"{msg} at position {tok.pos} (got '{got}')", tok.pos)

    def parse_all(self) -> list[Expr]:
        stmts = []
        while self.peek().kind != "end":
            if self.peek().kind == "op" and self.peek().text == ";":
                self.advance()
                continue
            before = self.i
            stmts.append(self.expr(0)[0])
            if self.i == before:  # pragma: no cover - prefix() always consumes or raises
                self.error("Unexpected token", self.peek())
        return stmts

    def _tall(self, height: int, at: Token) -> int:
        """height, unless a node that tall would nest deeper than MAX_NESTING."""
        if height > MAX_NESTING:
            raise ScriptSyntaxError(
                f"the script nests too deeply at position {at.pos}: more than {MAX_NESTING} levels of "
                "parentheses, operators, := or ?:", at.pos)
        return height

    # prefix() and expr() return (node, height): the number of nodes on the longest path down from it,
    # which is how deep evaluate() recurses; both are kept within MAX_NESTING (parse depth included)

    def prefix(self) -> tuple[Expr, int]:
        t = self.peek()
        if t.kind == "op":
            if t.text in ("-", "~", "!"):
                self.advance()
                rhs, h = self.expr(_PREFIX_BP)
                return Unary(t.text, rhs), self._tall(h + 1, t)
            if t.text == "(":
                self.advance()
                e = self.expr(0)
                r = self.peek()
                if not (r.kind == "op" and r.text == ")"):
                    self.error("expected ')'", r)
                self.advance()
                return e
        elif t.kind == "bool":
            self.advance()
            return Literal(1.0 if t.text == "true" else 0.0), 1
        elif t.kind == "int":
            self.advance()
            hexa = t.text[:2] in ("0x", "0X")
            digits = t.text[2:].lstrip("0") if hexa else t.text.lstrip("0")
            # int64, as BT.CPP: the length test first, so a 5,000-digit literal costs no conversion
            v = None if len(digits) > (16 if hexa else 19) else int(digits or "0", 16 if hexa else 10)
            if v is None or (not hexa and v > _INT64_MAX):
                shown = t.text if len(t.text) <= 24 else t.text[:12] + "..." + t.text[-4:]
                raise ScriptSyntaxError(
                    f"the integer {shown} at position {t.pos} does not fit in 64 bits ({len(t.text):,} characters)",
                    t.pos)
            return Literal(v), 1
        elif t.kind == "real":
            self.advance()
            return Literal(float(t.text)), 1
        elif t.kind == "str":
            self.advance()
            return Literal(t.text), 1
        elif t.kind == "ident":
            self.advance()
            return Name(t.text), 1
        elif t.kind == "error":
            raise ScriptSyntaxError(f"Invalid token '{t.text}' at position {t.pos}", t.pos)
        self.error("Expected operand", t)

    def expr(self, min_bp: int) -> tuple[Expr, int]:
        self.depth += 1  # the parser's own recursion (parentheses nest without adding nodes)
        self._tall(self.depth, self.peek())
        left, height = self.prefix()
        run_bp = None  # the binding power of the flat Binary run `left` is, if any
        while True:
            t = self.peek()
            if t.kind != "op":
                break
            lbp = _LBP.get(t.text, -1)
            if lbp < 0 or lbp < min_bp:
                break
            op = t.text
            if op in _ASSIGN:
                self.advance()
                if not isinstance(left, Name):
                    raise ScriptSyntaxError(
                        f"the left side of [{op}] at position {t.pos} must be a blackboard entry", t.pos
                    )
                rhs, h = self.expr(0)
                left, height = Assignment(op, left, rhs), self._tall(max(height, h) + 1, t)
                break
            if op == "?":
                self.advance()
                then, h1 = self.expr(0)
                c = self.peek()
                if not (c.kind == "op" and c.text == ":"):
                    self.error("expected ':' in ternary expression", c)
                self.advance()
                other, h2 = self.expr(4)
                left, height = Ternary(left, then, other), self._tall(max(height, h1, h2) + 1, t)
                break
            if op in _COMPARE:
                ops, operands, h = [], [left], height
                while self.peek().kind == "op" and self.peek().text in _COMPARE:
                    ops.append(self.advance().text)
                    rhs, hr = self.expr(11)
                    operands.append(rhs)
                    h = max(h, hr)
                left, height = Comparison(ops, operands), self._tall(h + 1, t)
                run_bp = None
                continue
            self.advance()
            rhs, h = self.expr(lbp + 1)
            if run_bp == lbp:  # same level as the run so far: extend it (left-associative)
                left.ops.append(op)
                left.operands.append(rhs)
                height = self._tall(max(height, h + 1), t)
            else:
                left, height = Binary([op], [left, rhs]), self._tall(max(height, h) + 1, t)
                run_bp = lbp
        self.depth -= 1
        return left, height


class Script:
    """A parsed script; ``evaluate(env)`` runs its statements and returns the last value."""

    __slots__ = ("source", "statements")

    def __init__(self, source: str, statements: list[Expr]):
        self.source = source
        self.statements = statements

    def evaluate(self, env):
        result = None
        try:
            for s in self.statements:
                result = s.evaluate(env)
        except ScriptError as e:
            raise ScriptError(f"Error in script [{self.source}]: {e}") from None
        except (TypeError, ValueError, OverflowError) as e:
            raise ScriptError(f"Error in script [{self.source}]: {e}") from None
        except RecursionError:  # deep in a deep tree: the script's own nesting is bounded by the parser
            raise ScriptError(f"Error in script [{self.source}]: nested too deeply to evaluate here") from None
        return result

    def __repr__(self):
        return f"Script({self.source!r})"


@lru_cache(maxsize=1024)
def parse_script(source: str) -> Script:
    """Parse a script; raises ScriptSyntaxError (with .pos) when it is not valid."""
    try:
        stmts = _Parser(source).parse_all()
    except RecursionError:  # called deep in a deep stack already: the script's own nesting is bounded
        raise ScriptSyntaxError("the script is nested too deeply to be parsed here", 0) from None
    if not stmts:
        raise ScriptSyntaxError("Empty Script", 0)
    return Script(source, stmts)


def validate_script(source: str) -> str | None:
    """None when the script parses, else the error message."""
    try:
        parse_script(source)
    except ScriptSyntaxError as e:
        return str(e)
    return None
