"""A rule-based draft of the tree, read from the description's words: one more candidate for the search.

The small model often loses the structure a description spells out (the third of three stops, the
``until`` loop, the otherwise branch). The draft reads the description the way a robotics engineer
would and builds the idioms' trees from the palette:

- **mentions**: a palette node is mentioned where the words of its ID appear close together
  ("presses the call button" → ``PressCallButton``, "the floor is clean" → ``FloorIsClean``); an
  action also by its verb alone ("grasps the mug" → ``GraspDish``), with a few robot verbs standing
  for each other (visit / go / drive / travel ...);
- **values**: quoted names, numbers and coordinate pairs go to the ports of the node they stand next
  to, by the port's type and name ("0.25 ml" → ``volume_ml``, reservoir "buffer" → ``reservoir``); a
  node given a list of values ("visit "T1", "T2" and "T3"", "drive to (2, 1), then to (7, 4)") is
  written once per value;
- **structure**: "up to N attempts" → RetryUntilSuccessful; "repeat N times" / "N times" → Repeat;
  "if C, A; otherwise B" → IfThenElse; "if C, A" → Fallback(Inverter(C), A); "A until C" → a
  RetryUntilSuccessful(-1) over A then C; "in case of failure / should X fail, R" → Fallback(X or the
  job, R); "at each X, ..." → the steps once per stop of the list before it;
- **lists**: bare lists ("beds 3, 6 and 11"), records ("P1" gets 120 kg, ...), ``|`` tables and values per
  stop give each stop its values; "do the same at ..." and "repeat (1)-(2) for row 4" write steps again;
- **what is no step**: the robot's name, a summary or title, a place, an action said not to be done.

The README (Generation, item 2) lists the idioms one by one; ``test/gen/test_draft.py`` has one case each.

``draft(description, palette)`` gives the tree's XML, or None when the words name no palette node.
The draft is never the only candidate: the search ranks it with the model's trees (validator,
simulation, coverage); on a coverage tie the draft wins (the decoded trees that tied with it had their
structure wrong in every held-out case read).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

from . import grounding as G
from .grammar import COORDINATE_GROUPS

# --- words ------------------------------------------------------------------------------------------

_STOP = {"a", "an", "the", "is", "are", "has", "have", "in", "into", "to", "at", "on", "of", "for", "from", "with",
         "and", "or", "up", "it", "its", "by", "all", "be", "not", "off", "out", "down", "over"}
#: robot verbs that stand for each other when the palette's verb is not in the text
_VERB_GROUPS = [
    {"go", "goto", "move", "drive", "travel", "navigate", "head", "visit", "approach", "reach", "fly", "walk",
     "proceed", "patrol", "roll", "sail", "swim", "transit", "enter", "follow", "cross", "park"},
    {"adjust", "change", "tune", "configure"},
    {"lower", "down", "descend", "sink", "land"},
    {"raise", "up", "lift", "hoist", "ascend", "climb"},
    {"pick", "grasp", "grab", "take", "collect", "fetch", "lift", "get", "retrieve", "gather", "harvest"},
    {"place", "put", "drop", "deposit", "release", "set", "leave", "stow", "store", "insert"},
    {"scan", "inspect", "examine", "survey", "check", "look", "read", "detect", "search", "locate", "find"},
    {"report", "notify", "alert", "tell", "send", "announce", "inform", "signal", "warn", "call", "message"},
    {"photograph", "photo", "capture", "snap", "shoot", "image", "picture", "shot"},
    {"discard", "throw", "toss", "dispose", "scrap", "trash"},
    {"charge", "recharge", "dock"},
    {"say", "speak", "greet", "announce", "narrate", "tell", "recite", "broadcast"},
    {"wait", "pause", "sleep", "hold"},
    {"return", "home"},
    {"retract", "pull", "withdraw", "retreat", "extract"},
    {"drill", "bore"},
    {"clean", "scrub", "brush", "wash", "wipe"},
    {"load", "fill"},
    {"unload", "empty", "dump", "drain", "discharge"},
    {"cut", "trim", "prune", "clip", "snip", "chop"},
    {"stop", "halt", "abort", "cancel", "freeze", "cut", "end", "terminate"},
    {"spray", "rinse", "hose", "squirt"},
    {"tamp", "firm", "compact", "press"},
    {"close", "shut"},
    {"push", "shove", "nudge"},
    {"serve", "hand", "deliver", "give", "present", "offer"},
]
_SYN: dict[str, set[str]] = {}
#: words that stand for a verb only after its noun ("blade up"), never alone ("picks up a tip")
_PARTICLES = {"up", "down"}


def stem(w: str) -> str:
    """A crude stem that maps a verb's and a noun's forms to one string (passes/pass, mowed/mow, placing/place)."""
    w = w.lower()
    if w in ("goes", "does"):
        return w[:2]
    if len(w) > 4 and w.endswith("ies"):
        w = w[:-3] + "y"
    elif len(w) > 4 and re.search(r"(ss|x|z|ch|sh)es$", w):
        w = w[:-2]
    elif len(w) > 3 and w.endswith("s") and not w.endswith("ss"):
        w = w[:-1]
    if len(w) > 5 and w.endswith("ing"):
        w = w[:-3]
    elif len(w) > 4 and w.endswith("ed"):
        w = w[:-2]
    if len(w) > 3 and w[-1] == w[-2] and w[-1] not in "aeiou":
        w = w[:-1]  # dropp -> drop, pass -> pas (both forms alike)
    if len(w) > 3 and w.endswith("e"):
        w = w[:-1]
    return w


#: verbs that a more particular verb may stand for, one way only: "lower the forks" sets their height, but
#: "lower" and "raise" are no synonyms of each other
_BROADER = {stem(k): {stem(x) for x in v} for k, v in {
    "set": ("lower", "raise", "adjust", "change", "tune", "configure", "switch", "turn"),
}.items()}


def _synonyms(verb: str) -> set[str]:
    return _SYN.get(verb, set()) | _BROADER.get(verb, set())


for _g in _VERB_GROUPS:
    for _v in _g:
        _SYN.setdefault(stem(_v), set()).update(stem(x) for x in _g)


def same_word(text_stem: str, word: str) -> bool:
    """A text word is an ID's word: the same stem, or the ID's word of 4 letters or more begins it
    ("charger" for Charge, "scanner" for Scan)."""
    if text_stem == word:
        return True
    if len(text_stem) >= 5 and word.startswith(text_stem) and (word[len(text_stem):] in _SUFFIXES
                                                               or word[len(text_stem) + 1:] in _SUFFIXES):
        return True  # "announce" for PlayAnnouncement, "inspect" for RunInspection: the act's noun in the ID
    if len(word) < 4 or not text_stem.startswith(word):
        return False
    rest = text_stem[len(word):]
    return len(rest) <= 3 or rest in _SUFFIXES or rest[1:] in _SUFFIXES  # measur-ement


def agent_noun(text_stem: str, word: str) -> bool:
    """ "pusher" for Push, "scanner" for Scan: the noun of the one who does it (the robot, a tool), not the act
    ("feed pusher, barn 2: ..." names the robot)."""
    rest = text_stem[len(word):] if text_stem.startswith(word) else ""
    return rest in ("er", "r", "or") or (len(rest) == 3 and rest[1:] == "er" and rest[0] == word[-1])


#: endings that make a noun of an ID's word: "placement" for Place, "inspection" for Inspect
_SUFFIXES = {"ment", "ion", "ation", "ance", "ence", "ure", "age"}

#: a condition's word that says how things are, not what: "IsBatteryOk" is mentioned by "the battery is above 20 %"
_PRESENCE = {stem(w) for w in ("detected", "found", "present", "visible", "seen", "exists", "spotted", "detect")}
_ASKS_PRESENCE = {"theres", "there's", "there", "any", "no", "for", "if", "whether", "a", "an"}
#: first words of IDs that name a part of the robot ("CameraDetectRipeBerry", "ArmPickAt")
_DEVICE_NOUNS = {stem(w) for w in ("camera", "cam", "arm", "base", "gripper", "lidar", "nav", "uav", "drone", "robot", "bot",
                                   "vision", "gantry", "crane", "hoist", "conveyor", "belt", "bay", "cell", "fryer")}
#: verbs whose object names the act: "grab a shot", "take a scan", "do a sweep", "run a pass"
_LIGHT_VERBS = {stem(w) for w in ("take", "grab", "get", "make", "do", "run", "give", "perform", "carry")}
_PARTICLE_WORDS = {"on", "off", "up", "down", "in", "out", "over"}
_CHECK_VERBS = {stem(w) for w in ("check", "verify", "test", "query", "get", "read", "monitor", "measure")}
_STATE_WORDS = {"ok", "okay", "good", "fine", "ready", "valid", "enough", "sufficient", "true", "state", "status"}


def name_words(name: str) -> list[str]:
    """An ID's words: CamelCase, snake_case and digits split ("PickUpTip" → pick, up, tip)."""
    return [w.lower() for w in re.findall(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+", name)]


# --- the sentence as tokens ---------------------------------------------------------------------------

@dataclass
class Tok:
    kind: str  # word | quoted | number | tuple | punct
    text: str  # as written (quoted: the inside; tuple: "(2, 1)")
    stem: str = ""
    parts: tuple = ()  # a tuple's numbers


_TOKEN = re.compile(
    r'"(?P<q1>[^"\n]{1,200})"|\u201c(?P<q2>[^\u201d\n]{1,200})\u201d|(?<![A-Za-z0-9])\'(?P<q3>[^\'\n]{1,200})\'(?![A-Za-z0-9])'
    r"|\((?P<tup>\s*-?\d+(?:\.\d+)?(?:\s*,\s*-?\d+(?:\.\d+)?){1,3}\s*)\)"
    r"|(?P<code>(?<![A-Za-z0-9_])(?:[A-Z]{1,3}-?\d{1,4}[A-Za-z]?|\d{1,3}[A-Z]|[A-Za-z]{1,10}-\d{1,4}[A-Za-z]?)(?![A-Za-z0-9_-]))"
    r"|(?P<ident>(?<![A-Za-z0-9_])[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)+(?:\.[A-Za-z0-9]{1,6})?(?![A-Za-z0-9_]))"
    r"|(?P<num>(?<![A-Za-z0-9_.])-?\d+(?:\.\d+)?(?![A-Za-z]))"
    r"|(?P<word>[A-Za-z][A-Za-z0-9_']*(?:-\d[A-Za-z0-9]*)*)"
    r"|(?P<punct>->|=>|[,;:.!?()])")


def tokens(text: str) -> list[Tok]:
    out = []
    text = re.sub(r"(?:\+/-|\+-|\u00b1)\s*(?=\d)", "", text)  # "+/-3 mm", "±3 mm": a tolerance of 3
    text = re.sub(r"\b(\d{1,3})\s*[x\u00d7](?![A-Za-z0-9])", r"\1 times", text)  # "shake 3x": 3 times
    text = re.sub(r"\b(\d{2,3}(?:\.\d+)?)\s?\u00b0?([CF])\b", r"\1 \2", text)  # "at least 175C": 175 degrees
    for m in _TOKEN.finditer(text):
        q = m.group("q1") or m.group("q2") or m.group("q3")
        if q is not None:
            out.append(Tok("quoted", q))
        elif m.group("tup"):
            parts = tuple(p.strip() for p in m.group("tup").split(","))
            out.append(Tok("tuple", "(" + ", ".join(parts) + ")", parts=parts))
        elif m.group("ident"):
            out.append(Tok("quoted", m.group("ident")))  # "from stacker STACK_A", "to ward_4B_station": a name written bare
        elif m.group("code"):
            out.append(Tok("quoted", m.group("code")))  # "wells B1, B2", "manhole MH-22": a name written bare
        elif m.group("num"):
            out.append(Tok("number", m.group("num")))
        elif m.group("word"):
            w = m.group("word")
            if w.lower() in G.NUMBER_WORDS and w.lower() not in ("one", "once", "twice", "thrice"):  # counts, no values
                out.append(Tok("number", str(G.NUMBER_WORDS[w.lower()]), stem=w.lower()))
            else:
                out.append(Tok("word", w, stem(w)))
        else:
            out.append(Tok("punct", m.group("punct")))
    for k, t in enumerate(out):
        if t.kind == "word" and t.stem == "put" and any(x.text.lower() == "back" for x in out[k + 1:k + 5]):
            t.stem = stem("replace")  # "put the lid back on": replace it
        if t.kind == "word" and t.text.lower() == "one" and k and out[k - 1].text.lower() == "by":
            out[k] = Tok("number", "1", stem="one")  # "descend by one floor"
    return out


_SENTENCE = re.compile(r"(?<=[.!?])\s+(?=[A-Za-z\"\u201c(/])|\n+|\s*//+\s*")


def sentences(text: str) -> list[str]:
    return [s.strip() for s in _SENTENCE.split(text or "") if s.strip()]


# --- the palette's nodes as words ---------------------------------------------------------------------

@dataclass
class NodeWords:
    name: str
    category: str
    words: list[str]  # stems of the ID's content words
    verb: str | None  # the first word of an action (its verb)
    ports: list = field(default_factory=list)
    outputs: list = field(default_factory=list)  # output port names
    listed: bool = False  # the description lists it ("The available actions are: ..."): it is to be used
    prefix: str | None = None  # a first word several IDs share ("Fryer" of FryerLowerBasket): a namespace, no verb


def _node_words(palette) -> list[NodeWords]:
    out = []
    plain = {}
    for m in palette.user.values():
        if m.category in ("Action", "Condition"):
            k = tuple(stem(w) for w in name_words(m.name) if w not in _STOP and not w.isdigit())
            plain[k] = plain.get(k, 0) + 1
    for m in palette.user.values():
        if m.category not in ("Action", "Condition"):
            continue
        ws = [stem(w) for w in name_words(m.name) if w not in _STOP and not w.isdigit()]
        if plain.get(tuple(ws), 0) > 1:
            # "brush_on" / "brush_off": the particle is what tells them apart, it stays a word of each
            ws = [stem(w) for w in name_words(m.name) if (w not in _STOP or w in _PARTICLE_WORDS) and not w.isdigit()]
        if m.category == "Condition" and len(ws) >= 3 and ws[0] in _CHECK_VERBS:
            ws = ws[1:]  # "check_wind_speed": the wind speed is what the words name, "check" asks for it
        if not ws:
            continue
        verb = ws[0] if m.category == "Action" else None
        ports = [p for p in m.ports.values() if p.direction in ("input", "inout")]
        outs = [p.name for p in m.ports.values() if p.direction in ("output", "inout")]
        out.append(NodeWords(m.name, m.category, ws, verb, ports, outs))
    # "FryerLowerBasket", "ElevatorCall", "bay_open_hatch": a first word three or more IDs share, that is no robot
    # verb, is a namespace; the verb is the word after it, and a mention may leave the namespace out
    firsts: dict[str, int] = {}
    for n in out:
        if len(n.words) >= 2:
            firsts[n.words[0]] = firsts.get(n.words[0], 0) + 1
    verbs_after: dict[str, int] = {}  # "LiftCall", "LiftEnter", "LiftSelectFloor": verbs after a shared first word
    for n in out:
        if len(n.words) >= 2 and n.words[1] in _SYN:
            verbs_after[n.words[0]] = verbs_after.get(n.words[0], 0) + 1
    for n in out:
        w = n.words[0]
        if len(n.words) >= 2 and firsts.get(w, 0) >= 3 and verbs_after.get(w, 0) >= 2:
            n.prefix = w
            if n.category == "Action":
                n.verb = n.words[1]
        elif len(n.words) >= 2 and w not in _SYN and (firsts.get(w, 0) >= 3 or (
                n.category == "Action" and n.words[1] in _SYN and firsts.get(w, 0) >= 2) or (
                n.category == "Action" and n.words[1] in _SYN and w in _DEVICE_NOUNS)):
            n.prefix = w
            if n.category == "Action":
                n.verb = n.words[1]
    return out


# --- mentions -------------------------------------------------------------------------------------------

@dataclass
class Mention:
    node: NodeWords
    start: int  # token indices in the sentence
    end: int
    score: float
    negated: bool = False
    values: list = field(default_factory=list)  # token indices
    nouns_only: bool = False  # found by nouns without the verb ("bore a hole" → DrillHole)
    count: str | None = None  # "takes 10 exposures": the step is done that many times
    weak: bool = False  # one word only, a robot verb standing for the ID's verb ("take" for Grab)
    flags: dict = field(default_factory=dict)  # bool ports the words switch ("with the brushes on" → brushes=true)
    syn: bool = False  # its verb is a robot verb standing for the ID's ("inspect the racks" for ReadRackLabel)
    same: set = field(default_factory=set)  # "at the same speed": ports whose value is the one the step had before


_BOUNDARY = {",", ";", ":", "->", "=>"}
_CONNECTORS = {"then", "and", "first", "firstly", "next", "finally", "lastly", "afterwards", "after", "that", "also",
               "so", "now", "last", "second", "third"}
#: words that negate a check ("if the panel isnt clean": written without the apostrophe too)
_NEGATIONS = {"not", "no", "never", "isn't", "aren't", "isnt", "arent", "doesn't", "doesnt", "don't", "dont", "hasn't",
              "hasnt", "haven't", "havent", "wasn't", "wasnt", "didn't", "didnt", "cannot", "can't", "cant"}
#: words before an action that say it is not done
_NOT_DONE = {"dont", "don't", "not", "never", "without", "skip", "skips", "skipping", "no", "doesnt", "doesn't", "nor"}
#: nouns for the robot itself: the words before them name it ("the room service bot"), no step
_ROBOT_NOUNS = {"bot", "robot", "drone", "rover", "crawler", "machine", "vehicle", "quad", "arm", "uav", "agv", "amr"}
#: words that ask for a check: a condition after them is one
_ASKS = {"if", "check", "checks", "checking", "until", "while", "unless", "whether", "confirm", "confirms", "verify",
         "verifies", "ensure", "ensures", "wait", "waits", "make", "when", "once"}
_BOUND_WORDS = {"then", "until", "otherwise", "else", "before", "after", "if", "unless", "when", "while"}


def _match(node: NodeWords, toks: list[Tok], i: int, used: set[int], unique: set[str] | None = None,
           heads: set[int] | None = None, nouns: frozenset = frozenset()) -> Mention | None:
    """The mention of ``node`` whose first word is token i, or None. ``unique``: the words of this node that no
    other palette node has (a noun alone may mention it: "bore a hole" → DrillHole)."""
    t = toks[i]
    if i in used:
        return None
    if t.kind == "quoted" and t.text == node.name:
        return Mention(node, i, i, 3.0)  # the ID itself, quoted: "... with "DriveToBed""
    if t.kind == "word" and t.text == node.name and re.search(r"[a-z][A-Z]|_", t.text):
        return Mention(node, i, i, 3.0)  # the ID written bare: "2. scanBarcode and keep the sample id"
    if t.kind != "word":
        return None
    if 2 <= len(t.text) <= 4 and t.text.isupper() and t.text.isalpha():
        ws = [w for w in name_words(node.name) if not (node.prefix and stem(w) == node.prefix)]
        if len(ws) == len(t.text) and "".join(w[0] for w in ws).upper() == t.text:
            return Mention(node, i, i, 2.0)  # "RTL, then land": the initials of uav_return_to_launch
    vk = node.words.index(node.verb) if node.verb in node.words else 0  # where the verb is (after a namespace)
    first = next((k for k, w in enumerate(node.words) if same_word(t.stem, w)
                  and not (k == vk and node.verb is not None and agent_noun(t.stem, w))), None)
    if first is None and i + 1 < len(toks) and toks[i + 1].kind == "word":
        # "take off" for UavTakeoff, "pick up" for PickupBox: two words written as one in the ID
        joint = stem(t.text + toks[i + 1].text)
        first = next((k for k, w in enumerate(node.words) if w == joint and len(w) >= 5), None)
    if first == vk and node.verb is not None and t.stem != node.verb and i > 0 \
            and toks[i - 1].text.lower() in ("the", "a", "an", "its", "this"):
        return None  # "the crawler withdraws": a noun made of the verb names the robot
    if first is not None and node.words[first] == node.verb and t.text.lower().endswith("ed") and i > 0 \
            and toks[i - 1].text.lower() in ("the", "a", "an", "its", "this", "that", "each"):
        return None  # "the scanned plate ID is used ...": a participle names a thing, no step
    nxt = " ".join(x.text.lower() for x in toks[i + 1:i + 3])
    if t.kind == "word" and t.stem in _SYN.get("go", ()) | {"carry", "keep"} and (
            nxt.startswith("on") or nxt in ("straight on", "right on") or nxt.startswith("ahead")
            or nxt.split(" ")[0] in ("wrong", "well", "badly", "smoothly", "fine", "awry", "missing")):
        return None  # "moves on to the next printer", "go on": the job goes on, the robot makes no move
    if t.kind == "word" and t.stem in _SYN.get("go", ()) and i > 0 and toks[i - 1].text.lower() in ("let", "lets", "letting"):
        return None  # "lets go of the trolleys": a release, no move
    # "the next stop", "to the first drop": a determiner makes the verb a noun ("last hand the cup out": an adverb)
    det = i > 0 and not (i > 1 and toks[i - 1].text.lower() in ("a", "an") and stem(toks[i - 2].text) in _LIGHT_VERBS) and (
        toks[i - 1].text.lower() in ("the", "a", "an", "this", "that", "each", "every", "another") or (
        toks[i - 1].text.lower() in ("next", "last", "first") and i > 1 and toks[i - 2].kind == "word"
        and toks[i - 2].text.lower() not in _CONNECTORS))
    # "bring the arm home": a robot verb's word right after a noun of the palette ends that phrase, it is no verb
    after_noun = i > 0 and toks[i - 1].kind == "word" and toks[i - 1].stem in nouns and (
        i + 1 >= len(toks) or toks[i + 1].kind == "punct" or toks[i + 1].text.lower() in ("and", "then", "or"))
    if first is not None and node.words[first] == node.verb and t.stem == node.verb and node.verb in _SYN and i > 0 \
            and len(node.words) >= 2 \
            and toks[i - 1].text.lower() in ("the", "this", "that") and i + 1 < len(toks) \
            and toks[i + 1].text.lower() in ("itself", "is", "was", "step", "fails", "failed", "can", "may", "might", "sometimes", "often"):
        return None  # "the pick itself is flaky": the step named as a noun, no step again
    back = t.text.lower() == "back" and heads is not None and i in heads and i + 1 < len(toks) \
        and toks[i + 1].text.lower() == "to" and node.verb is not None and "return" in _synonyms(node.verb)
    if first is None and node.verb is not None and (t.stem in _synonyms(node.verb) or back) and t.stem not in _PARTICLES \
            and not det and not after_noun:  # "- back to base at the end": a step of its own that returns
        if i + 1 < len(toks) and toks[i + 1].kind in ("quoted", "number", "tuple") and not _takes(node, toks[i + 1]):
            return None  # "drives to dock "D4"": a noun naming the value after it, which this node cannot take
        if i + 2 < len(toks) and toks[i + 1].text.lower() in ("to", "towards", "toward") and toks[i + 2].kind == "tuple" \
                and not _takes(node, toks[i + 2]):
            return None  # "go to (1, 2)": the move to a point is the node that takes points
        if t.text.lower().endswith("ing") and i > 0 and toks[i - 1].text.lower() in ("of", "with", "for", "some", "no"):
            return None  # "0.5 liters of cleaning solution": a gerund naming a thing
        if t.text.lower().endswith("ings"):
            return None  # "sends its findings": a thing, no step
        first = vk  # a robot verb standing for the ID's verb (not a noun: "do the following")
    if first is None:
        return None
    got = {first: i}
    j = i + 1
    span = 2 * len(node.words) + 3
    while j < len(toks) and j - i <= span:
        tj = toks[j]
        if tj.kind == "punct" and tj.text in _BOUNDARY | {".", "!", "?"}:
            break
        if tj.kind == "quoted" and tj.text != node.name and re.fullmatch(r"[A-Za-z]\w*(?:[A-Z_]\w*)+", tj.text) \
                and re.search(r"[a-z][A-Z]|_", tj.text):
            break  # "... close call "ReportJam" with that locker": another step's ID ends this one's words
        if tj.kind == "word" and tj.text.lower() in _BOUND_WORDS:
            break
        if tj.kind == "word" and j not in used:
            for k, w in enumerate(node.words):
                if k not in got and ((same_word(tj.stem, w) and not (k == vk and node.verb is not None and agent_noun(tj.stem, w)))
                                     or (k == vk and node.verb is not None and tj.stem in _synonyms(node.verb)
                                         and tj.stem in _PARTICLES)):
                    got[k] = j  # "blade down" → LowerBlade: a verb's particle after its noun
                    break
        j += 1
    n = len(got)
    missing = [node.words[k] for k in range(len(node.words)) if k not in got]
    full = n == len(node.words) or (n == len(node.words) - 1 and n >= 1 and missing == [node.prefix]) or (
        node.category == "Condition" and n == len(node.words) - 1 and n >= 1
        and all(w in _STATE_WORDS for w in missing)) or (
        # "if theres a hole" → HoleDetected: the presence word left out, after words that ask about presence
        node.category == "Condition" and n == len(node.words) - 1 and n >= 1 and all(w in _PRESENCE for w in missing)
        and any(toks[k].text.lower() in _ASKS_PRESENCE for k in range(max(0, i - 4), i)))
    verb_ok = node.verb is not None and vk in got
    pointed = i > 0 and toks[i - 1].text.lower() in ("that", "this", "these", "those", "same", "each", "every") and not (
        # "swim along that segment of the net" → InspectNetSegment: a pass over the thing is its step
        n >= 2 and i > 1 and toks[i - 2].text.lower() in ("along", "over", "across", "through", "around", "past"))
    nouns_ok = node.verb is not None and not verb_ok and not pointed and (
        (n >= 2 and n >= len(node.words) - 1)
        or (n == 1 and len(node.words) <= 2 and unique is not None and node.words[first] in unique
            and (len(toks[i].stem) >= 4 or len(toks[i].text) >= 5 or (heads is not None and i in heads))))
    # "check if she confirmed": a condition by its one word no other node has, right after a word asking a check
    asked = node.category == "Condition" and n == 1 and unique is not None and node.words[first] in unique and (
        (len(toks[i].stem) >= 5 and any(toks[k].text.lower() in _ASKS for k in range(max(0, i - 3), i)))
        or (len(toks[i].stem) >= 4 and any(toks[k].text.lower() in _ASKS for k in range(max(0, i - 2), i))))
    # a node the description lists by its ID is to be used: one word of its own is enough ("call the elevator"
    # for a listed PressElevatorButton, "the bin is full" for a listed ContainerFull)
    listed = node.listed and n >= 1 and unique is not None and all(
        node.words[k] in unique and len(toks[j].text) >= 4 for k, j in got.items()) and (
        node.category == "Action" or any(toks[k].text.lower() in _ASKS | {"is", "are"} for k in range(max(0, i - 3), i))) \
        and not (i + 1 < len(toks) and toks[i + 1].kind in ("quoted", "number", "tuple"))  # "to guest "Bo"": a label
    # "grab a shot": a light verb's object standing for the act is the act, however long the ID
    light_obj = verb_ok and got.get(vk) == i and i > 1 and toks[i - 1].text.lower() in ("a", "an") \
        and stem(toks[i - 2].text) in _LIGHT_VERBS
    if not full and not nouns_ok and not asked and not listed and not light_obj and not (
            verb_ok and (toks[i].stem == node.verb or len(node.words) <= 2 or n >= 2)):
        return None
    if node.category == "Condition" and not full and not asked and not listed:
        return None
    end = max(got.values())
    leads = verb_ok and got[vk] == i
    score = n / len(node.words) + (0.1 * n) + ((0.5 if toks[i].stem == node.verb else 0.25) if leads else
                                              (-0.3 if verb_ok else 0))
    # "patch still doesnt hold log the hole": words spread over others' are a weaker mention than words together
    score -= 0.02 * max(0, end - i + 1 - n)
    neg = any(toks[k].kind == "word" and toks[k].text.lower() in _NEGATIONS
              for k in range(max(0, i - 1), end + 1))
    return Mention(node, i, end, score, neg and node.category == "Condition", nouns_only=not full and nouns_ok,
                   weak=n == 1 and verb_ok and toks[got[vk]].stem != node.verb,
                   syn=verb_ok and toks[got[vk]].stem != node.verb)


def mentions(toks: list[Tok], nodes: list[NodeWords]) -> list[Mention]:
    """The palette nodes the sentence mentions, in order; each word stands for one node at most (the best
    match first: an ID's every word before a verb alone)."""
    own = {n.name: {w for w in n.words if not any(w in o.words for o in nodes if o is not n)} for n in nodes}
    heads = {sg[0] for sg in _segments(toks) if sg}  # a step's first word is its verb ("dry for 45 seconds")
    nouns = frozenset(w for n in nodes for w in n.words if w != n.verb and w not in _SYN)  # the palette's nouns
    found = [m for i in range(len(toks)) for n in nodes if (m := _match(n, toks, i, set(), own[n.name], heads, nouns))]
    for m in found:  # "until it has reached the ground floor": after "until"/"if", a check before a move
        if m.node.category == "Condition" and any(toks[j].text.lower() in ("until", "if", "unless", "while", "whether", "when")
                                                 for j in range(max(0, m.start - 6), m.start)):
            m.score += 1.0
    def fits_next(m: Mention) -> bool:  # "placing it into PM2": the node that takes the value after its words
        for j in range(m.end + 1, min(len(toks), m.end + 5)):
            if toks[j].kind == "punct" and toks[j].text in _BOUNDARY | {".", "!", "?"}:
                return False
            if toks[j].kind in ("quoted", "number", "tuple"):
                return _takes(m.node, toks[j])
        return False
    found.sort(key=lambda m: (-m.score, not fits_next(m), m.start))
    used: set[int] = set()
    out = []
    for m in found:
        words = {m.start, m.end}
        if words & used:
            continue
        # re-match around the words taken: a node whose words another node took is no mention
        mm = _match(m.node, toks, m.start, used, own[m.node.name], heads, nouns)
        if mm is None:
            continue
        out.append(mm)
        used.update(range(mm.start, mm.end + 1))
    out += _port_nouns(toks, nodes, used, out)
    out += _valued_nouns(toks, nodes, out, own)
    out.sort(key=lambda m: m.start)
    # "take 4 photos": a robot verb standing for a node by itself is a light verb when another node's mention
    # follows it closely (its object)
    # follows it closely (its object: "checks that the wall thickness is above ...")
    out = [m for k, m in enumerate(out) if not (
        m.weak and k + 1 < len(out) and out[k + 1].start - m.end <= 3 and out[k + 1].node is not m.node
        and not any(toks[j].text.lower() in ("and", "then", ",", ";") for j in range(m.end + 1, out[k + 1].start)))]
    # "it checks that the wall thickness is above 6.2 mm": a verb alone before "that"/"whether" asks for the check
    # the next mention is (not the palette's other node with that verb: check_battery)
    out = [m for k, m in enumerate(out) if not (
        m.start == m.end and toks[m.start].kind == "word" and m.node.category == "Action" and len(m.node.words) >= 2
        and m.end + 1 < len(toks) and toks[m.end + 1].text.lower() in ("that", "whether", "if")
        and k + 1 < len(out) and out[k + 1].node.category == "Condition" and out[k + 1].start - m.end <= 6)]
    # "drives to the bed with "DriveToBed"": the words and the quoted ID are one mention
    # "wet the leaves using "SprayTree"": the words before a quoted action's ID describe that step; a condition
    # they match (LeavesAreWet) is no check of its own unless a word asks for one
    def _described(k: int, m: Mention) -> bool:
        if m.node.category != "Condition" or toks[m.start].kind == "quoted":
            return False
        q = next((x for x in out[k + 1:k + 2] if x.node.category == "Action" and toks[x.start].kind == "quoted"), None)
        if q is None or toks[q.start - 1].text.lower() not in ("with", "using", "via", "through", "by"):
            return False
        span = range(m.end + 1, q.start)
        if any(toks[j].kind == "punct" and toks[j].text in _BOUNDARY for j in span):
            return False
        b = m.start
        while b > 0 and not (toks[b - 1].kind == "punct" and toks[b - 1].text in _BOUNDARY | {".", "!", "?"}):
            b -= 1
        return not any(toks[j].text.lower() in _ASKS for j in range(b, m.start))
    out = [m for k, m in enumerate(out) if not _described(k, m)]
    # "until "CargoDoorOpen" is true for stand "B12"": a noun before a value that is a port's name of another node
    # mentioned here labels that value; "the book return bot": the words before the robot's noun name the robot
    def _label(m: Mention) -> bool:
        if not m.nouns_only or m.start != m.end or m.end + 1 >= len(toks) or \
                toks[m.end + 1].kind not in ("quoted", "number", "tuple"):
            return False
        return any(o is not m and o.node is not m.node and any(stem(p.name.lower()) == toks[m.start].stem for p in o.node.ports)
                   for o in out)
    def _robot(m: Mention) -> bool:
        after = toks[m.end + 1:m.end + 3]
        return toks[m.start].kind == "word" and any(
            t.text.lower() in _ROBOT_NOUNS and all(x.kind == "word" for x in after[:k + 1]) for k, t in enumerate(after))

    # "picks up the order at the kitchen": a noun alone after a place's preposition is the place, not a step
    # "flags a discrepancy for the rack": a noun naming a port's thing after "for the" is that thing, not a step
    port_words = {stem(w) for n in nodes for p in n.ports for w in name_words(p.name)}

    def _place(m: Mention) -> bool:
        if m.nouns_only and m.start == m.end and any(
                toks[j].text.lower() in ("after", "before", "during", "once") and all(
                    toks[x].text.lower() in _ORDINALS for x in range(j + 1, m.start))
                for j in range(max(0, m.start - 3), m.start)):
            return True  # "after the third coat it checks ...": a time, no step
        if not (m.nouns_only and m.start == m.end and m.start >= 2
                and toks[m.start - 1].text.lower() in ("the", "a", "an", "that", "this", "each", "next")):
            return False
        prep = toks[m.start - 2].text.lower()
        if toks[m.start - 1].text.lower() == "next" and prep == "the":
            return True  # "it continues with the next panel": the job goes on, no step
        return prep in ("at", "from", "near", "inside", "outside", "beside", "into", "onto") or (
            prep in ("for", "of", "on", "in", "about", "per") and toks[m.start].stem in port_words)
    # "don't cut anything", "skip the plowing": an action said not to be done is no step
    def _not_done(m: Mention) -> bool:
        if m.node.category != "Action" or toks[m.start].kind != "word":
            return False
        for j in range(m.start - 1, max(-1, m.start - 3), -1):
            if toks[j].kind == "punct":
                return False  # "if it is not, records ...": the negation is the clause's before
            if toks[j].text.lower() in _NOT_DONE:
                if j < m.start - 1 and toks[j + 1].kind == "word" and toks[j + 1].text.lower() not in (
                        "the", "a", "an", "to", "ever", "even", "any", "just", "yet", "be", "it", "them"):
                    return False  # "if the patch still doesnt hold, log the hole": the negation is another verb's
                # "if not, place a cup there", "if its not wait 10 s": the if-clause's negation, the step is done
                return not (toks[j].text.lower() in ("not", "no") and any(
                    toks[x].text.lower() in ("if", "when", "otherwise", "else") for x in range(max(0, j - 3), j)))
        return False
    # ""CrawlTo" the seam start at (12.5, -3.2)", "records the gallery with "LogStatus"": a noun alone next to a
    # quoted ID, with no boundary between, is that step's object
    def _object(k: int, m: Mention) -> bool:
        if not m.nouns_only or m.start != m.end:
            return False
        for q in out[max(0, k - 1):k] + out[k + 1:k + 2]:
            if q.node is m.node or toks[q.start].kind != "quoted" or q.node.category != "Action":
                continue
            lo, hi = (q.end, m.start) if q.start < m.start else (m.end, q.start)
            if hi - lo <= 6 and not any(toks[j].kind == "punct" and toks[j].text in _BOUNDARY | {".", "!", "?"}
                                        or toks[j].text.lower() in ("then", "and") for j in range(lo + 1, hi)):
                return True
        return False
    # "send a fault report saying "panel cleaning failed"": a say-verb's gerund before a quoted text, after a step
    # that takes text, gives that step its text (no step of its own)
    def _quoting(k: int, m: Mention) -> bool:
        if not m.syn or m.start != m.end or not toks[m.start].text.lower().endswith("ing") or \
                m.end + 1 >= len(toks) or toks[m.end + 1].kind != "quoted" or k == 0:
            return False
        prev = out[k - 1]
        return prev.node is not m.node and m.start - prev.end <= 8 and any(
            _port_kind(p) == "string" for p in prev.node.ports) and not any(
            toks[j].kind == "punct" and toks[j].text in _BOUNDARY | {".", "!", "?"} for j in range(prev.end + 1, m.start))
    # "close and check again": with a condition named in the sentence, "check" asks for it, no scanning step
    has_cond = any(o.node.category == "Condition" for o in out)
    def _asks(m: Mention) -> bool:
        return has_cond and m.syn and m.weak and m.node.category == "Action" and toks[m.start].stem in _CHECK_VERBS
    out = [m for k, m in enumerate(out) if not _label(m) and not _robot(m) and not _place(m) and not _not_done(m)
           and not _object(k, m) and not _quoting(k, m) and not _asks(m)]
    merged: list[Mention] = []
    for m in out:
        prev = merged[-1] if merged else None
        if prev is not None and prev.node is m.node and m.nouns_only:
            continue  # ""scanBarcode" (it outputs the barcode, ...)": the same step again
        if prev is not None and prev.node is m.node and m.start - prev.end <= 2 and not any(
                toks[k].kind == "punct" or toks[k].text.lower() in ("and", "then", "or") for k in range(prev.end + 1, m.start + 1)):
            merged[-1] = Mention(m.node, prev.start, m.end, max(prev.score, m.score), prev.negated or m.negated)
            continue  # "send a fault report": one step, its words split by another's
        if prev is not None and prev.node is m.node and not any(
                toks[k].kind == "punct" and toks[k].text in (",", ";", ":") for k in range(prev.end, m.start)) \
                and ((toks[m.start].kind == "quoted") != (toks[prev.start].kind == "quoted")) and m.start - prev.end <= 12:
            merged[-1] = Mention(m.node, prev.start, m.end, max(prev.score, m.score), prev.negated or m.negated)
            merged[-1].nouns_only = False
            continue
        merged.append(m)
    return merged


def _valued_nouns(toks: list[Tok], nodes: list[NodeWords], found: list[Mention], own: dict) -> list[Mention]:
    """ "It first preheats the oven to 230 °C": a step that names no node and comes before any, with a value, is
    the one action that takes the value and has a word of the step (a word another node shares will do)."""
    out = []
    first = min((m.start for m in found), default=len(toks))
    for sg in _segments(toks):
        if sg[-1] >= first or any(m.start in sg for m in found):
            continue
        vals = [i for i in sg if toks[i].kind in ("quoted", "number", "tuple")]
        words = [i for i in sg if toks[i].kind == "word" and len(toks[i].stem) >= 4 and toks[i].text.lower() not in _STOP]
        if not vals or not words:
            continue
        hits = {n.name: (n, i) for n in nodes if n.category == "Action" and all(_takes(n, toks[v]) for v in vals)
                for i in words if any(same_word(toks[i].stem, w) for w in n.words)}
        if len(hits) == 1:
            n, i = next(iter(hits.values()))
            out.append(Mention(n, i, i, 0.4, nouns_only=True))
    return out


def _port_nouns(toks: list[Tok], nodes: list[NodeWords], used: set[int], found: list[Mention]) -> list[Mention]:
    """ "glide through marks "A", "B" and "C"": a port's name before a list of values it takes mentions the one action
    with that port, where no mention of that action stands just before (its verb took it: "roll to mark "A"")."""
    owners: dict[str, list[NodeWords]] = {}
    for n in nodes:
        if n.category != "Action":
            continue
        for p in n.ports:
            ws = name_words(p.name)
            if len(ws) == 1 and len(ws[0]) >= 3:
                owners.setdefault(stem(ws[0]), []).append(n)
    out = []
    for i, t in enumerate(toks):
        hit = owners.get(t.stem) if t.kind == "word" and i not in used else None
        if not hit or len(hit) != 1 or i + 3 >= len(toks) or toks[i + 1].kind not in ("quoted", "number", "tuple") \
                or toks[i + 2].text.lower() not in (",", "and", "or") or toks[i + 3].kind != toks[i + 1].kind and \
                not (i + 4 < len(toks) and toks[i + 4].kind == toks[i + 1].kind):
            continue  # a list of two values at least: one value goes to its port by the orphans' rule
        node = hit[0]
        if not _takes(node, toks[i + 1]) or any(m.node is node and i - 6 <= m.end < i for m in found + out):
            continue
        out.append(Mention(node, i, i, 0.5, nouns_only=True))
    # "put 3 turns around it": a number before a port's name mentions the one action with that port
    for i, t in enumerate(toks[:-1]):
        nxt = toks[i + 1]
        hit = owners.get(nxt.stem) if t.kind == "number" and nxt.kind == "word" and i + 1 not in used else None
        if not hit or len(hit) != 1 or any(m.node is hit[0] or m.start <= i + 1 <= m.end for m in found + out):
            continue
        if any(p.name in {q.name for q in hit[0].ports} for m in found if abs(m.start - i) <= 4 for p in m.node.ports):
            continue  # a step mentioned next to it has that port itself
        out.append(Mention(hit[0], i + 1, i + 1, 0.5, nouns_only=True))
    return out


# --- values to ports --------------------------------------------------------------------------------------

_NUMERIC = ("int", "unsigned", "double", "float", "long", "short", "size_t", "uint", "int64", "int32")


def _port_kind(p) -> str:
    t = (p.type or "").lower()
    if "bool" in t:
        return "bool"
    if any(x in t for x in ("double", "float")):
        return "real"
    if any(x in t for x in _NUMERIC):
        return "int"
    return "string"


def _is_int(v: str) -> bool:
    return re.fullmatch(r"-?\d+", v) is not None


#: the third value of a point, after a coordinate pair (grammar.COORDINATE_GROUPS): height or heading
_THIRD = ("z", "alt", "altitude", "theta", "yaw", "heading")


def _coord_ports(node: NodeWords, n: int) -> list:
    """The ports a point of n values fills: a coordinate pair (and a third coordinate), else n numeric ports."""
    names = {p.name.lower(): p for p in node.ports}
    for pair in COORDINATE_GROUPS:
        if all(x in names for x in pair):
            third = [names[x] for x in _THIRD if x in names][:1]
            ports = [names[x] for x in pair] + third
            if len(ports) >= n:
                return ports[:n]
    nums = [p for p in node.ports if _port_kind(p) in ("real", "int")]
    return nums[:n] if len(nums) >= n else []


def _context(toks: list[Tok], i: int) -> set[str]:
    """The words that say what value token i is: the two words before it and the one after (a unit)."""
    out = set()
    for k in (i - 2, i - 1, i + 1):
        if 0 <= k < len(toks) and toks[k].kind == "word":
            out.add(toks[k].stem)
            out.add(toks[k].text.lower())
            if k < i:
                out.add("<" + toks[k].text.lower())  # a word before the value ("saying "X""), not its unit
    return out


#: a port for free text, and the words that give it its value ("saying "X"", "with the note "Y"")
_TEXT_PORTS = {"message", "msg", "text", "note", "reason", "comment", "description", "info", "details", "remark"}
_TEXT_WORDS = {"saying", "says", "say", "said", "text", "message", "note", "reason", "reading", "reads", "comment",
               "words", "remark"}
_TEXT_BEFORE = {"<" + w for w in _TEXT_WORDS}


def _affinity(p, ctx: set[str]) -> float:
    ws = {stem(w) for w in name_words(p.name)} | {w for w in name_words(p.name)}
    if ws & _TEXT_PORTS and ctx & _TEXT_BEFORE:
        return 1.0
    if ws & {"tol", "tolerance", "tolerances"} and ctx & {"<within", "<tolerance", "<+/-", "<plus"}:
        return 1.0  # "within 3 g of target": the tolerance
    return 1.0 if ws & ctx else 0.0


def _same_kind(p, tok: Tok) -> float:
    """1 where the port's type is the value's own (a number for a numeric port, a name for a string port)."""
    k = _port_kind(p)
    return 1.0 if (tok.kind == "number") == (k in ("int", "real")) else 0.0


def _fits(p, tok: Tok) -> bool:
    k = _port_kind(p)
    if tok.kind == "number":  # a number written as a word ("three wards") is a count, never a name
        return (k == "string" and not tok.stem) or k == "real" or (k == "int" and _is_int(tok.text))
    if tok.kind == "quoted":
        return k == "string" or (k == "bool" and tok.text.lower() in ("true", "false"))
    return False


def assign(node: NodeWords, toks: list[Tok], idx: list[int]) -> list[dict]:
    """The attribute sets of the leaves a mention stands for: one set, or one per value of a list."""
    tuples = [i for i in idx if toks[i].kind == "tuple"]
    scalars = [i for i in idx if toks[i].kind in ("number", "quoted")]
    if tuples:
        ports = _coord_ports(node, len(toks[tuples[0]].parts))
        if ports:
            base = _scalars(node, toks, scalars, exclude={p.name for p in ports})
            out = []
            for i in tuples:
                parts = toks[i].parts
                if len(parts) != len(ports):
                    continue
                out.append({**base, **{p.name: v for p, v in zip(ports, parts)}})
            return out or [base]
    # a list: several values that all fit one port best, and no other port wants them
    per_port: dict[str, list[int]] = {}
    run = _number_list(toks, scalars)  # "sweeps lanes 1, 2 and 3": the run's port is its first value's
    head = _best_port(node, toks, run[0]) if run else None
    for i in scalars:
        best = head if (head is not None and i in run) else _best_port(node, toks, i, exclude=head)
        if best is not None:
            per_port.setdefault(best.name, []).append(i)
    lists = {k: v for k, v in per_port.items() if len(v) >= 2}
    if len(lists) == 1 and all(toks[i].kind == toks[next(iter(lists.values()))[0]].kind for i in next(iter(lists.values()))) \
            and (sum(1 for p in node.ports if _fits(p, toks[next(iter(lists.values()))[0]])
                     and _same_kind(p, toks[next(iter(lists.values()))[0]])) <= 1
                 or (run and set(next(iter(lists.values()))) <= set(run))):
        (pname, items), = lists.items()
        rest = [i for i in scalars if i not in items]
        base = _scalars(node, toks, rest, exclude={pname})
        return [{**base, pname: toks[i].text} for i in items]
    return [_scalars(node, toks, scalars)]


def _counts(p, toks: list[Tok], i: int) -> float:
    """1 where value i counts things ("4 bolts") and the port is a count ("count", "number", ...)."""
    return 1.0 if _port_kind(p) == "int" and set(name_words(p.name)) & _COUNT_PORTS and _is_count(toks, i) else 0.0


def _measured(toks: list[Tok], i: int) -> bool:
    """ "30 s", "2.8 Nm": a number with a unit after it is a quantity, never a name."""
    return toks[i].kind == "number" and i + 1 < len(toks) and toks[i + 1].kind == "word" and (
        toks[i + 1].text.lower() in _UNITS or toks[i + 1].text.lower() in ("sec", "nm", "kpa", "pa", "c", "f", "mps", "ul", "n", "lm", "ppm"))


def _best_port(node: NodeWords, toks: list[Tok], i: int, exclude=None):
    ctx = _context(toks, i)
    best, bs = None, -1.0
    for p in node.ports:
        if not _fits(p, toks[i]) or p is exclude or (_port_kind(p) == "string" and _measured(toks, i)):
            continue
        s = _affinity(p, ctx) * 2 + _counts(p, toks, i) * 2
        k = _port_kind(p)
        if toks[i].kind == "number" and k in ("int", "real"):
            s += 1
        if toks[i].kind == "quoted" and k == "string":
            s += 1
        if s > bs:
            best, bs = p, s
    return best


def _scalars(node: NodeWords, toks: list[Tok], idx: list[int], exclude: set[str] = frozenset()) -> dict:
    """Values to ports, the best fits first (a port's name among the words around the value, then its type)."""
    pairs = []
    for i in idx:
        ctx = _context(toks, i)
        for order, p in enumerate(node.ports):
            if p.name in exclude or not _fits(p, toks[i]) or (_port_kind(p) == "string" and _measured(toks, i)):
                continue
            k = _port_kind(p)
            s = _affinity(p, ctx) * 2 + _counts(p, toks, i) * 2 + (1 if (toks[i].kind == "number") == (k in ("int", "real")) else 0)
            pairs.append((-s, idx.index(i), order, p, i))
    pairs.sort(key=lambda t: t[:3])
    out: dict[str, str] = {}
    taken: set[int] = set()
    for _s, _o, _po, p, i in pairs:
        if p.name in out or i in taken:
            continue
        out[p.name] = toks[i].text
        taken.add(i)
    return out


# --- the tree ------------------------------------------------------------------------------------------------

@dataclass
class Node:
    tag: str
    attrs: dict = field(default_factory=dict)
    children: list = field(default_factory=list)
    stop: bool = False  # a Sequence of one stop of a list (its move, then its steps): a later "at each" adds to it
    per_stop: bool = False  # a step "at each stop" of the list in its sentence
    again: bool = False  # written as done again ("lower again"): a step of its own, though bare


def seq(items: list[Node], tag: str = "Sequence") -> Node:
    flat = []
    for it in items:
        flat.extend(it.children if (it.tag == tag == "Sequence" and not it.attrs) else [it])
    return flat[0] if len(flat) == 1 and tag == "Sequence" else Node(tag, {}, flat)


def render(n: Node, depth: int = 2) -> list[str]:
    pad = "  " * depth
    a = "".join(f" {k}={quoteattr(str(v))}" for k, v in n.attrs.items())
    if not n.children:
        return [f"{pad}<{n.tag}{a}/>"]
    return [f"{pad}<{n.tag}{a}>"] + [ln for c in n.children for ln in render(c, depth + 1)] + [f"{pad}</{n.tag}>"]


def to_xml(n: Node) -> str:
    return "\n".join(['<root BTCPP_format="4" main_tree_to_execute="MainTree">', '  <BehaviorTree ID="MainTree">']
                     + render(n) + ["  </BehaviorTree>", "</root>"])


# --- cues ------------------------------------------------------------------------------------------------------

_N = G.COUNT
_RETRY = re.compile(r"\b(?:up to|at most|a maximum of|maximum|max\.?|no more than)\s+" + _N +
                    r"\s+(?:attempts?|times|tries|retries)\b|\b" + _N + r"\s+(?:attempts|tries)\b|\bretry(?:ing)?\b[^.;,]{0,30}?\b"
                    + _N + r"\s+times\b", re.I)
#: what may follow a count and refer back to the step: "up to 3 attempts per grab"
_CUE_TAIL = re.compile(r"\s*(?:per|each|for each|for every|every|a)\s+[A-Za-z]+", re.I)
_REPEAT = re.compile(r"\b" + _N + r"\s+(?:(?:full|complete|whole|separate|consecutive|more)\s+)?(?:times|rounds|laps|cycles|runs)\b"
                     r"|\btwice\b|\bthrice\b", re.I)
_FAILURE = re.compile(r"^(?:and\s+|but\s+)?(?:in case of (?:a |any )?(?:failure|error|problem)|if anything (?:else )?fails"
                      r"|on (?:any )?(?:failure|error)|if (?:that|this|it) (?:still )?fails|if (?:all|every) (?:attempts?|tries) fail"
                      r"|should (?:anything|it|that|this) fail|if (?:anything|something) goes wrong|if any step fails"
                      r"|upon failure|if it does not work|should (?:the |a |an |any )?[a-z][\w -]{0,40}? fail"
                      r"|if (?:the |a |an |any )?[a-z][\w -]{0,40}? (?:fails|goes wrong)|[a-z][\w -]{0,40}? fails$"
                      r"|if\b[^,]{0,50}?\bnot\b[^,]{0,25}?\bin time\b|if\b[^,]{0,40}?\bnever\s+[a-z]+"  # "if the chamber is not ready in time"
                      r"|if (?:nobody|no one|noone|nothing) (?:does|did|comes?|answers?|confirms?|responds?|shows? up)"
                      r"|if (?:the |a |an |any )?[a-z][\w -]{0,30}? (?:can'?t|cannot|could ?n[o']t|won'?t) be [a-z]+(?: [a-z]+){0,4}"
                      r"|if (?:it |they |she |he |that |the [a-z]+ )?still (?:is |are |has |have |does |do )?(?:not|never|isn'?t|hasn'?t|hasnt|isnt"
                      r"|won'?t|wont|doesn'?t|doesnt|can'?t|cant|didn'?t|didnt)"
                      r"\b(?:\s+(?!call\b|do\b|then\b)[a-z0-9]+){0,4})", re.I)  # "if she still hasn't confirmed after that, ..."
_IF = re.compile(r"^(?:and\s+|then\s+)?(?:if|when(?![^,.;]{0,25}\b(?:done|finished|complete|completed|over)\b)"
                 r"|whenever|in case)\b", re.I)  # "when done, ...": a time, no condition
_ELSE = re.compile(r"^(?:and\s+)?(?:otherwise|else|or else|if not|if it (?:is|does) not|when not"
                   r"|if (?:it|they|she|he) (?:isn'?t|isnt|aren'?t|arent|doesn'?t|doesnt|don'?t|dont)\b(?! \w+ (?:and|then)\b))\b", re.I)
_IF_SO = re.compile(r"^(?:and\s+|then\s+)?if\s+(?:so|yes|it does|it is|true|that holds|positive|it's|its|they|they're|theyre"
                    r"|they are|she|he|all|everything|that|this|these|those)\b", re.I)
_ELSE_IF = re.compile(r"^(?:and\s+)?(?:otherwise|else|or else)\s*,?\s*(?:if|when)\b", re.I)
_EACH = re.compile(r"^(?:then\s+)?(?:(?:at|for|in|on|after)\s+(?:each|every)|after\s+[a-z]+ing\s+(?:each|every)|per)\s+(?:one\b|of\s+(?:them|these|those|(?:the\s+)?([A-Za-z]+))"
                   r"|([A-Za-z]+))", re.I)
#: "..., dropping salt at each stop": the step is done at every stop of the list it follows
#: a sentence after an "at each" sentence that goes on about each stop: a choice, or words pointing at the stop
_CONTINUES = re.compile(r"^(?:then,?\s+|and\s+)?(?:if|when|otherwise|else|unless)\b|.*\b(?:that|this|the same|each) "
                        r"(?:room|stop|point|spot|place|bed|row|bay|station|location|position|tank|site|one)\b", re.I)
_ENDS_STOPS = re.compile(r"^(?:finally|at the end|after (?:all|that|the last)|when (?:all|done|finished)|lastly|in the end"
                         r"|in case|if anything|should|on (?:any )?(?:failure|error))\b", re.I)
_PER_STOP = re.compile(r"\b(?:at|after|for|on)\s+(?:each|every)\s+(?:one|of them|[A-Za-z]+)\b", re.I)
#: "Rooms "312", "314": at each one, ..." / "..., and at each one ...": the list and its steps are two sentences
_MID_EACH = re.compile(r"(?:\s*[,;:]\s*(?:and\s+)?|\s+and\s+)(?=(?:at|for|on)\s+(?:each|every)\b)|\s*;\s*(?=after\s+(?:each|every)\b)"
                       r"|\s*[,;]\s*(?:and\s+)?(?=then\s+for\s+(?:the\s+)?[A-Za-z]+\s+(?:\d|\"|[A-Z]{1,3}-?\d))", re.I)  # ", then for segments 1, 3 and 6 ..."

_FAILS = re.compile(r"\b(?:fails?|failed|cannot|can't|can not|could not|couldn't|unable|does not work|doesn't work"
                    r"|does not succeed|is not successful)\b", re.I)
_CONDITIONAL = re.compile(r"^(?:and\s+|then\s+)?(?:if|when|whenever|unless|until|in case|while)\b", re.I)
_UNTIL = re.compile(r"^(?:and\s+)?until\b", re.I)
_AGAIN = re.compile(r"\b(?:again|retry|re-?try|once more)\b", re.I)
#: "each lap, ...", "in every round ...": more steps of the loop the sentence before made
_LOOP_EACH = re.compile(r"^(?:then\s+)?(?:(?:at|in|on|during|for|after|with)\s+)?(?:the\s+)?(?:(?:start|beginning|end)\s+of\s+)?"
                        r"(?:each|every|a)\s+(?:single\s+)?(?:lap|round|cycle|pass|time|iteration|loop|run|repetition|go)\b", re.I)
#: steps done again: by their numbers ("repeat (1)-(2)", "redo steps 2 to 4"), or the sentence before ("do the
#: same at ...", "same for ...")
_REDO = re.compile(G.STEP_REF.pattern + r"|\b(?:do(?:es)?|doing|repeat(?:s)?|the)\s+(?:the\s+)?same(?:\s+(?:thing|steps?|deal|procedure|routine|drill|sequence|again))?"
                   r"(?:\s+(?:again|too|also))?\s+(?=at|for|in|on|with)|^(?:and\s+|then\s+)?same(?:\s+(?:thing|deal|procedure|routine|drill|again))?\s+(?=at|for|in|on|with)", re.I)
#: an if-clause about the check just made that says it did not hold
_NEG_CLAUSE = re.compile(r"\b(?:not|isn'?t|aren'?t|doesn'?t|don'?t|didn'?t|hasn'?t|no|never|fails?|failed|out of|outside"
                         r"|wrong|missing|too (?:low|high|much|little))\b", re.I)
#: a failure that ends only the stop it happens at: "... and moves on to the next pen", "carries on with the next tray"
_NEXT_ONE = re.compile(r"\b(?:the next|carr(?:y|ies) on|moves? on|goes on|go on|continues?(?: with)?|skips? to)\b", re.I)
#: a failure after which the job carries on with its next step: the recovery covers the failing step alone
_CARRY_ON = re.compile(r"\b(?:carr(?:y|ies|ying) on|continues?|goes on|go on) with\b", re.I)
#: after a choice, for both branches
_EITHER = re.compile(r"^(?:and\s+|then\s+)?(?:in both cases|in either case|either way|regardless|in any case|whatever happens)\b", re.I)
#: what ends the steps of a "for each X below:" block
_BLOCK_END = re.compile(r"^(?:after|once|when)\b.*\b(?:done|finished|complete|completed|over|all|both|last|each)\b"
                        r"|^(?:finally|lastly|at the end|in the end|after (?:all|the last|both)|when all)\b", re.I)
#: a cap on the loop before: "at most 5 pulls", "max 6 checks", "no more than 4 tries"
_CAP = re.compile(r"\b(?:at most|up to|no more than|a maximum of|max\.?|maximum)\s+" + G.COUNT + r"\s+[a-z]+", re.I)
_GIVE_UP = re.compile(r"\b(?:giv(?:e|es|ing) up|mov(?:e|es|ing) on|skip(?:s|ping)?|carr(?:y|ies|ying) on|go(?:es)? on)\b", re.I)
#: "keep doing the wait-and-check", "repeat that": the steps just written are the loop's body
_KEEP_REF = re.compile(r"\b(?:keep|keeps|repeat|repeats|redo|continue)\b.*\b(?:doing|this|that|these|those|the|it|them|both)\b", re.I)
_FOLLOWING = re.compile(r"\b(?:repeat(?:s|ing)?|do(?:es|ing)?|perform(?:s|ing)?|keep(?:s)? doing)\s+the following\b", re.I)
_PLACE_NOUNS = {stem(w) for w in ("station", "gate", "bay", "port", "zone", "dock", "bin", "slot", "area", "room", "site",
                                   "pad", "tray", "conveyor", "chamber", "reader", "stacker", "printer", "rack", "shelf",
                                   "aisle", "lane", "cell", "door", "locker", "bed", "row", "table", "counter", "point")}
#: a time limit: "give up after 5 minutes", "a hard limit of 20 minutes", "time out after 30 s"
_TIMEOUT = re.compile(r"\b(?:give up after|gives up after|giving up after|times? ?out (?:of|after)|time ?limit of|hard limit of"
                      r"|(?:is|are) allowed(?: at most)?|may take(?: at most)?|must finish within|must be done within"
                      r"|timeout of|no longer than|for no more than)\s+(\d+(?:\.\d+)?)\s*(ms|msec|milliseconds?|s|sec|secs|seconds?"
                      r"|min|mins|minutes?|h|hrs?|hours?)\b", re.I)
#: a cap on polls: "for at most 40 polls", "max 15 checks"
_POLL_CAP = re.compile(r"\b(?:at most|up to|no more than|a maximum of|max\.?|maximum)\s+(\d+)\s+(?:polls?|checks?|queries|looks|tries|attempts)\b", re.I)
#: a condition that must hold while the job runs
_GUARD = re.compile(r"\b(?:must|has to|have to|should|needs? to|is to|shall)\s+(?:always\s+)?(?:stay|remain|be kept|keep)\s+"
                    r"(?:under|below|above|over|within|less than|more than|at least|at most|greater than|lower than|higher than"
                    r"|at or above|at or below)\b"
                    r"|\b(?:keep an eye on|keep watching|keep checking|watch|monitor)\b[^.;]{0,40}?\b(?:the whole time|at all times"
                    r"|continuously|throughout|all the time|constantly)\b"
                    r"|\b(?:must|has to|should|needs? to|shall)\s+be\s+(?:monitored|watched|checked|supervised)\s+"
                    r"(?:the whole time|at all times|continuously|throughout|all the time|constantly|during)", re.I)
#: the clause after it that says what to do when it stops holding
_GUARD_BREAK_BODY = (r"(?:and\s+)?(?:if|when|should|once|the moment|as soon as|whenever)\s+"
                          r"(?:it|this|that|they|(?:the )?[a-z]+(?: [a-z]+)?)\s+(?:ever\s+)?"
                          r"(?:goes|go|drops?|falls?|gets?|rises?|exceeds?|is|becomes?|dips?|climbs?|fails?|stops?)\b"
                          r"(?:\s+(?:violated|breached|exceeded|not met|lost))?"
                          r"(?:\s+(?:over|under|above|below|beyond|out|that|it|the limit|too \w+|low|high|\d+(?:\.\d+)?\s*[%\w/]*))*\s*(?:,|->|:|then)?")
_GUARD_BREAK = re.compile(r"[,;.\-]?\s*" + _GUARD_BREAK_BODY, re.I)
_GUARD_BREAKS = re.compile(r"^" + _GUARD_BREAK_BODY, re.I)  # the same clause opening a sentence of its own
#: "abandon the remaining corners and go straight to step 3": the guarded part ends, the job goes on
_SKIP_TO = re.compile(r"\b(?:go|goes|skip|skips|jump|jumps|continue|continues|proceed|proceeds|move|moves)\s+(?:straight\s+|directly\s+|right\s+)?"
                      r"(?:on\s+)?(?:to|with)\s+(?:step|stage|part)\s+\d+", re.I)
#: a condition named for the bad state ("IsBatteryLow"): the guard needs it to fail
_BAD_STATE = {"low", "high", "over", "exceed", "exceeded", "exceeds", "too", "fault", "error", "alarm", "critical", "unsafe",
              "danger", "overheat", "overheated", "obstacle", "collision", "stuck", "jam", "jammed", "blocked", "lost"}
_TIME_UNITS = {"s", "sec", "secs", "second", "seconds", "ms", "msec", "min", "mins", "minute", "minutes", "h", "hours", "hrs"}
#: a duration written as a step of its own: "-> 90 s ->", "another 90 s", "wait 5 min"
_BARE_WAIT = re.compile(r"(?:(?:then|and|another|wait|waits|pause|hold|for|a|further)\s+)*(\d+(?:\.\d+)?)\s*"
                        r"(ms|msec|s|sec|secs|seconds?|min|mins|minutes?)", re.I)
#: a polling period: "every 60 seconds", "every 500 ms"
_EVERY = re.compile(r"\bevery\s+(\d+(?:\.\d+)?)\s*(ms|msec|milliseconds?|s|sec|secs|seconds?|min|mins|minutes?)\b", re.I)
#: the words between "after" and a noun that make it a time ("after the third coat")
_ORDINALS = {"the", "a", "an", "each", "every", "first", "second", "third", "fourth", "fifth", "last", "final", "next",
             "previous", "2nd", "3rd", "4th", "5th"}
#: words before a port's name that say which one without being its value ("the next rack", "the same side")
_NOT_VALUES = {"next", "last", "first", "same", "other", "whole", "entire", "new", "old", "current", "given", "previous",
               "following", "each", "every", "any", "that", "this", "its", "their", "our", "your", "my", "his", "her",
               "one", "only", "empty", "full", "correct", "wrong", "assigned", "target", "free", "specified", "named"}
#: a recovery that lets the failing steps go: "just skip it", "ignore it and carry on"
_SKIP = re.compile(r"\b(?:skip|skips|ignore|ignores|carr(?:y|ies) on|move on|moves on|keep going|keeps going|go on|goes on"
                   r"|continue|continues|never mind|no matter|doesn'?t matter|(?:is )?not an? (?:error|failure)"
                   r"|(?:don'?t|do not|dont) treat (?:it|this|that) as an? (?:error|failure))\b", re.I)
_ABORT = re.compile(r"\b(?:abort|fail|end|stop)s?\s+(?:the\s+)?(?:whole\s+|entire\s+)?(?:task|job|mission|run|tree)(?:\s+as\s+failed)?\b"
                    r"|\bas failed\b|\b(?:task|job|mission|run|tree|sequence|procedure|routine|operation|program)\s+is\s+"
                    r"(?:aborted|failed|cancell?ed|stopped)\b"  # "the whole sequence is aborted"
                    r"|\b(?:don'?t|do not|dont)\s+(?:go|continue|proceed)\s+(?:any\s+)?further\b|\bgo no further\b"
                    r"|\bstop there\b|\band stop\s*$", re.I)  # "announce it and dont go any further"
_RETRIED = re.compile(r"\b(?:retried|re-?tried|repeated|tried again|attempted again|redone)\b", re.I)
_WAIT = re.compile(r"\b(?:wait|waits|waiting|hold|holds|pause|pauses|stand by|stay|stays)\b", re.I)
_REDO_WORDS = re.compile(r"\b(?:redo|re-do|repeat|retry|re-?try|again|once more)\b", re.I)
#: nouns for one turn of a loop ("after each step it checks ...")
_LOOP_STEPS = {stem(w) for w in ("step", "pass", "stroke", "iteration", "cycle", "round", "lap", "time", "move", "advance")}
#: "for wells B1, B2, B3, B4: ...": the steps after the colon at each value of the list (two groups, like _EACH)
_FOR_LIST = re.compile(r"^(?:then\s+)?for\s+(?:the\s+|all\s+)?([A-Za-z]+)()", re.I)
_BEFORE_EACH = re.compile(r"^(?:and\s+)?before\s+(?:each|every|any)\s+([A-Za-z]+)", re.I)
_REF = re.compile(r"\b(?:this|these|that|those|the whole|everything|all of (?:it|this)|the (?:above|same))\b", re.I)
_CHECK_WHETHER = re.compile(r"\b(?:checks?|checking|verif(?:y|ies)|confirms?|makes? sure|ensures?|tests?|measures?)"
                            r"(?:\s+(?:once\s+)?every\s+\d+(?:\.\d+)?\s*[a-z]+)?\s+(?:whether|that|if)\b"
                            r"|\b(?:needs?|has|have|must|should|ought) to be (?:at least|at most|above|below|over|under|more than"
                            r"|less than|no more than|no less than|within)\b", re.I)  # "oil needs to be at least 175C"
_FIRST = re.compile(r"^(?:first(?:ly)?|start by|begin by|to begin|initially)\b", re.I)


@dataclass
class Seg:
    text: str
    toks: list  # token indices of the sentence
    mentions: list = field(default_factory=list)
    ellipsis: dict = field(default_factory=dict)  # node name -> (position, node, value tokens): written again, new values
    bases: dict = field(default_factory=dict)  # node name -> the mention it was written as first (its other values)


def _segments(toks: list[Tok]) -> list[list[int]]:
    segs, cur = [], []
    for i, t in enumerate(toks):
        boundary = (t.kind == "punct" and t.text in _BOUNDARY) or \
                   (t.kind == "word" and t.text.lower() in ("then", "until", "otherwise", "else") and cur
                    and not (t.text.lower() == "then" and toks[cur[-1]].text.lower() == "and"))
        if t.kind == "word" and t.text.lower() == "and" and i + 1 < len(toks) and toks[i + 1].text.lower() == "then" and cur:
            boundary = True
        if boundary and cur:
            segs.append(cur)
            cur = []
        if t.kind == "punct" and t.text in _BOUNDARY | {".", "!", "?"}:
            continue
        cur.append(i)
    if cur:
        segs.append(cur)
    # "Then, 4 times, ...": a segment of connecting words only says nothing
    return [sg for sg in segs if not all(toks[i].kind == "word" and toks[i].text.lower() in _CONNECTORS for i in sg)]


# --- the builder ---------------------------------------------------------------------------------------------

class _Draft:
    def __init__(self, palette):
        self.nodes = _node_words(palette)
        # the palette's IDs, and its ports' names ("gap_count" written bare names a port, it is no value)
        self.names = {n.name.lower() for n in self.nodes} | {p.name.lower() for n in self.nodes for p in n.ports} | {
            o.lower() for n in self.nodes for o in n.outputs}
        self.items: list[Node] = []  # the job so far
        self.first_done = 0  # items before this index are a "first" step a later "repeat" leaves out
        self.pending_values: list[tuple[list[Tok], list[int]]] = []
        self.orphans: list[tuple[list[Tok], int]] = []  # values of sentences that mention no node
        self.globals: list[tuple[list[Tok], int]] = []  # values said before the first step: the whole job's
        self.n_sent = 0
        self.job_repeat: tuple | None = None  # "patrol the museum for 3 full rounds" in the summary
        self.summary: set[str] | None = None  # the first sentence is a summary: the nodes the others name
        self.each_open = False  # the sentence before made one group of steps per stop
        self.used: set[str] = set()
        self.step: str | None = None  # the number of the procedure's step being read
        self.steps: dict[str, list[Node]] = {}  # its steps' trees by number ("repeat (1)-(2) for row 4")
        self.last_sent: list[Node] = []  # the trees the sentence before made ("do the same at ...")
        self.byname = {n.name: n for n in self.nodes}
        self.moves = {n.name for n in self.nodes if n.verb in _SYN.get("go", ())}  # the palette's moving actions
        #: the palette's waiting actions, and those that take a duration (the polls' and bare durations' wait)
        self.wait_names = {n.name for n in self.nodes if n.category == "Action" and (n.verb in _SYN.get("wait", ()) or "wait" in n.words)}
        self.timed_waits = [n for n in self.nodes if n.category == "Action" and (n.verb in _SYN.get("wait", ()) or any(
            w in ("wait", "sleep", "delay", "pause") for w in n.words)) and any(_port_kind(p) in ("int", "real") for p in n.ports)]
        self.port_nouns = {stem(p.name.lower()) for n in self.nodes for p in n.ports}
        #: the nouns a name in capitals may follow to be a value ("station BCR")
        self.value_nouns = self.port_nouns | {stem(w) for n in self.nodes for p in n.ports for w in name_words(p.name)} | _PLACE_NOUNS
        #: a port's name or its last word: "3 cycles" is a value where a port is named "cycles", no repeat
        self.repeat_ports = {stem(w) for n in self.nodes for p in n.ports for w in [p.name.lower()] + name_words(p.name)[-1:]}
        self.block: tuple | None = None  # an open "for each X below:" (noun, where its steps begin, pending lists)
        self.each_noun = ""  # the noun of the last "for each X" ("panel")
        self.guard: tuple | None = None  # (condition, recovery or None, step) that must hold while the job runs
        self.quoted_names: list[str] = []  # the names the description has quoted so far ("Gate B12")

    def leaves(self, toks, ms: list[Mention]) -> list[Node]:
        out = []
        for m in ms:
            made = []
            for attrs in assign(m.node, toks, m.values):
                leaf = Node(m.node.name, {**m.flags, **{pn: _SAME for pn in m.same}, **attrs})
                made.append(Node("Inverter", {}, [leaf]) if m.negated else leaf)
            out += [self._wrap(made, False, m.count)] if (m.count and made) else made
            self.used.add(m.node.name)
        return out

    def close_block(self) -> None:
        """The steps written after a "for each X below:" sentence, once per stop of the list that came with it."""
        noun, at, npend = self.block
        self.block = None
        body = self.items[at:]
        if not body:
            return
        stops = self.pending_values.pop() if len(self.pending_values) > npend else None
        del self.items[at:]
        self.items += self._each(noun, body, stops) if stops else body

    def _apply_guard(self) -> None:
        cond, rec, step = self.guard
        scope = self.items
        lo, hi = 0, len(self.items)
        if step is not None and self.steps.get(step):
            ids = {id(x) for x in self.steps[step]}
            hits = [k for k, x in enumerate(self.items) if id(x) in ids]
            if hits:
                lo, hi = hits[0], hits[-1] + 1
        scope = self.items[lo:hi]
        if not scope:
            return
        node = Node("ReactiveSequence", {}, [cond, seq(scope)])
        if rec:
            node = Node("Fallback", {}, [node, seq(rec)])
        elif rec is not None and step is not None:
            node = Node("ForceSuccess", {}, [node])  # "abandon the remaining corners and go straight to step 3"
        self.items[lo:hi] = [node]

    def _sub(self, text: str) -> list[Node]:
        """The trees of a text read on its own (a branch written as a clause), the job left as it was."""
        saved, opened, last, n = self.items, self.each_open, self.last_sent, self.n_sent
        self.items, self.each_open = [], False
        try:
            self.sentence(text)
            return self.items
        finally:
            self.items, self.each_open, self.last_sent, self.n_sent = saved, opened, last, n

    def _guard_sentence(self, text: str) -> bool:
        """ "tether tension has to stay under 450 N the whole time, if it goes over -> stop and reel in", "During
        step 2 the battery must stay above 25 %. If it drops below that, abandon ...": a condition that must hold
        while the job (or that step) runs, and what to do when it stops holding. Kept for the tree: a
        ReactiveSequence(C, job) and the recovery in a Fallback after it."""
        if self.guard is not None and self.guard[1] is None and _GUARD_BREAKS.match(text):
            cond = self.guard[0]
            leaf = cond.children[0] if cond.tag == "Inverter" and cond.children else cond
            nd = self.byname.get(leaf.tag)
            if nd is not None and not leaf.attrs:  # "... the whole time. If it goes over 30 ppm, ...": its limit
                leaf.attrs = _first_value(nd, _GUARD_BREAKS.match(text).group(), ("number",))
            rest = _GUARD_BREAKS.sub("", text, count=1).lstrip(" ,:;->")
            self.guard = (self.guard[0], self._sub(rest) if rest and not _SKIP_TO.search(rest) else [], self.guard[2])
            return True
        gm = _GUARD.search(text)
        if gm is None or self.guard is not None:
            return False
        brk = _GUARD_BREAK.search(text, gm.start())
        head = text[:brk.start()] if brk else text
        toks = tokens(head)
        ms = [m for m in mentions(toks, self.nodes) if m.node.category == "Condition"]
        if ms:
            m = ms[0]  # its value: the first after "must stay" ("During step 2 the battery must stay above 25 %")
            cond = Node(m.node.name, _first_value(m.node, head[gm.start():]))
            cond = _negate(cond) if m.negated else cond
            self.used.add(m.node.name)
        else:
            cond = (self._value_condition(toks, Seg(head, list(range(len(toks))))) or [None])[0]
        if cond is None:
            # "the battery must stay above 20 %" with IsBatteryLow: the one condition a word of the clause names
            words = {t.stem for t in toks if t.kind == "word" and t.text.lower() not in _STOP and len(t.stem) >= 3}
            named = [n for n in self.nodes if n.category == "Condition" and set(n.words) & words]
            if len(named) == 1:
                cond = Node(named[0].name, _first_value(named[0], head[gm.start():]))
                self.used.add(named[0].name)
        if cond is None:
            return False
        if brk is not None and not cond.children and not cond.attrs:
            # "Wind speed must be monitored the whole time; if it exceeds 12 m/s ...": the limit is in the if-clause
            nd = self.byname.get(cond.tag)
            if nd is not None:
                cond.attrs = _first_value(nd, brk.group(), ("number",))
        if any(w in _BAD_STATE for w in name_words(cond.tag)):
            cond = _negate(cond)  # "the battery must stay above 25 %" with IsBatteryLow: the check must fail
        step = re.search(r"\b(?:during|in|for)\s+step\s+(\d+)", head, re.I)
        rec = None
        if brk is not None:
            rest = text[brk.end():].lstrip(" ,:;->")
            rec = self._sub(rest) if rest and not _SKIP_TO.search(rest) else []
        self.guard = (cond, rec, step.group(1) if step else None)
        return True

    def sentence(self, text: str) -> None:
        if self._guard_sentence(text):
            return
        if self.block is not None and _BLOCK_END.match(text):
            self.close_block()
            lead = re.match(r"^[^:\"]{0,60}:\s*", text)
            if lead:  # "after both wells: eject the tip": the time clause names no step
                text = text[lead.end():]
                if not text:
                    return
        if _ELSE.match(text) and not _ELSE_IF.match(text) and self._else_targets():
            # "If the print is finished, ... . Otherwise, it flags the printer ...": the choice of the sentence
            # before (at each stop: every stop's) gets this sentence as its otherwise branch
            targets = self._else_targets()
            saved, self.items, opened = self.items, [], self.each_open
            self.each_open = False
            self.sentence(_ELSE.sub("", text, count=1).lstrip(" ,;:"))
            body, self.items, self.each_open = self.items, saved, opened
            if body:
                for k, (host, stop) in enumerate(targets):
                    b = _copy(body)
                    if stop is not None:
                        first = _leaves(stop.children[:1])
                        if first and first[0].attrs:
                            self._fit_stop(b, dict(first[0].attrs), k, len(targets))
                    last = host[-1]
                    if last.tag == "Fallback":
                        host[-1] = Node("IfThenElse", {}, [last.children[0].children[0], last.children[1], seq(b)])
                    else:
                        last.children[2] = seq(b)
            return
        about_stop = self.each_open and bool(self.each_noun) and any(
            t.stem == self.each_noun and k and tt[k - 1].text.lower() in ("that", "this", "same", "each", "its")
            for tt in [tokens(text)] for k, t in enumerate(tt))  # "... the coating on that panel ...": the stop's
        # "at each row ... pick it ... . then drop it in tray TRAY_L": a next step on the thing of each stop
        on_it = bool(re.match(r"^(?:and\s+)?(?:then|before|after)\b[^.]*\b(?:it|them)\b", text, re.I)) and not _BLOCK_END.match(text)
        if self.each_open and (_CONTINUES.match(text) or about_stop or on_it) and not _ENDS_STOPS.match(text):
            # "At each point it drives there and ... . If "WeedDetected" reports weeds, it sprays ...": still at
            # each stop (a choice or a step that points back at the stop), until "Finally ..."
            text = "After each stop, " + text
        self.each_open = False
        toks = self._caps_values(tokens(text))
        ms = mentions(toks, self.nodes)
        if not ms and self._redo(text):
            return
        summary = self.summary is not None
        if self.summary is not None:
            ms = [m for m in ms if m.node.name not in self.summary and not m.nouns_only and not m.weak and not m.syn]
            self.summary = None
        segs = [Seg(" ".join(toks[i].text for i in sg), sg, [m for m in ms if sg[0] <= m.start <= sg[-1]])
                for sg in _segments(toks)]
        # "At each of the beds "bed A", "bed B" and "bed C", ...": the stops are the values before the first mention
        stops: list[int] = []
        if segs and _FOR_LIST.match(segs[0].text) and segs[0].mentions and all(m.nouns_only for m in segs[0].mentions):
            for m in list(segs[0].mentions):  # "for trees 1 and 2, ...": the list's noun, no step
                segs[0].mentions.remove(m)
                ms.remove(m)
        if segs and (_EACH.match(segs[0].text) or (_FOR_LIST.match(segs[0].text) and not segs[0].mentions)):
            first = ms[0].start if ms else len(toks)
            stops = [i for i in range(first) if toks[i].kind in ("quoted", "tuple", "number")
                     and toks[i].text.lower() not in self.names]
            stops = stops if len(stops) >= 2 else []
        cue_nums = set()
        for sg in segs:
            for rx in (_RETRY, _REPEAT):
                for mm in (rx.finditer(sg.text) if rx is _RETRY else self._repeats(sg.text)):
                    tail = _CUE_TAIL.match(sg.text, mm.end())
                    a, b = _cue_token(toks, sg, mm.start()), _cue_token(toks, sg, tail.end() if tail else mm.end())
                    inside = [m for m in sg.mentions if a < m.start < b and not m.nouns_only
                              and toks[m.start].kind == "word"]
                    for m in inside:  # "(up to 3 attempts per grab)": the grab is the step before, not another
                        sg.mentions.remove(m)
                        ms.remove(m)
                    n = next((g for g in mm.groups() if g), None) or ""
                    cue_nums.update(i for i in sg.toks if toks[i].kind == "number" and
                                    (toks[i].text == G.count_value(n) or toks[i].stem == n.lower()))
            for rx in (_TIMEOUT, _POLL_CAP):  # "give up after 5 minutes", "at most 40 polls": the loop's, no port's
                for mm in rx.finditer(sg.text):
                    a, b = _cue_token(toks, sg, mm.start()), _cue_token(toks, sg, mm.end())
                    cue_nums.update(i for i in sg.toks if i >= a and toks[i].kind == "number" and toks[i].text == mm.group(1))
                    for m in [m for m in sg.mentions if a <= m.start < b and toks[m.start].kind == "word"]:
                        sg.mentions.remove(m)  # "at most 30 checks": the checks are the poll's, no step
                        ms.remove(m)
            bw = _BARE_WAIT.fullmatch(sg.text)
            if bw and not sg.mentions:  # "-> 90 s ->": a wait, its own step (no value of the step before)
                cue_nums.update(i for i in sg.toks if toks[i].kind == "number")
            ev = _EVERY.search(sg.text)
            if ev and self.wait_names:
                a = _cue_token(toks, sg, ev.start())  # "every 1000 ms": the poll's period, on the wait step it makes
                cue_nums.update(i for i in sg.toks if i >= a and toks[i].kind == "number" and toks[i].text == ev.group(1))
        stop_recs = None
        if len(stops) >= 2:
            # "for each rack in order — "R-12" at a height of 1.8 m with 40 expected items, "R-15" at 3.2 m ...": the
            # stops are records, the first value of each is the stop, the rest its values
            first = ms[0].start if ms else len(toks)
            rs = _records(toks[:first], [m for m in ms if m.end < first], self.names, cue_nums)
            if len(rs) >= 2 and all(i in stops for r in rs for i in r) and len({toks[r[0]].kind for r in rs}) == 1:
                stop_recs = (toks, [r[0] for r in rs], {r[0]: r[1:] for r in rs})
        # ""bow spring" goes on bollard "B3", "stern line" goes on bollard "B7"": a list of records, one per stop
        recs = _records(toks, ms, self.names, cue_nums) if not stops else []
        groups = [x for x in self.items if x.stop]
        more = _records(toks, ms, self.names, cue_nums, steps=True) if (groups and not stops) else []
        if more and len(groups) == len(more) and all(
                toks[r[0]].text in {v for lf in _leaves([g]) for v in lf.attrs.values()} for r, g in zip(more, groups)):
            recs = more
        if recs and len(groups) == len(recs) and all(
                toks[r[0]].text in {v for lf in _leaves([g]) for v in lf.attrs.values()} for r, g in zip(recs, groups)):
            # "V-101 is turned 6 turns in direction "close", V-204 4 turns ...": more values for the stops made
            for r, g in zip(recs, groups):
                self._fill_record(g.children, toks, r[1:])
            self.n_sent += 1
            return
        if recs:
            taken = {i for r in recs for i in r}
            for m in [m for m in ms if any(m.start <= i <= m.end or abs(m.start - i) <= 3 for i in taken)
                      and (m.weak or m.nouns_only or toks[m.start].kind != "quoted") and m.start > recs[0][0] - 2
                      and m.end < recs[-1][-1] + 2]:
                ms.remove(m)
                for sg in segs:
                    if m in sg.mentions:
                        sg.mentions.remove(m)
            self.pending_values.append((toks, [r[0] for r in recs], {r[0]: r[1:] for r in recs}))
            cue_nums |= taken
        run_head: dict[int, int] = {}
        free_runs: set[int] = set()
        # "once all 3 are done", "after both 2 ...": a count of the stops, no value
        cue_nums |= {i for i, t in enumerate(toks) if t.kind == "number" and 0 < i < len(toks) - 1
                     and toks[i - 1].text.lower() in ("all", "these", "those") and toks[i + 1].kind == "word"
                     and toks[i + 1].text.lower() in ("are", "is", "have", "has", "done", "finished", "complete", "completed", "of")}
        nums = [i for i, t in enumerate(toks) if t.kind == "number" and i not in cue_nums]
        while nums:
            run = _number_list(toks, nums)
            if not run:
                break
            run_head.update({i: run[0] for i in run})
            nums = [i for i in nums if i > run[-1]]
        # values belong to the mention around them, else the nearest before that can take them, else the next
        for i, t in enumerate(toks):
            if t.kind not in ("quoted", "number", "tuple") or i in cue_nums:
                continue
            if t.kind == "quoted" and t.text.lower() in self.names:
                continue
            seg = next((sg for sg in segs if i in sg.toks), None)
            if seg is None:
                continue
            if i in stops:
                continue
            if t.kind == "number" and _is_count(toks, i) and any(
                    m.start == i + 1 or (m.start == i + 2 and any(same_word(toks[i + 1].stem, w) for w in m.node.words))
                    for m in ms if not _takes(m.node, t)):
                continue  # "then 3 plate shakes": the count of the step it stands before
            head = run_head.get(i)
            if head is not None and head in free_runs:
                continue
            if head is not None and head != i:
                # "sweeps lanes 1, 2 and 3": the run's values go where its first went
                hm = next((m for m in ms if head in m.values), None)
                if hm is not None:
                    hm.values.append(i)
                    continue
                el = next((vs for sg2 in segs for _p, _n, vs in sg2.ellipsis.values() if head in vs), None)
                if el is not None:
                    el.append(i)  # "then trees 7, 8 and 9": the step written again, once per value
                    continue
            owner = next((m for m in ms if m.start <= i <= m.end and _takes(m.node, t)), None) or _owner(toks, i, seg.mentions)
            if owner is None and not _CONDITIONAL.match(seg.text):
                before = [m for m in ms if m.end < seg.toks[0]]
                prev = next((m for m in reversed(before) if _takes(m.node, t)), None)
                if head == i and prev is not None and i > 0 and toks[i - 1].kind == "word" and \
                        toks[i - 1].stem in self.port_nouns and toks[i - 1].stem not in {stem(p.name.lower()) for p in prev.node.ports}:
                    # "takeOff to 4.5 m, then rows 2, 5 and 9": a list of another step's port (row), the stops
                    free_runs.add(i)
                    continue
                nxt = None if (prev is not None or t.kind == "number") else next(
                    (m for m in ms if m.start > i and _takes(m.node, t)), None)
                if nxt is not None:
                    owner = nxt  # "swing by the "reef", "shark" and "jellyfish" tanks ("MoveToTank")"
                elif prev is not None and not _port_taken(prev, toks, i):
                    owner = prev  # "\"DriveToStand\" to stand \"B12\", max 15 km/h": more of the step before
                elif prev is not None:
                    # the step written again with this value: "visit "T1", "T2" and "T3"", "then to (2, 6) for row 2"
                    pos = (before.index(prev), i)
                    seg.ellipsis.setdefault(prev.node.name, (pos, prev.node, []))[2].append(i)
                    seg.bases.setdefault(prev.node.name, prev)
                elif t.kind == "tuple":
                    # "plow to (0, 0), then (25, 0)": a point goes to the palette's node that takes points
                    movers = [n for n in self.nodes if n.category == "Action" and _takes(n, t)]
                    movers.sort(key=lambda n: n.verb not in _SYN.get("go", ()))
                    if movers:
                        seg.ellipsis.setdefault(movers[0].name, ((-1, i), movers[0], []))[2].append(i)
            if owner is not None and owner.weak and t.kind != "tuple":
                ctx = _context(toks, i)
                alt = None if any(_affinity(p, ctx) for p in owner.node.ports) else next(
                    (m for m in ms if m.node is not owner.node and not m.weak and m.node.category == "Action"
                     and any(_affinity(p, ctx) and _fits(p, t) for p in m.node.ports)), None)
                if alt is not None:
                    # "otherwise take it to bay "B14"": a robot verb standing for another node, whose port the
                    # words name (bay), is that node written again
                    seg.ellipsis.setdefault(alt.node.name, ((ms.index(owner), i), alt.node, []))[2].append(i)
                    if owner in seg.mentions:
                        seg.mentions.remove(owner)
                    ms.remove(owner)
                    continue
            if owner is not None:
                owner.values.append(i)
        for m in ms:  # "takes 10 exposures of 30.0 s": a count of the step, unless a port counts that noun
            for v in list(m.values):
                if _is_count(toks, v) and not any(_port_kind(p) == "int" and (
                        _affinity(p, {toks[v + 1].stem}) or set(name_words(p.name)) & _COUNT_PORTS) for p in m.node.ports):
                    m.values.remove(v)
                    listed = [x for x in range(m.start, len(toks)) if toks[x].kind == "tuple" or (
                        toks[x].kind == "quoted" and toks[x].text.lower() not in self.names)]
                    if str(len(listed)) != toks[v].text:  # "visit the three corners: (a), (b), (c)": the list's size
                        m.count = toks[v].text
        for sg in segs:
            for m in sg.mentions:
                m.flags = _flags(m.node, toks, sg.toks)
        owned = {v for m in ms for v in m.values} | {v for sg in segs for _p, _n, vs in sg.ellipsis.values() for v in vs}
        for m in ms:  # "then 3 plate shakes": a count before the step's own words, which no port takes
            j = m.start - 1 if m.start < 2 or toks[m.start - 1].kind != "word" else m.start - 2
            if j == m.start - 2 and not any(same_word(toks[m.start - 1].stem, w) for w in m.node.words):
                continue  # "after all 3 tables go to the dish pit": the count is of something else
            if m.count is None and j >= 0 and j not in owned and j not in cue_nums and _is_count(toks, j):
                m.count = toks[j].text
                owned.add(j)
        vals = [i for i, t in enumerate(toks) if i not in owned and i not in stops and i not in cue_nums
                and (t.kind in ("quoted", "tuple", "number")) and not (t.kind == "quoted" and t.text.lower() in self.names)]
        lists = [i for i in vals if toks[i].kind in ("quoted", "tuple")]
        lists = lists if len(lists) >= 2 else _number_list(toks, vals)  # "slots 1, 2 and 3 ... into chamber "PM2""
        if len(lists) >= 2:
            self.pending_values.append((toks, lists))  # "Prune rows "A3", "A4" and "B1"": the stops of an "at each"
            vals = [i for i in vals if i not in lists]
        self.orphans += [(toks, i) for i in vals if not _is_count(toks, i)]  # "once all 3 rows are done"
        if self.n_sent == 0 or summary:
            # "for hive 4 the arm has to ...", "milk the cow in stall 6": a value said before any step is the job's,
            # for every step with a port its words name
            first = ms[0].start if ms else len(toks)
            early = [i for i in range(first) if toks[i].kind in ("quoted", "number", "tuple") and i not in cue_nums
                     and toks[i].text.lower() not in self.names]
            listed = set(run_head) | {i for i in vals if toks[i].kind in ("quoted", "tuple")} if len(
                [i for i in vals if toks[i].kind in ("quoted", "tuple")]) >= 2 else set(run_head)
            self.globals += [(toks, i) for i in sorted(set(early) | (set(vals) if summary else set()))
                             if not _is_count(toks, i) and i not in listed]  # a list is stops, not the job's value
        self._named_before(toks, segs)
        for sg in segs:  # "sprays one extra coat on the panel at the same speed"
            for k in sg.toks:
                if k and toks[k - 1].text.lower() == "same" and toks[k].kind == "word":
                    m = next((m for m in reversed(sg.mentions) if m.start < k), None)
                    p = next((p for p in (m.node.ports if m else []) if any(same_word(toks[k].stem, stem(w)) for w in name_words(p.name))), None)
                    if p is not None:
                        m.same.add(p.name)
        self._plain_values(toks, segs)
        self.n_sent += 1
        self._build(toks, segs, stop_recs or ((toks, stops) if len(stops) >= 2 else None))

    def _build(self, toks, segs: list[Seg], stops=None) -> None:
        start = len(self.items)
        br: dict[str, list[Node]] = {"main": [], "then": [], "else": [], "recovery": [], "after": []}
        last: dict[str, int] = {k: 0 for k in br}  # where each branch's last segment's items begin
        mode = "main"
        open_from = 0  # main: items after the last loop built in this sentence
        cond = guard = None
        chain: list = []  # the choices an "else if" continues: (condition, then-branch)
        else_seen = False
        rec_scope, again = None, None
        failing: set[str] = set()  # the steps a failure clause names ("if dispensing fails ...")
        rec_retry = None
        fail_words: list[str] = []  # "should the scan fail": the words naming the failing step
        fail_vals: list[str] = []  # "if anything goes wrong on the drive to C3": the failing step's value
        rec_text = ""  # the words of the recovery ("just skip it")
        rec_branch = None  # the branch of the choice the failure clause is about
        fail_retry = None  # "can't be uploaded after 2 attempts": the failing step's attempts
        lead = None  # "Repeat 20 times: ...": the rest of the sentence is repeated
        branch_lead: dict[str, tuple] = {}  # the same inside a branch or after a step: its items from there on
        redo = None  # "if the panel isnt clean, redo the pass + check, at most 3 tries": the retry's count
        until_cond, until_from = None, 0  # "Repeat until C: A, B"
        wait_loop = None  # "if its not, wait 10 s and check again (until it is)": the check's loop, its cap
        gerunds = None  # "2 rounds of spraying ... and then wiping": the branch whose rounds take the gerunds after
        branch_in_if = False  # the if-segment itself held the branch's step ("if its not heat it to 180 first")
        first = segs[0].text if segs else ""
        each, before_each, is_first = _EACH.match(first), _BEFORE_EACH.match(first), bool(_FIRST.match(first))
        if each is None and stops and _FOR_LIST.match(first):
            each = _FOR_LIST.match(first)  # "for wells B1, B2, B3: ...": at each of them
        loop_each = _LOOP_EACH.match(first) or (each is not None and stops is None and self._in_last_loop(each.group(1) or each.group(2)))
        if loop_each:
            each = None  # "each lap, if C ...": inside the loop just built, not once per stop of a list
        later_steps: list[Node] = []  # "Before placing it into PM2, wait until ...": the gerund's step comes after
        for si, sg in enumerate(segs):
            t = sg.text
            if (si == 0 or (si == 1 and _EACH.match(segs[0].text))) and len(segs) > si + 1 and len(sg.mentions) == 1 \
                    and re.match(r"^(?:and\s+)?before\s+[a-z]+ing\b", t, re.I) \
                    and toks[sg.mentions[0].start].text.lower().endswith("ing"):
                later_steps = self._seg_leaves(toks, sg)
                continue
            cue = _RETRY.search(t) or next(self._repeats(t), None)
            retry = bool(_RETRY.search(t))
            n = (next((g for g in cue.groups() if g), None) or ("2" if "twice" in t.lower() else "3")) if cue else None
            if not br["main"] and mode == "main" and si + 1 < len(segs) and not sg.mentions and cue and not _EACH.match(t) \
                    and not _FAILURE.match(t) and not _IF.match(t) and any(s2.mentions or s2.ellipsis for s2 in segs[si + 1:]):
                lead = (retry, n)
                continue
            if cue and si + 1 < len(segs) and not sg.mentions and not sg.ellipsis and _opens(toks, sg):
                branch_lead[mode] = (retry, n, len(br[mode]))  # "if so, do 5 rounds of: A, then B": A and B repeated
                continue
            if cue and not retry and mode not in branch_lead and re.match(r"\s+of\b", t[cue.end():]) and sg.mentions \
                    and all(m.start >= _cue_token(toks, sg, cue.end()) for m in sg.mentions) \
                    and any(s2.mentions for s2 in segs[si + 1:]):
                # "do 2 rounds of spraying the panel for 4 s and then wiping it": the steps after "of" (the gerunds)
                # are repeated
                branch_lead[mode] = (retry, n, len(br[mode]))
                gerunds = mode
                cue = None
            elif gerunds is not None and si and mode == gerunds and mode in branch_lead and not re.match(
                    r"^(?:(?:and|then|,)\s+)*[a-z]+ing\b", t, re.I):
                r0, n0, at0 = branch_lead.pop(mode)  # "..., then come home": no step of the rounds
                if br[mode][at0:]:
                    br[mode][at0:] = [self._wrap(br[mode][at0:], r0, n0)]
                gerunds = None
            if si == 0 and len(segs) > 1 and sg.mentions and re.match(r"^(?:once|after|when|as soon as)\b", t, re.I) \
                    and all(m.node.name in _tags(self.items) for m in sg.mentions) and not any(
                    m.node.category == "Condition" and m.node.name not in _tags(self.items) for m in sg.mentions):
                continue  # "Once attached, it starts the brushes": a time after a step made, no step again
            fail = _FAILURE.match(t)
            if fail or (_IF.match(t) and _FAILS.search(t)):
                if mode in ("then", "else") and br[mode]:
                    rec_branch = mode  # "if theres a hole try patching it, and if the patch still doesnt hold, log it"
                rec_scope = "sentence" if br["main"] else "job"
                mode = "recovery"
                after = fail.end() if fail else len(t)
                neg = re.search(r"\b(?:not|never|isn'?t|hasn'?t|hasnt|isnt|won'?t|wont|doesn'?t|doesnt|can'?t|cant|didn'?t"
                                r"|didnt)\b", t[:after], re.I) if fail else None
                if neg is not None:
                    # "if the patch still doesnt hold log the hole ...": the words after the negation end at a step
                    # (the clause's own verb, right after the negation, is the failing step: "still wont close")
                    acts = [_char_at(sg, toks, m.start) for m in sg.mentions if m.node.category == "Action"
                            and neg.end() <= _char_at(sg, toks, m.start) < after
                            and any(w.lower() not in ("be", "been", "get", "got", "seem", "seems", "even", "really")
                                    for w in t[neg.end():_char_at(sg, toks, m.start)].split())]
                    after = min(acts + [after])
                if fail and re.match(r"\s+(?:on|during|in|while|at|with)\b", t[after:], re.I):
                    # "if anything goes wrong on the drive to C3 it should ...": the failing step's words too
                    more = re.search(r"\b(?:it|they|the robot|then|just|please|do|does)\b|\"", t[after:], re.I)
                    after += min(more.start() if more else len(t) - after, 40)
                br["recovery"].extend(self.leaves(toks, [m for m in sg.mentions if _char_at(sg, toks, m.start) >= after]))
                failing |= {m.node.name for m in sg.mentions if _char_at(sg, toks, m.start) < after}
                fail_words += [toks[i].stem for i in sg.toks if toks[i].kind == "word" and len(toks[i].stem) >= 3
                               and toks[i].text.lower() not in _STOP and _char_at(sg, toks, i) < after]
                fail_vals += [toks[i].text for i in sg.toks if toks[i].kind in ("quoted", "number")
                              and toks[i].text.lower() not in self.names and _char_at(sg, toks, i) < after]
                rec_text += " " + t[after:]
                if _RETRY.search(t[:after + 20]) and not br["recovery"]:
                    # "if the photo can't be uploaded after 2 attempts, trash the pot": the failing step is tried that often
                    mm = _RETRY.search(t[:after + 20])
                    fail_retry = next((g for g in mm.groups() if g), None)
                continue
            if cond is not None and _EITHER.match(t):
                mode = "after"  # "in both cases ...", "either way ...": no branch's
            if _ELSE_IF.match(t) and cond is not None:
                cms = [m for m in sg.mentions if m.node.category == "Condition"]
                c = self.leaves(toks, cms[:1]) if cms else self._value_condition(toks, sg)
                if c:  # "else if D -> B": a choice inside the otherwise branch
                    chain.append((cond, br["then"]))
                    cond, br["then"], mode = c[0], [], "then"
                    last["then"] = 0
                    br["then"].extend(self._seg_leaves(toks, sg, [m for m in sg.mentions if m not in cms[:1]]))
                    continue
            if _ELSE.match(t):
                if cond is not None:
                    mode = "else"
                elif br[mode] and _cond_leaf(br[mode][-1], self.nodes):
                    guard = br[mode].pop()  # "check that C, otherwise A": Fallback(C, A)
                    mode = "else"
                if mode == "else":
                    else_seen = True
                    last["else"] = len(br["else"])
                    got = self._seg_leaves(toks, sg)
                    br["else"].extend([self._wrap(got, retry, n)] if (cue and got) else got)  # "otherwise do 2 rounds of A"
                    if guard is not None and cond is None and got and _AGAIN.search(t) and _WAIT.search(t):
                        wait_loop = "-1"  # "check if theyre open, if not wait 2 sec and check again"
                    continue
            if mode in ("then", "else") and br[mode] and branch_in_if and sg.toks[0] > 0 \
                    and toks[sg.toks[0] - 1].text in ("->", "=>") and not (_ELSE.match(t) or _IF.match(t)):
                mode = "after"  # "if its not heat it to 180 first -> lower basket 2 -> ...": the arrow goes on after the choice
            if wait_loop is not None and mode in ("then", "else") and (_KEEP_REF.search(t) or _UNTIL.match(t) or _CAP.search(t)) \
                    and all(m.node.name == _leaves([cond if cond is not None else guard])[0].tag for m in sg.mentions):
                cap = _CAP.search(t) or _RETRY.search(t)
                if cap:  # "..., keep doing that until it is free (at most 6 checks)"
                    wait_loop = G.count_value(cap.group(1))
                continue  # the loop the check-again made
            if _IF.match(t):
                about_check = False
                cms = [m for m in sg.mentions if m.node.category == "Condition"]
                prev_items = br[mode] or (self.items if mode == "main" and not self.items[start:] else [])
                # "check whether the pot is dry: if it's drier than 25%": the check just made takes the clause's value
                just = prev_items and _cond_leaf(prev_items[-1], self.nodes) and not prev_items[-1].children
                c = self.leaves(toks, cms[:1]) if cms else ([] if just else self._value_condition(toks, sg))
                if not c and prev_items and _cond_leaf(prev_items[-1], self.nodes) and (
                        _IF_SO.match(t) or not any(m.node.category == "Condition" for m in sg.mentions)):
                    # "Check "FilmRollEmpty": if so, ...", "check "HallwayOccupied": if someone is there, ...": the
                    # check just made (a clause that names no other palette condition is about it)
                    c = [prev_items.pop()]
                    start = min(start, len(self.items))
                    about_check = True
                    leaf = c[0].children[0] if c[0].tag == "Inverter" and c[0].children else c[0]
                    nd = self.byname.get(leaf.tag)
                    if nd is not None:  # "check the soil: if it's drier than 30%, ...": the clause's limit is the check's
                        free = [i for i in sg.toks if toks[i].kind == "number" and i not in {v for m in sg.mentions for v in m.values}
                                and any(p.name not in leaf.attrs and _fits(p, toks[i]) for p in nd.ports)]
                        if free:
                            leaf.attrs = {**assign(nd, toks, free[:1])[0], **leaf.attrs}
                    if _NEG_CLAUSE.search(t):
                        c = [_negate(c[0])]  # "checks that the wall is above 6.2 mm and, if it is not, ..."
                elif not c and _IF_SO.match(t) and each is not None:
                    # at each stop: "check if the vines there are dormant - if they are, ...": each stop's own check
                    # (the stops' groups give it back in _each)
                    groups = [x for x in self.items if x.stop]
                    if groups and groups[-1].children and _cond_leaf(groups[-1].children[-1], self.nodes):
                        c = [_copy([groups[-1].children[-1]])[0]]
                if not c and not about_check and just:
                    c = self._value_condition(toks, sg)  # no check of its own after all: the one taking the value
                if c and prev_items and prev_items[-1].tag == "RetryUntilSuccessful" and _leaves([prev_items[-1]])[-1].tag == c[0].tag:
                    c = [prev_items.pop()]  # "ring and check the door, up to 3 tries. if the door opens, ...": the retry's outcome
                    start = min(start, len(self.items))
                elif c and prev_items and prev_items[-1].tag == c[0].tag and not prev_items[-1].children:
                    c[0].attrs = {**prev_items.pop().attrs, **c[0].attrs}  # "checks C with ...; if C, ...": one check
                    start = min(start, len(self.items))
                if c:
                    cond, mode = c[0], "then"
                    last["then"] = len(br["then"])
                    ends = sg.toks[-1] + 1 < len(toks) and toks[sg.toks[-1] + 1].text in (",", ":", "->")
                    keep = [m for m in sg.mentions if m not in cms[:1] and (
                        not (about_check and ends and not _IF_SO.match(t))
                        or any(toks[j].kind == "quoted" for j in range(m.start, m.end + 1)))]
                    br["then"].extend(self._seg_leaves(toks, sg, keep))  # "if someone sprayed them, ring ...": words about the check
                    branch_in_if = bool(br["then"])
                    if _AGAIN.search(t) and br["then"] and _WAIT.search(t):
                        wait_loop = "-1"  # "if its not, wait 10 s and check again": wait between checks until it holds
                    continue
            ms = [m for m in sg.mentions if (not (_EACH.match(t) or _BEFORE_EACH.match(t)) or m.start > sg.toks[min(2, len(sg.toks) - 1)])
                  and not (m.weak and _UNTIL.match(t))  # "until the gauge reads 0.3 N": no reading step
                  and not (m.nouns_only and _CHECK_WHETHER.search(t))  # "checks whether the coating is ...": its subject
                  and not (m.syn and m.node.category == "Action" and _CHECK_WHETHER.search(t)
                           and _CHECK_WHETHER.search(t).start() <= _char_at(sg, toks, m.start) < _CHECK_WHETHER.search(t).end())]
            new = self._seg_leaves(toks, sg, ms)
            if not new and not sg.mentions and _BARE_WAIT.fullmatch(t):
                new = self._wait_leaf(_BARE_WAIT.fullmatch(t))
            if not _UNTIL.match(t) and not any(m.node.category == "Condition" for m in sg.mentions) \
                    and _CHECK_WHETHER.search(t):
                # "it checks whether the coating on that panel is at least 120 µm thick": the one condition that
                # takes the value
                taken = {v for m in ms for v in m.values}
                vc = self._value_condition(toks, Seg(sg.text, [i for i in sg.toks if i not in taken]))
                new = new + vc
            if _ABORT.search(t):
                new = new + [Node("AlwaysFailure")]  # "sound the alarm and abort the whole task as failed"
            if _UNTIL.match(t):
                cms = [x for x in new if _cond_leaf(x, self.nodes)]
                if not cms and not any(m.node.category == "Condition" for m in sg.mentions):
                    # "waits until the oven reports that it has reached 230 °C": the one condition taking the value
                    cms = self._value_condition(toks, sg)
                    new = new + cms
                if cms and si and not segs[si - 1].mentions and _WAIT.search(segs[si - 1].text):
                    # "wait until the bin is full, then ...": the check alone, until it holds
                    cur = br[mode]
                    cur += [x for x in new if x is not cms[0]] + [Node("RetryUntilSuccessful", {"num_attempts": "-1"}, [cms[0]])]
                    if mode == "main":
                        open_from = len(cur)
                    continue
                cur = br[mode]
                body = cur[open_from if mode == "main" else 0:]
                if not cms and si and _KEEP_REF.search(segs[si - 1].text) and len(body) >= 2 \
                        and all(m.node.name in _tags(body) for m in segs[si - 1].mentions) \
                        and any(_cond_leaf(x, self.nodes) for x in body):
                    # "wait 20 s then check C; keep doing the wait-and-check until it is loaded": those steps (the
                    # first one it names on; "both": the last two)
                    refs = {m.node.name for m in segs[si - 1].mentions}
                    at = next((k for k, x in enumerate(body) if x.tag in refs), None) if refs else None
                    if at is not None:
                        body = body[at:]
                    elif re.search(r"\bboth\b", segs[si - 1].text, re.I):
                        body = body[-2:]
                    del cur[len(cur) - len(body):]
                    cur.append(Node("RetryUntilSuccessful", {"num_attempts": "-1"}, [seq(body)]))
                    if mode == "main":
                        open_from = len(cur)
                    continue
                if not cms and br[mode] and _cond_leaf(br[mode][-1], self.nodes):
                    # "keep checking "PizzaIsBaked" until it says yes": wait on the check itself
                    br[mode][-1] = Node("RetryUntilSuccessful", {"num_attempts": "-1"}, [br[mode][-1]])
                    continue
                if cms and si and mode == "main" and not br["main"] and _KEEP_REF.search(segs[si - 1].text) \
                        and self.items[self.first_done:]:
                    # "- ... - keep doing this until the basket is empty": the job so far is the loop's body
                    grp = self.items[self.first_done:]
                    del self.items[self.first_done:]
                    start = len(self.items)
                    others = [x for x in new if x is not cms[0]]
                    br["main"].append(Node("RetryUntilSuccessful", {"num_attempts": "-1"}, [seq(grp + others + cms[:1])]))
                    open_from = len(br["main"])
                    continue
                if cms:
                    others = [x for x in new if x is not cms[0]]
                    lead_following = si and _FOLLOWING.search(segs[si - 1].text) and not segs[si - 1].mentions
                    if (not br["main"][open_from:] or lead_following) and si + 1 < len(segs) and mode == "main":
                        until_cond, until_from = cms[0], len(br["main"])
                        br["main"].extend(others)
                        continue
                    cur = br[mode]
                    body = cur[max(last[mode], open_from if mode == "main" else 0):] or cur[-1:]
                    moves = self.moves
                    # "repeatedly approaches the nearest trolley and latches it until ...": the move said to be
                    # repeated stays in the loop
                    said = next((m.start for s2 in segs for m in s2.mentions if body and m.node.name == body[0].tag), None)
                    if said is not None and any(toks[j].text.lower() in ("repeatedly", "keeps", "keep") for j in range(max(0, said - 3), said)):
                        moves = set()
                    while len(body) > 1 and body[0].tag in moves and not body[0].children:
                        body = body[1:]  # "drive to "X" and drop bikes until ...": the robot goes there once
                    loop = Node("RetryUntilSuccessful", {"num_attempts": G.count_value(n) if (cue and retry) else "-1"},
                                [seq(body + others + cms[:1])])
                    del cur[len(cur) - len(body):]
                    cur.append(loop)
                    if mode == "main":
                        open_from = len(cur)
                    continue
            if mode == "recovery":
                rec_text += " " + t
            cur = br[mode]
            cap = _CAP.search(t)
            loop = cur[-1] if cur else (self.items[-1] if mode == "main" and self.items else None)
            if cap and loop is not None and loop.tag == "RetryUntilSuccessful" and loop.attrs.get("num_attempts") == "-1" \
                    and all(m.node.name in _tags([loop]) or toks[m.start].text.lower() == cap.group().split()[-1].lower()
                            for m in sg.mentions):  # "at most 3 checks": the cap's noun is no step
                # "... until the shelf is fronted, giving up after at most 5 pulls and moving on": the loop's cap
                loop.attrs["num_attempts"] = G.count_value(cap.group(1))
                if _GIVE_UP.search(t):
                    host = cur if cur else self.items
                    host[-1] = Node("ForceSuccess", {}, [loop])
                continue
            if mode == "then" and (_REDO_WORDS.search(t) or (si and _REDO_WORDS.search(segs[si - 1].text))) and cue and retry:
                redo = n
            if cue:
                if mode == "recovery" and not new and retry and not br["recovery"] and (failing or fail_words) and _RETRIED.search(
                        " ".join(x.text for x in segs[max(0, si - 1):si + 1])):
                    rec_retry = n  # "should the scan fail, it is retried, with at most 3 attempts": no recovery, a retry
                    continue
                if mode == "recovery" and not new and (_AGAIN.search(t) or (si and _AGAIN.search(segs[si - 1].text))):
                    again = n  # "..., then try again, at most 4 attempts"
                    continue
                if retry and new and re.search(r"(?:\band\b|\+|&)\s*(?:re-?)?(?:confirm|check|verify|test|inspect)", t, re.I):
                    # "the grip-and-check step may be attempted up to 3 times": "check" is the check made, no step
                    new = [x for x in new if x.tag in _tags(cur + self.items)] or new
                refs = bool(new) and ((not retry and bool(_REF.search(t))) or all(x.tag in _tags(cur + self.items) and not x.attrs for x in new))
                # "allowing at most 2 tries per measurement": the step the tail names is the one retried
                tail = _CUE_TAIL.match(t, cue.end())
                named = [stem(tail.group().split()[-1])] if tail else \
                    [toks[i].stem for i in sg.toks if toks[i].kind == "word" and len(toks[i].stem) >= 3
                     and toks[i].text.lower() not in _STOP]  # "retry the laying step 2 times"
                if retry and named and not new:
                    hit = next((k for k in range(len(cur) - 1, -1, -1) if not cur[k].children and
                                any(same_word(x, stem(w)) for x in named for w in name_words(cur[k].tag))), None)
                    if hit is not None:
                        cur[hit] = self._wrap([cur[hit]], True, n)
                        continue
                    if not cur and mode == "main" and self._wrap_named(self.items, named, n):
                        continue  # "tensioning can slip so give it up to 3 tries": that step, at every stop
                if new and not refs:
                    at = _cue_token(toks, sg, cue)
                    before = [m for m in sg.mentions if m.start < at]
                    if len(sg.mentions) > 1 and before:
                        # "spray 50 ml of cleaner and wipe the pane 2 times": the pane is wiped twice
                        k = sum(len(assign(m.node, toks, m.values)) for m in before[:-1])
                        kk = k + len(assign(before[-1].node, toks, before[-1].values))
                        new = new[:k] + [self._wrap(new[k:kk], retry, n)] + new[kk:]
                        last[mode] = len(cur)
                        cur.extend(new)
                        continue
                    last[mode] = len(cur)
                    cur.append(self._wrap(new, retry, n))
                    continue
                if retry and new and refs and all(not x.children for x in new):
                    # "tensioning can slip so give it up to 3 tries": the step it names, wherever the job has it
                    tags = {x.tag for x in new}
                    both = bool(re.search(r"(?:\band\b|\+|&)\s*(?:re-?)?(?:confirm|check|verify|test|inspect)", t, re.I))
                    if self._wrap_tags(cur if _tags(cur) & tags else self.items, tags, n, both):
                        continue
                # the cue is about what came before: the last segment's items, or (its own sentence) the job so far
                if cur:
                    frm = last[mode] if retry else (open_from if mode == "main" else last[mode])
                    grp = cur[frm:] or cur[-1:]
                    if retry and mode == "main" and not self.items[start:] and all(
                            not x.children and not x.attrs and x.tag in _tags(self.items) for x in grp) \
                            and self._wrap_tags(self.items, {x.tag for x in grp}, n):
                        del cur[len(cur) - len(grp):]  # "swapping can jam, so give it up to 2 tries": the steps made
                        continue
                    del cur[len(cur) - len(grp):]
                elif mode == "main" and self.items:
                    frm = self.first_done if not retry else len(self.items) - 1
                    grp = self.items[frm:]
                    del self.items[frm:]
                    start = len(self.items)
                else:
                    grp = []
                    if mode == "main" and not retry and not self.items and si == len(segs) - 1 or (
                            mode == "main" and not retry and not self.items and not any(x.mentions for x in segs)):
                        self.job_repeat = (False, n)  # "patrol the museum for 3 full rounds. In each round ...": all of it
                if grp:
                    last[mode] = len(cur)
                    cur.append(self._wrap(grp, retry, n))
                    if mode == "main":
                        open_from = len(cur)
                continue
            if new and _KEEP_REF.search(t) and all(not x.children and not x.attrs and x.tag in _tags(cur) for x in new):
                continue  # "keep doing the wait-and-check": the steps just written, no new ones
            if new:
                if mode == "main" and _PER_STOP.search(t) and not _EACH.match(t):
                    for x in new:
                        x.per_stop = x.tag not in {nd.name for _p, nd, _v in sg.ellipsis.values()}
                last[mode] = len(cur) + _before_keep(toks, sg, ms, new)
                cur.extend(new)
        if rec_branch is not None and br["recovery"]:
            host = br[rec_branch]
            hits = _naming(host, fail_words, failing)
            if hits:  # the failing steps of that branch, and what follows them there
                host[hits[0]:] = [self._recover(host[hits[0]:], br["recovery"], again)]
                br["recovery"] = []
        if cond is not None and redo is not None and not br["else"] and not chain:
            if self._redo_until_check(cond, br, redo, start):
                cond = None
        for bname, (r, bn, at) in branch_lead.items():
            if br[bname][at:]:
                br[bname][at:] = [self._wrap(br[bname][at:], r, bn)]
        sent = self._per_stop(br["main"])
        if guard is not None and wait_loop is not None and br["else"]:
            sent.append(Node("RetryUntilSuccessful", {"num_attempts": wait_loop}, [
                Node("Fallback", {}, [guard, Node("ForceFailure", {}, [seq(br["else"])])])]))
        elif guard is not None:
            sent.append(Node("Fallback", {}, [guard, seq(br["else"])]) if br["else"] else guard)
        if cond is not None and wait_loop is not None and not br["else"] and not chain and br["then"]:
            # the check again and again, the wait between: done once it no longer asks for the wait
            sent.append(Node("RetryUntilSuccessful", {"num_attempts": wait_loop}, [
                Node("Fallback", {}, [_negate(cond), Node("ForceFailure", {}, [seq(br["then"])])])]))
            cond = None
        if cond is not None:
            _there(br["else"], self.byname)
            for c0, t0 in reversed(chain + [(cond, br["then"])]):
                self._then_takes(c0, t0)
                _there(t0, self.byname)
                if br["else"] or else_seen:
                    node = Node("IfThenElse", {}, [c0, seq(t0) if t0 else Node("AlwaysSuccess"),
                                                   seq(br["else"]) if br["else"] else Node("AlwaysSuccess")])
                elif t0:
                    node = Node("Fallback", {}, [_negate(c0), seq(t0)])
                elif _SKIP.search(" ".join(sg.text for sg in segs)) and c0 is cond and not chain:
                    node = None  # "if theres no hole just go on to the next segment": nothing to do
                else:
                    node = c0
                br["else"], else_seen = ([node] if node is not None else []), True
            if br["else"]:
                sent.append(br["else"][0])
        sent += br["after"]  # "in both cases set it down": after the choice
        if until_cond is not None:  # "loop until C: A, B, and check D; if not D, E": the choice is in the loop too
            body = sent[until_from:]
            sent = sent[:until_from] + [Node("RetryUntilSuccessful", {"num_attempts": "-1"}, [seq(body + [until_cond])])]
        if lead is not None and sent:
            sent = [self._wrap(sent, lead[0], lead[1])]
        sent = self._poll(sent, " ".join(sg.text for sg in segs))
        sent = self._timeout(sent, segs, toks)
        sent += later_steps
        if before_each is not None and sent:
            if self._insert_before(before_each.group(1), sent):
                sent = []
        if loop_each and sent:
            loop = next((x for x in reversed(self.items) if x.tag in ("Repeat", "RetryUntilSuccessful")), None)
            if loop is not None:
                kids = seq(loop.children).children if loop.children[0].tag == "Sequence" else list(loop.children)
                waits = self.wait_names
                if re.match(r"^(?:then\s+)?(?:at\s+)?(?:the\s+)?(?:start|beginning)\s+of\b", first, re.I):
                    # "Start of every round: is the battery at least 25 %?": before the round's other steps
                    at = getattr(loop, "front", 0)
                    kids = kids[:at] + sent + kids[at:]
                    loop.front = at + len(sent)
                elif loop.attrs.get("num_attempts") == "-1" and kids and _cond_leaf(kids[-1], self.nodes):
                    kids = kids[:-1] + sent + kids[-1:]  # "keep going until C. each round: ...": C ends each round
                elif kids and kids[-1].tag in waits and not kids[-1].children:
                    kids = kids[:-1] + sent + kids[-1:]  # "three rounds, waiting 45 minutes after each": the wait ends it
                else:
                    kids = kids + sent
                loop.children = [seq(kids)]
                sent = []
        if each is not None and not sent and self.block is None and (
                re.search(r"\b(?:below|following)\b", first) or (toks and toks[-1].text == ":")):
            # "for each trellis below, in this order:" / "// for shelves "QA-76" then "QA-78":" and the steps in the
            # sentences after it
            npend = len(self.pending_values)
            if stops:
                self.pending_values.append(stops)
            self.block = (each.group(1) or each.group(2), len(self.items), npend)
        elif each is not None:
            sent = self._each(each.group(1) or each.group(2), sent, stops)
            self.each_open = any(x.stop for x in sent + self.items)
            self.each_noun = stem(each.group(1) or each.group(2) or "")
        rec = br["recovery"]
        if rec and fail_retry is not None and failing and not any(
                x.tag == "RetryUntilSuccessful" and _tags([x]) & failing for x in _walk(self.items + sent)):
            for host in (sent, self.items):
                if self._wrap_tags(host, failing, fail_retry):
                    break
        if not rec and rec_scope is not None and rec_retry is None and again is None and _SKIP.search(rec_text):
            # "if anything goes wrong in the milk part just skip it": the failing steps may fail, the job goes on
            for host in (sent, self.items):
                hits = _naming(host, fail_words, failing)
                if hits:
                    host[hits[0]:hits[-1] + 1] = [Node("ForceSuccess", {}, [seq(host[hits[0]:hits[-1] + 1])])]
                    break
            else:
                if rec_scope == "sentence" and sent:
                    sent = [Node("ForceSuccess", {}, [seq(sent)])]
        if rec_retry is not None and not rec:
            for host in (self.items, sent):
                if (failing and self._wrap_tags(host, failing, rec_retry)) or \
                        (not failing and self._wrap_named(host, fail_words, rec_retry)):
                    break
        whole = " ".join(sg.text for sg in segs)
        rest = not _CARRY_ON.search(whole) or bool(re.search(r"\bthe next\b", whole, re.I))
        if rec and not rest:
            # "... and carries on with the seat wiping": the steps it carries on with are no part of the recovery
            rec = [x for x in rec if x.tag not in _tags(self.items + sent) or x.tag in failing] or rec
        if rec and rec_scope == "job" and _NEXT_ONE.search(whole) and (
                self._recover_each(self.items, failing, rec, rest) | self._recover_each(sent, failing, rec, rest)):
            rec = []  # "if dispensing fails at a pen, sound the alarm and move on to the next pen": per stop
        if rec:
            if rec_scope == "sentence" and sent:
                sent = [self._recover(sent, rec, again)]
            else:
                job = self.items + sent
                # "Should the scan fail, ...": the recovery covers the failing step and what follows it
                hits = [k for k, x in enumerate(job) if any(v in lf.attrs.values() for lf in _leaves([x]) for v in fail_vals)] \
                    if fail_vals else []
                if len(hits) != 1:
                    hits = [k for k, x in enumerate(job) if _tags([x]) & failing] if failing else []
                k = hits[0] if len(hits) == 1 else 0  # a step done at every stop: the whole job
                keep, job = job[:k], job[k:]
                self.items, start, self.first_done = [], 0, 0
                sent = keep + ([self._recover(job, rec, again)] if job else rec)
        self.items[start:] = self.items[start:] + sent
        if is_first:
            self.first_done = len(self.items)
        self.last_sent = list(sent)
        if self.step is not None:
            self.steps.setdefault(self.step, []).extend(sent)

    def _poll(self, sent: list[Node], text: str) -> list[Node]:
        """ "waits for the incubation to finish, checking every 60 seconds whether that plate is done", "poll
        "is_drone_landed" every 1000 ms", "wait until its job is done (check every 30 s)": the check again and again,
        the palette's wait between (the period on its port), until the check holds; "at most 40 polls" caps it."""
        ev = _EVERY.search(text)
        waits = self.timed_waits
        if ev is None or not waits:
            return sent
        ms_unit = ev.group(2).lower() in ("ms", "msec") or ev.group(2).lower().startswith("milli")
        # "every 200 ms" with WaitSec and WaitMs: the wait whose port counts in the period's unit
        wait = min(waits, key=lambda n: not any(_in_ms(p) == ms_unit for p in n.ports if _port_kind(p) in ("int", "real")))
        wait_tags = {w.name for w in waits}
        at, cond = None, None
        conds = [x for x in sent if _cond_leaf(x, self.nodes) and not x.children]
        for k, x in enumerate(sent):
            if _cond_leaf(x, self.nodes) and not x.children and (x.attrs or not any(
                    c.attrs and c.tag == x.tag for c in conds)):  # "wait for the oven: check whether oven "B" is ready"
                at, cond = k, x
            elif x.tag == "RetryUntilSuccessful" and _leaves([x]) and _cond_leaf(_leaves([x])[-1], self.nodes) and all(
                    lf.tag in wait_tags | {_leaves([x])[-1].tag} for lf in _leaves([x])):
                at, cond = k, _leaves([x])[-1]  # "wait until C" made a loop of the check alone: the poll is that loop
            if cond is not None:
                break
        if cond is None:
            return sent
        if re.search(r"\b(?:while|as long as)\b", text, re.I) and not re.search(r"\buntil\b", text, re.I):
            cond = _negate(cond)  # "keep milking while the flow is above 0.2, checking every 10 s": until it is not
        port = next(p for p in wait.ports if _port_kind(p) in ("int", "real"))
        val = _seconds(float(ev.group(1)), ev.group(2)) * (1000 if _in_ms(port) else 1)
        val_s = str(int(val)) if float(val).is_integer() and (_port_kind(port) == "int" or "." not in ev.group(1)) else str(val)
        cap = _POLL_CAP.search(text)
        loop = Node("RetryUntilSuccessful", {"num_attempts": G.count_value(cap.group(1)) if cap else "-1"}, [
            Node("Fallback", {}, [cond, Node("ForceFailure", {}, [Node(wait.name, {port.name: val_s})])])])
        self.used.add(wait.name)
        rest = [x for k, x in enumerate(sent) if k != at and not (x.tag in wait_tags and not x.children)
                and not (x.tag == cond.tag and not x.children and k < at)]  # the same check said before: one poll
        return rest[:at] + [loop] + rest[at:] if at <= len(rest) else rest + [loop]

    def _wait_leaf(self, m) -> list[Node]:
        """The palette's wait step for a duration written alone ("-> 90 s ->", "another 90 s")."""
        waits = self.timed_waits
        if not waits:
            return []
        port = next(p for p in waits[0].ports if _port_kind(p) in ("int", "real"))
        val = _seconds(float(m.group(1)), m.group(2)) * (1000 if _in_ms(port) else 1)
        self.used.add(waits[0].name)
        return [Node(waits[0].name, {port.name: str(int(val)) if float(val).is_integer() else str(val)})]

    def _timeout(self, sent: list[Node], segs: list[Seg], toks: list[Tok]) -> list[Node]:
        """ "give up after 5 minutes overall (hard timeout)", "the whole lane pass has a hard limit of 20 minutes":
        Timeout(msec) around the sentence's wait loop, else its steps; a clause of no step of its own limits the
        steps before that its nouns name ("lane" → the CrawlLane steps), else the sentence before's. "whether it
        completes or the time runs out, ...": the limit ends that part without failing the job."""
        text = " ".join(sg.text for sg in segs)
        tm = _TIMEOUT.search(text)
        if tm is None:
            return sent
        attrs = {"msec": str(int(_seconds(float(tm.group(1)), tm.group(2)) * 1000))}
        sg = next((x for x in segs if _TIMEOUT.search(x.text)), None)
        if sg is not None and all(m.node.name in _tags(self.items) for m in sg.mentions) and self.items:
            # "The whole lane sweep has a hard limit of 10 minutes": a clause naming steps made before
            nouns = {toks[i].stem for i in sg.toks if toks[i].kind == "word" and toks[i].text.lower() not in _STOP
                     and len(toks[i].stem) >= 3}
            hits = _naming(self.items, nouns)
            if hits:
                lim = Node("Timeout", attrs, [seq(self.items[hits[0]:hits[-1] + 1])])
                if re.search(r"\bwhether\b.*\bor\b|\beither way\b|\bin both cases\b|\bregardless\b|\bruns? out\b", text, re.I):
                    lim = Node("ForceSuccess", {}, [lim])
                self.items[hits[0]:hits[-1] + 1] = [lim]
                return sent
        loop = next((k for k, x in enumerate(sent) if x.tag == "RetryUntilSuccessful"), None)
        if loop is not None and _WAIT.search(text):
            sent[loop] = Node("Timeout", attrs, [sent[loop]])  # "wait for a drone to land, ... give up after 5 minutes"
            return sent
        if sent:
            return [Node("Timeout", attrs, [seq(sent)])]
        last = self.last_sent
        if last and self.items[-len(last):] == last:
            del self.items[-len(last):]
            self.items.append(Node("Timeout", attrs, [seq(last)]))
        return sent

    def _caps_values(self, toks: list[Tok]) -> list[Tok]:
        """A name in capitals after the noun of a port or a place ("the barcode station BCR", "gate EXIT") is a
        value; elsewhere capitals are words ("RTL, then land", "a UT reading", "the next ELISA plate")."""
        for k, t in enumerate(toks):
            if t.kind == "word" and len(t.text) >= 2 and t.text.isupper() and t.text.isalpha() and \
                    k and toks[k - 1].kind == "word" and toks[k - 1].stem in self.value_nouns:
                toks[k] = Tok("quoted", t.text)
        return toks

    def _named_before(self, toks: list[Tok], segs: list[Seg]) -> None:
        """A place named by a word of a name quoted before ("gather trolleys at "Gate B12" ... drives to the gate
        with "navigate_to""): that name, on the step of that segment that takes a name and was given none."""
        for i, t in enumerate(toks):
            if t.kind == "quoted" and t.text.lower() not in self.names and " " in t.text.strip():
                self.quoted_names.append(t.text)
        for sg in segs:
            free = [m for m in sg.mentions if not m.values and m.node.category == "Action"
                    and any(_port_kind(p) == "string" for p in m.node.ports)]
            if not free:
                continue
            for k in sg.toks:
                if not (k >= 2 and toks[k].kind == "word" and toks[k - 1].text.lower() == "the"
                        and toks[k - 2].text.lower() in ("to", "at", "from", "into", "toward", "towards", "near", "by")):
                    continue
                hits = {q for q in self.quoted_names if any(stem(w) == toks[k].stem for w in re.findall(r"[A-Za-z]{3,}", q))}
                if len(hits) != 1:
                    continue
                toks.append(Tok("quoted", next(iter(hits))))
                m = min(free, key=lambda m: abs(m.start - k))
                m.values.append(len(toks) - 1)
                free.remove(m)
                if not free:
                    break

    def _plain_values(self, toks: list[Tok], segs: list[Seg]) -> None:
        """A value written as a plain word before its port's name ("pull out the lower rack" → rack="lower", "the
        left side" → side="left"), on a step of that segment whose name port was given no value."""
        for sg in segs:
            for m in sg.mentions:
                if m.values or m.node.category != "Action":
                    continue
                ports = {stem(name_words(p.name)[-1]): p for p in m.node.ports if _port_kind(p) == "string" and name_words(p.name)}
                for k in sg.toks:
                    p = ports.get(toks[k].stem) if toks[k].kind == "word" else None
                    if p is None or k < 2 or toks[k - 1].kind != "word" or toks[k - 2].text.lower() not in ("the", "a", "an"):
                        continue
                    w = toks[k - 1].text.lower()
                    if w in _STOP or w in _NOT_VALUES or w.endswith("est") or len(w) < 2 or any(
                            same_word(toks[k - 1].stem, x) for n in self.nodes for x in n.words):
                        continue
                    toks.append(Tok("quoted", w))
                    m.values.append(len(toks) - 1)
                    break

    def _redo(self, text: str) -> bool:
        """ "do the same at "Union Square"", "repeat (1)-(2) for row 4 and then for row 5": the steps named (by
        their numbers, else the sentence before) again, once per value given, the value in place of the one
        they had."""
        m = _REDO.search(text)
        if m is None or _REPEAT.search(text):
            return False  # "do steps 1-4 five times": a repeat of what came before
        lo = m.group(1) or m.group(3)
        if lo:
            lo = int(lo)
            hi = int(m.group(2) or m.group(4) or lo)
            src = [x for k in range(lo, hi + 1) for x in self.steps.get(str(k), [])]
        else:
            src = self.last_sent
        if not src:
            return False
        toks = tokens(text[m.end():])
        vals = [i for i, t in enumerate(toks) if t.kind in ("quoted", "number", "tuple") and t.text.lower() not in self.names]
        if len({toks[i].kind for i in vals}) > 1:
            # "then same deal at the switchgear at (20.0, 3.5), target "SG-A", max 60 C": values of several kinds
            # are one stop's values, one copy with them all
            one: list[Node] | None = _copy(src)
            for i in vals:
                one = _with_value(one, toks, i, self.byname) or one
            made = [one]
        else:
            made = [_copy(src)] if not vals else [_with_value(_copy(src), toks, i, self.byname) for i in vals]
        made = [x for x in made if x is not None]
        for items in made:
            self.items.extend(items)
        self.last_sent = [x for items in made for x in items]
        if self.step is not None:
            self.steps.setdefault(self.step, []).extend(self.last_sent)
        return bool(made)

    def _repeats(self, text: str):
        """The repeat cues of the text; "3 cycles" is a value where a palette port is named "cycles"."""
        for mm in _REPEAT.finditer(text):
            words = mm.group().split()
            if len(words) == 2 and stem(words[1]) in self.repeat_ports:
                continue
            yield mm

    def _in_last_loop(self, noun: str | None) -> bool:
        """ "keeps advancing in segments of 500 m until ...; after each segment it checks ...": the noun names a
        step of the loop that ends the job so far (and no list of stops is open)."""
        if not noun or not self.items or any(x.stop for x in self.items):
            return False
        loop = self.items[-1]
        if loop.tag not in ("Repeat", "RetryUntilSuccessful"):
            return False
        s = stem(noun)
        if s in _LOOP_STEPS:
            return True  # "after each step", "after every pass"
        byname = self.byname
        return any(lf.tag in byname and any(same_word(s, w) for w in byname[lf.tag].words) for lf in _leaves([loop]))

    def _else_targets(self) -> list[tuple[list[Node], Node | None]]:
        """The choices an "Otherwise, ..." sentence ends: the last step of each stop of a list made just before,
        else the job's last step: a Fallback(Inverter(C), A), or an IfThenElse with nothing to do otherwise."""
        def open_choice(x: Node) -> bool:
            return (x.tag == "Fallback" and len(x.children) == 2 and x.children[0].tag == "Inverter") or \
                (x.tag == "IfThenElse" and len(x.children) == 3 and x.children[2].tag == "AlwaysSuccess")
        groups = [x for x in self.items if x.stop]
        if len(groups) >= 2 and all(g.children and open_choice(g.children[-1]) for g in groups):
            return [(g.children, g) for g in groups]
        if self.items and open_choice(self.items[-1]):
            return [(self.items, None)]
        return []

    def _then_takes(self, c0: Node, then: list[Node]) -> None:
        """ "if slot "R12-B" is free, drive there": the condition's value goes to the branch's steps that have a
        port of that name, and to a bare move (its place)."""
        inner = c0.children[0] if c0.tag == "Inverter" and c0.children else c0
        if not inner.attrs:
            return
        byname = self.byname
        moves = self.moves
        for lf in _top_leaves(then):
            nd = byname.get(lf.tag)
            if nd is None:
                continue
            for pn, pv in inner.attrs.items():
                if pn not in lf.attrs and any(p.name == pn for p in nd.ports):
                    lf.attrs[pn] = pv
            if not lf.attrs and lf.tag in moves:
                tok = Tok("number" if re.fullmatch(r"-?\d+(?:\.\d+)?", next(iter(inner.attrs.values()))) else "quoted",
                          next(iter(inner.attrs.values())))
                p = next((p for p in nd.ports if _fits(p, tok) and _same_kind(p, tok)), None)
                if p is not None:
                    lf.attrs[p.name] = tok.text

    def _redo_until_check(self, cond: Node, br: dict, n: str, start: int) -> bool:
        """ "A, then B followed by check C; if not C, redo B + check, at most 3 tries": RetryUntilSuccessful(3)
        over the steps from the first one the branch names (B) through the check, in place; no choice."""
        inner = cond.children[0] if cond.tag == "Inverter" and cond.children else cond
        name = inner.tag
        named = {lf.tag for lf in _leaves(br["then"])}
        if not any(x.tag == name for x in br["main"] + self.items):
            (br["main"] if br["main"] else self.items).append(inner)  # the check the "if" took from the job
        for host in (br["main"], self.items):
            ci = next((k for k in range(len(host) - 1, -1, -1) if host[k].tag == name and not host[k].children), None)
            if ci is None:
                continue
            j = ci
            for k in range(ci - 1, -1, -1):
                if host[k].tag in named:
                    j = k
            host[j:ci + 1] = [self._wrap(host[j:ci + 1], True, n)]
            br["then"] = []
            return True
        return False

    def _seg_leaves(self, toks, sg: Seg, ms: list[Mention] | None = None) -> list[Node]:
        """The segment's leaves in the order of the words: its mentions, and the steps it writes again with
        new values (in the order those steps came first)."""
        parts = [((1, m.start), self.leaves(toks, [m])) for m in (sg.mentions if ms is None else ms)] + \
            [((0,) + pos, [Node(nd.name, {**self._base(sg, nd.name, toks), **a}) for a in assign(nd, toks, vs)])
             for pos, nd, vs in sg.ellipsis.values()]
        out = [x for _, xs in sorted(parts, key=lambda p: p[0]) for x in xs]
        if re.search(r"\b(?:again|once more)\b", sg.text, re.I) and not re.search(r"\b(?:check|look|test|ask)\w*\s+again\b", sg.text, re.I):
            for x in out:
                x.again = True
        return out

    @staticmethod
    def _base(sg: Seg, name: str, toks: list[Tok]) -> dict:
        """ "aspirate 5 uL from wells "A1", "A2" and "A3"": a step written again keeps the values it had."""
        m = sg.bases.get(name)
        return dict(assign(m.node, toks, m.values)[0]) if m is not None and m.values else {}

    def _per_stop(self, sent: list[Node]) -> list[Node]:
        """ "plow to (0, 0), then (25, 0), dropping salt at each stop": the step after every stop of the list."""
        ps = [x for x in sent if x.per_stop]
        if not ps:
            return sent
        rest = [x for x in sent if not x.per_stop]
        for x in ps:
            x.per_stop = False
        for k in range(len(rest) - 1, -1, -1):
            run = _run_of_same(rest, k)
            if len(run) >= 2:
                groups = [Node("Sequence", {}, [rest[j]] + _copy(ps), stop=True) for j in run]
                return rest[:run[0]] + groups + rest[run[-1] + 1:]
        return sent

    def _recover(self, job: list[Node], rec: list[Node], again: str | None) -> Node:
        """Fallback(the job, the recovery); "then try again, at most N attempts": the recovery fails so that
        the retry around them ticks the job again."""
        if again is None:
            return Node("Fallback", {}, [seq(job), seq(rec)])
        return Node("RetryUntilSuccessful", {"num_attempts": G.count_value(again)},
                    [Node("Fallback", {}, [seq(job), Node("ForceFailure", {}, [seq(rec)])])])

    def _value_condition(self, toks, sg: Seg) -> list[Node]:
        """ "If it is "red", ...": the one palette condition that takes the clause's value, with it."""
        vals = [i for i in sg.toks if toks[i].kind in ("quoted", "number") and toks[i].text.lower() not in self.names]
        if not vals:
            return []
        def timed(n, i):  # "if not wait 2 sec": a duration goes to no condition but one whose port is a time
            return i + 1 < len(toks) and toks[i + 1].text.lower() in _TIME_UNITS and not any(
                re.search(r"sec|time|dur|ms|min|wait|delay|age", p.name, re.I) for p in n.ports)
        fits = [n for n in self.nodes if n.category == "Condition" and n.name not in self.used
                and any(_takes(n, toks[i]) and not timed(n, i) for i in vals)]
        if len(fits) != 1:
            return []
        self.used.add(fits[0].name)
        return [Node(fits[0].name, assign(fits[0], toks, vals)[0])]

    def _insert_before(self, noun: str, guard: list[Node]) -> bool:
        """ "Before each move, check C, otherwise A": the guard before every leaf the noun names (a move:
        the palette's moving actions)."""
        s = stem(noun)
        names = {n.name for n in self.nodes if n.category == "Action" and
                 (any(same_word(s, w) for w in n.words) or (s in _SYN.get("go", ()) and n.verb in _SYN.get("go", ())))}
        hit = False

        def walk(items: list[Node]) -> list[Node]:
            nonlocal hit
            out = []
            for it in items:
                if it.tag in names and not it.children:
                    hit = True
                    out.append(seq([Node(g.tag, dict(g.attrs), list(g.children)) for g in guard] + [it]))
                else:
                    it.children = walk(it.children)
                    out.append(it)
            return out
        self.items = walk(self.items)
        return hit

    def _wrap(self, grp: list[Node], retry: bool, n: str) -> Node:
        if retry:
            return Node("RetryUntilSuccessful", {"num_attempts": G.count_value(n)}, [seq(grp)])
        return Node("Repeat", {"num_cycles": G.count_value(n)}, [seq(grp)])

    def _each(self, noun: str | None, body: list[Node], stops=None) -> list[Node]:
        """ "At each X, body": the body once per stop: the stops listed in the sentence itself, else the list
        of the sentence before (a node written once per value, or values that named no node). The stop's
        value goes to the body's first leaf that takes it ("drive there"), else to a stop node before it."""
        if stops is None:
            groups = [x for x in self.items if x.stop]
            if len(groups) >= 2:  # the stops an earlier sentence made: their steps get this body too
                for g in groups:
                    b = _copy(body)
                    last = g.children[-1] if g.children else None
                    choice = b[0] if b and b[0].tag in ("IfThenElse", "Fallback") and b[0].children else None
                    if choice is not None and last is not None and not last.children and _cond_leaf(last, self.nodes):
                        c0 = choice.children[0]
                        inner = c0.children[0] if c0.tag == "Inverter" and c0.children else c0
                        if inner.tag == last.tag and not inner.children:
                            g.children.pop()  # the stop's own check (its values) is the choice's condition
                            if inner is c0:
                                choice.children[0] = last
                            else:
                                c0.children[0] = last
                    g.children += b
                    first = _leaves(g.children[:1])
                    if first and first[0].attrs:
                        self._fit_stop(g.children, dict(first[0].attrs), groups.index(g), len(groups))
                return []
            for k in range(len(self.items) - 1, -1, -1):
                run = _run_of_same(self.items, k)
                if len(run) >= 2:
                    leaves = [self.items[j] for j in run]
                    del self.items[run[0]:run[-1] + 1]
                    recs = self.pending_values.pop() if (self.pending_values and len(self.pending_values[-1]) > 2
                                                         and len(self.pending_values[-1][1]) == len(leaves)) else None
                    self._drop_named_again(body, keep=leaves)
                    out = []
                    for k, st in enumerate(leaves):
                        b = _copy(body)
                        same = next((x for x in b if x.tag == st.tag and not x.children), None)
                        if same is not None:  # "Rooms ...: at each one, go to the room, ...": that leaf is the stop
                            same.attrs = {**same.attrs, **st.attrs}
                        else:
                            b = [st] + b
                        if recs is not None:  # "... : 12 sets on 4B, 8 sets on 5A and 15 sets on 6C"
                            self._fill_record(b, recs[0], [recs[1][k]] + recs[2].get(recs[1][k], []))
                        self._fit_stop(b, st.attrs, k, len(leaves))
                        out.append(_stop_group(b))
                    return out
            if self.pending_values:
                stops = self.pending_values.pop()
                self._drop_named_again(body)
        if stops is None:
            return body
        ptoks, vals = stops[0], stops[1]
        extras = stops[2] if len(stops) > 2 else {}
        if extras:
            return [self._record_stop(body, ptoks, [v] + extras.get(v, []), k, len(vals)) for k, v in enumerate(vals)]
        tok = ptoks[vals[0]]
        s = stem(noun) if noun else ""
        byname = self.byname
        inside = [lf for lf in _top_leaves(body) if lf.tag in byname and _takes(byname[lf.tag], tok)]
        inside.sort(key=lambda lf: (not any(same_word(s, w) for w in byname[lf.tag].words),
                                    byname[lf.tag].verb not in _SYN.get("go", ()), bool(lf.attrs)))
        if inside:
            target = inside[0]
            out = []
            first = assign(byname[target.tag], ptoks, [vals[0]])[0]
            for k, v in enumerate(vals):
                b = _copy(body)
                lf = next(x for x in _leaves(b) if x.tag == target.tag and x.attrs == target.attrs)
                # the first stop's port for every stop (a later value has no words of its own around it)
                given = {pn: ptoks[v].text for pn in first} if len(first) == 1 and ptoks[v].kind != "tuple" \
                    else assign(byname[target.tag], ptoks, [v])[0]
                lf.attrs = _stop_wins(byname[target.tag], lf.attrs, given)
                self._fit_stop(b, given, k, len(vals))
                out.append(_stop_group(b))
            return out
        node = self._stop_node(noun, tok)
        if node is None:
            return body
        self.used.add(node.name)
        out = []
        for k, v in enumerate(vals):
            given = assign(node, ptoks, [v])[0]
            b = [Node(node.name, given)] + _copy(body)
            self._fit_stop(b, given, k, len(vals))
            out.append(_stop_group(b))
        return out

    def _recover_each(self, items: list[Node], tags: set[str], rec: list[Node], rest: bool = True) -> bool:
        """The recovery after each failing step the clause names (else after each stop of the list), with that
        step's values (and its stop's) where the recovery's steps have such ports ("puts that tray back").
        ``rest``: the failing step and the rest of its stop ("... and move on to the next one"), else the failing
        step alone ("... and carries on with the seat wiping")."""
        def fit(x: Node, stop: Node | None = None) -> Node:
            r = _copy(rec)
            given = dict(_leaves([x])[0].attrs) if _leaves([x]) else {}
            if stop is not None and _leaves([stop]):
                given = {**_leaves([stop])[0].attrs, **given}
            self._fit_stop(r, given, 0, 1)
            return Node("Fallback", {}, [x, seq(r)])
        hit = False
        if not tags:
            for k, it in enumerate(items):
                if it.stop:
                    items[k] = fit(it)
                    hit = True
            return hit
        for k, it in enumerate(items):
            at = next((j for j, c in enumerate(it.children) if _tags([c]) & tags), None) if it.stop else None
            if at is not None:
                # "plug in (up to 3 tries), then charge ...; if plugging still fails, notify the owner and move on":
                # the failing step and the rest of its stop, then the recovery
                end = len(it.children) if rest else at + 1
                it.children[at:end] = [fit(seq(it.children[at:end]), it)]
                hit = True
            elif it.children and it.tag != "Fallback":
                hit = self._recover_each(it.children, tags, rec, rest) or hit
            elif not it.children and it.tag in tags:
                items[k] = fit(it)
                hit = True
        return hit

    def _wrap_tags(self, items: list[Node], tags: set[str], n: str, and_check: bool = False) -> bool:
        """Each leaf of those tags in a RetryUntilSuccessful(n); ``and_check`` ("the attach-and-confirm step"): with
        the check right after it."""
        hit = False
        for k, it in enumerate(items):
            if it.children:
                if it.tag != "RetryUntilSuccessful":
                    hit = self._wrap_tags(it.children, tags, n, and_check) or hit
            elif it.tag in tags:
                if and_check and k + 1 < len(items) and _cond_leaf(items[k + 1], self.nodes):
                    items[k:k + 2] = [self._wrap(items[k:k + 2], True, n)]
                else:
                    items[k] = self._wrap([it], True, n)
                hit = True
        return hit

    def _wrap_named(self, items: list[Node], named: list[str], n: str) -> bool:
        """Every leaf of the job so far whose ID has one of the named words, each in a RetryUntilSuccessful(n)."""
        hit = False
        for k, it in enumerate(items):
            if it.children:
                if it.tag != "RetryUntilSuccessful":
                    hit = self._wrap_named(it.children, named, n) or hit
            elif any(same_word(x, stem(w)) for x in named for w in name_words(it.tag) if len(w) >= 4):
                items[k] = self._wrap([it], True, n)
                hit = True
        return hit

    def _record_stop(self, body: list[Node], toks: list[Tok], rec: list[int], k: int, n: int) -> Node:
        """One stop of a list of records ("P1" gets 120 kg): each value to the free port of a step of the body that
        its words name best (then the step order)."""
        b = _copy(body)
        given = self._fill_record(b, toks, rec)
        self._fit_stop(b, given, k, n)
        return _stop_group(b)

    def _fill_record(self, b: list[Node], toks: list[Tok], rec: list[int]) -> dict:
        byname = self.byname
        given: dict = {}
        order = sorted(rec, key=lambda i: -max((_affinity(p, _context(toks, i)) for lf in _leaves(b)
                                               for p in (byname[lf.tag].ports if lf.tag in byname else [])), default=0))
        for i in order:
            best = None
            for o, lf in enumerate(_leaves(b)):
                nd = byname.get(lf.tag)
                for p in nd.ports if nd else []:
                    if p.name in lf.attrs or p.name in given or not _fits(p, toks[i]):
                        continue
                    key = (-_affinity(p, _context(toks, i)), -_same_kind(p, toks[i]), o)
                    if best is None or key < best[0]:
                        best = (key, p.name)
            if best is not None:
                given[best[1]] = toks[i].text
                for lf in _leaves(b):
                    if lf.tag in byname and best[1] not in lf.attrs and any(p.name == best[1] for p in byname[lf.tag].ports):
                        lf.attrs[best[1]] = toks[i].text
                        break
        return given

    def _fit_stop(self, items: list[Node], given: dict, k: int, n: int) -> None:
        """One stop's steps: its value also goes to the other steps with a port of that name ("at each printer,
        move there, check "printFinished"" → printer on both), and a step written once per stop ("12 sets on
        4B, 8 sets on 5A and 15 sets on 6C") keeps the k-th of its n values."""
        byname = self.byname
        for x in _leaves(items):
            nd = byname.get(x.tag)
            for pn, pv in given.items():
                if nd is None or not any(p.name == pn for p in nd.ports):
                    continue
                if pn not in x.attrs or x.attrs[pn] == _SAME:
                    x.attrs[pn] = pv
                elif x.attrs[pn] != pv:
                    # "log the bay as "charged"": the stop is the bay, "charged" goes to the port left (status)
                    moved = _stop_wins(nd, x.attrs, {pn: pv})
                    if len(moved) > len(x.attrs):
                        x.attrs = moved
        _kth_of_runs(items, k, n)

    def _drop_named_again(self, body: list[Node], keep: list[Node] = ()) -> None:
        """ "Harvest beds 3, 6 and 11. At each bed, ... pick ...": the list's sentence named the job that the
        stops' steps do; its leaves that the body does again are no steps of their own."""
        tags = _tags(body)
        self.items = [x for x in self.items if not (x.tag in tags and not x.children and not any(x is y for y in keep)
                                                    and any(x is y for y in self.last_sent))]

    def _stop_node(self, noun: str | None, tok: Tok | None = None) -> NodeWords | None:
        acts = [n for n in self.nodes if n.category == "Action" and n.name not in self.used and (tok is None or _takes(n, tok))]
        if noun:
            s = stem(noun)
            hit = [n for n in acts if any(same_word(s, w) for w in n.words)]
            if hit:
                return hit[0]
        moves = [n for n in acts if n.verb in _SYN.get("go", set())]
        if moves:
            return moves[0]
        return acts[0] if (acts and tok is not None) else None  # the one action that takes such values

    def tree(self) -> Node | None:
        if self.block is not None:
            self.close_block()
        with_values = {lf.tag for lf in _leaves(self.items) if lf.attrs}
        self.items = _prune(self.items, self.byname, with_values)
        if not self.items:
            return None
        _same_as_before(self.items)
        # a value of a sentence that named no node goes to a port its words name ("patient "P-0457"" → patient_id)
        byname = self.byname
        for toks, i in self.orphans:
            ctx = _context(toks, i)
            target = None
            for lf in _leaves(self.items):
                nd = byname.get(lf.tag)
                p = next((p for p in (nd.ports if nd else []) if p.name not in lf.attrs and _fits(p, toks[i])
                          and _affinity(p, ctx)), None)
                if p is not None:
                    target = (lf.tag, p.name)
                    break
            if target is None and toks[i].kind == "quoted":
                # "all of it "silage_mix"": a name no words place goes to the one step with a free name port
                free = {(lf.tag, p.name) for lf in _leaves(self.items) for p in (byname[lf.tag].ports if lf.tag in byname else [])
                        if p.name not in lf.attrs and _port_kind(p) == "string"}
                if len(free) == 1:
                    target = next(iter(free))
            for lf in _leaves(self.items) if target else []:
                if lf.tag == target[0] and target[1] not in lf.attrs:
                    lf.attrs[target[1]] = toks[i].text  # every copy of the step (one per stop)
        for toks, i in self.globals:
            ctx = _context(toks, i)
            for lf in _leaves(self.items):
                nd = byname.get(lf.tag)
                p = next((p for p in (nd.ports if nd else []) if _fits(p, toks[i]) and _affinity(p, ctx)), None)
                if p is not None and p.name not in lf.attrs:
                    lf.attrs[p.name] = toks[i].text
        if self.job_repeat is not None:
            self.items = [self._wrap(self.items, *self.job_repeat)]
        if self.guard is not None:
            self._apply_guard()
            _same_as_before(self.items)  # the recovery was read apart: "... at the same speed" there too
        _drop_checked_again(self.items)
        _check_first(self.items, self.nodes)
        _recover_then_same(self.items)
        _same_thing(self.items, byname)
        _wire_outputs(self.items, byname)
        _one_name_everywhere(self.items, byname, self.moves)
        return seq(self.items) if len(self.items) > 1 else self.items[0]


#: a port's value "the same" as the step had before, filled once the job is built
_SAME = "\x00same"


def _same_as_before(items: list[Node]) -> None:
    """ "otherwise it sprays one extra coat at the same speed": the value the port had on the last step before
    with that port (the same node first); none found: the port is left unset."""
    seen: list[Node] = []
    for lf in _leaves(items):
        for pn in [k for k, v in lf.attrs.items() if v == _SAME]:
            src = next((x for x in reversed(seen) if x.tag == lf.tag and x.attrs.get(pn, _SAME) != _SAME), None) or next(
                (x for x in reversed(seen) if x.attrs.get(pn, _SAME) != _SAME), None)
            if src is not None:
                lf.attrs[pn] = src.attrs[pn]
            else:
                del lf.attrs[pn]
        seen.append(lf)


def _one_name_everywhere(items: list[Node], byname: dict, moves: set[str]) -> None:
    """A name port given one value in the whole job ("drive to elevator "east-2" ... spray the button panel")
    has it on every later step that takes that port and was given none (not a move: "then go home" goes elsewhere)."""
    leaves = _leaves(items)
    given: dict[str, set[str]] = {}
    for lf in leaves:
        for p in (byname[lf.tag].ports if lf.tag in byname else []):
            if p.name in lf.attrs and _port_kind(p) == "string":
                given.setdefault(p.name, set()).add(lf.attrs[p.name])
    seen: set[str] = set()  # the ports given a value before this step (a name carries forward, never back)
    for lf in leaves:
        nd = byname.get(lf.tag)
        if nd is None:
            continue
        for p in nd.ports:
            vals = given.get(p.name, set())
            if lf.tag not in moves and p.name not in lf.attrs and p.name in seen and p.default is None \
                    and _port_kind(p) == "string" and len(vals) == 1 and not next(iter(vals)).startswith("{"):
                lf.attrs[p.name] = next(iter(vals))
        seen |= set(lf.attrs)


def _stop_wins(node: NodeWords, attrs: dict, given: dict) -> dict:
    """A stop's value takes its port; a value the step had there moves to another free port of its kind ("flies
    to the root of that blade on "WT-14"": blade is the stop's, "WT-14" the turbine's)."""
    out = dict(attrs)
    for pn, pv in given.items():
        old = out.get(pn)
        out[pn] = pv
        if old is not None and old != pv:
            tok = Tok("number" if re.fullmatch(r"-?\d+(?:\.\d+)?", old) else "quoted", old)
            free = next((p for p in node.ports if p.name not in out and p.name not in given and _fits(p, tok)), None)
            if free is not None:
                out[free.name] = old
    return out


def _recover_then_same(items: list[Node]) -> None:
    """ "if any round fails, abort the remaining rounds but still do the return ... return -> land": a recovery that
    the next step does anyway is ForceSuccess of the failing part (the step runs once)."""
    for k in range(len(items) - 1):
        a, b = items[k], items[k + 1]
        if a.tag == "Fallback" and len(a.children) == 2 and not b.children and a.children[1].tag == b.tag \
                and a.children[1].attrs == b.attrs and not a.children[1].children:
            items[k] = Node("ForceSuccess", {}, [a.children[0]])
    for it in items:
        if it.children:
            _recover_then_same(it.children)


def _same_thing(items: list[Node], byname: dict) -> None:
    """ "docks with cart "LC-07" ... releases the cart with "UndockCart"": a bare step of a node that shares a word
    with an earlier step's node takes that step's value for a port of the same name."""
    seen: list[Node] = []
    for lf in _leaves(items):
        nd = byname.get(lf.tag)
        if nd is not None and not lf.attrs:
            for p in nd.ports:
                src = next((x for x in reversed(seen) if p.name in x.attrs and x.tag in byname
                            and set(byname[x.tag].words) & set(nd.words)), None)
                if src is not None:
                    lf.attrs[p.name] = src.attrs[p.name]
        if lf.attrs:
            seen.append(lf)


def _there(items: list[Node], byname: dict) -> None:
    """ "drive to the overflow zone "OF-1" and set it down there": in one branch, a bare step with a port of the
    name an earlier step of the branch has a value for takes that value."""
    seen: dict = {}
    for lf in _top_leaves(items):
        nd = byname.get(lf.tag)
        if nd is not None and not lf.attrs:
            for p in nd.ports:
                if p.name in seen:
                    lf.attrs[p.name] = seen[p.name]
        seen.update(lf.attrs)


def _kth_of_runs(items: list[Node], k: int, n: int) -> None:
    """In one of n stops: a run of exactly n leaves of one step that differ in their values keeps its k-th."""
    j = 0
    while j < len(items):
        run = [j]
        while run[-1] + 1 < len(items) and not items[run[-1] + 1].children and not items[j].children \
                and items[run[-1] + 1].tag == items[j].tag and set(items[run[-1] + 1].attrs) == set(items[j].attrs) \
                and items[j].attrs:
            run.append(run[-1] + 1)
        if len(run) == n and n >= 2 and len({tuple(sorted(items[r].attrs.items())) for r in run}) == n:
            keep = items[run[k]]
            items[run[0]:run[-1] + 1] = [keep]
        elif items[j].children:
            _kth_of_runs(items[j].children, k, n)
        j += 1


def _wire_outputs(items: list[Node], byname: dict) -> None:
    """ ""scanBarcode" ..., then if "isReserved" for that barcode": a step's output port and a later step's input
    port of the same name, with no value given, share the blackboard entry of that name; an input named by the
    output's last words takes it too ("target_pose" → "pose", "result_file" → "file"), from the nearest step before."""
    leaves = _leaves(items)
    for k, lf in enumerate(leaves):
        nd = byname.get(lf.tag)
        for out in nd.outputs if nd else []:
            later = [x for x in leaves[k + 1:] if x is not lf and byname.get(x.tag) is not None and out not in x.attrs
                     and any(p.name == out for p in byname[x.tag].ports)]
            if later and out not in lf.attrs:
                lf.attrs[out] = "{" + out + "}"
                for x in later:
                    x.attrs[out] = "{" + out + "}"

    def tail(a: str, b: str) -> bool:
        wa, wb = name_words(a), name_words(b)
        return bool(wa) and bool(wb) and a != b and (wa[-len(wb):] == wb or wb[-len(wa):] == wa)
    for k, x in enumerate(leaves):
        nd = byname.get(x.tag)
        for p in nd.ports if nd else []:
            if p.name in x.attrs:
                continue
            src = next(((lf, o) for lf in reversed(leaves[:k]) if lf is not x and byname.get(lf.tag) is not None
                        for o in byname[lf.tag].outputs if tail(o, p.name)), None)
            if src is not None:
                lf, o = src
                lf.attrs.setdefault(o, "{" + o + "}")
                if lf.attrs[o].startswith("{"):
                    x.attrs[p.name] = lf.attrs[o]


def _check_first(items: list[Node], nodes: list[NodeWords]) -> None:
    """ "keep picking a dish until the sink is empty": the loop's check is asked once before the first round as
    well, so a job already done does nothing (a pick from an empty sink would fail, and the loop retry it for
    ever): Fallback(C, RetryUntilSuccessful(Sequence(..., C)))."""
    for k, x in enumerate(items):
        _check_first(x.children, nodes)
        if x.tag == "RetryUntilSuccessful" and x.attrs.get("num_attempts") == "-1" and len(x.children) == 1 \
                and x.children[0].tag == "Sequence" and len(x.children[0].children) >= 2 \
                and _cond_leaf(x.children[0].children[-1], nodes):
            items[k] = Node("Fallback", {}, [_copy([x.children[0].children[-1]])[0], x])


def _drop_checked_again(items: list[Node]) -> None:
    """ "... until the bin is empty. Once the bin is empty, lower the arm": the check right after the loop that
    ends on it holds already; it is no step of its own."""
    k = 1
    while k < len(items):
        a, b = items[k - 1], items[k]
        last = _leaves([a])[-1] if a.tag == "RetryUntilSuccessful" and a.attrs.get("num_attempts") == "-1" else None
        if last is not None and not b.children and b.tag == last.tag and b.attrs == last.attrs:
            del items[k]
            continue
        if b.children:
            _drop_checked_again(b.children)
        k += 1
    if items and items[0].children:
        _drop_checked_again(items[0].children)


def _coord_sets(node: NodeWords) -> list[list[str]]:
    names = {p.name.lower(): p.name for p in node.ports}
    return [[names[x] for x in pair] for pair in COORDINATE_GROUPS if all(x in names for x in pair)]


def _prune(items: list[Node], byname: dict, with_values: set[str]) -> list[Node]:
    """A coordinate pair is written both or neither (the grammar's rule for the model too); a leaf whose node
    takes nothing but coordinates is no step without them, and a bare leaf of a node that the tree writes with
    its values elsewhere refers to those ("... and go on to the next one", "Prune rows ...: at every row, cut")."""
    out = []
    for it in items:
        if it.children:
            n0 = len(it.children)
            it.children = _prune(it.children, byname, with_values)
            if not it.children:
                continue
            if it.tag == "IfThenElse" and n0 == 3 and len(it.children) == 2:
                it.children.append(Node("AlwaysSuccess"))  # "otherwise it moves on": nothing to do
            out.append(it)
            continue
        nd = byname.get(it.tag)
        if nd is not None:
            for pair in _coord_sets(nd):
                if sum(p in it.attrs for p in pair) == 1:
                    for p in pair:
                        it.attrs.pop(p, None)
            coords = {p for pair in _coord_sets(nd) for p in pair}
            if coords and coords == {p.name for p in nd.ports} and not it.attrs:
                continue
            if not it.attrs and nd.ports and it.tag in with_values and not it.again:
                continue
        out.append(it)
    return out


#: plural words after a number that are units, not things counted ("30 seconds", "2 meters")
_UNITS = {"seconds", "secs", "minutes", "mins", "hours", "hrs", "meters", "metres", "millimeters", "centimeters", "degrees",
          "liters", "litres", "milliliters", "grams", "kilograms", "kilos", "percent", "volts", "amps", "watts", "pixels",
          "inches", "feet", "miles", "kilometers", "bars", "newtons", "ms", "rpm", "steps", "cm", "mm", "kg", "km",
          "m", "s", "h", "g", "l", "ml", "min", "sec", "hz", "kn", "nm", "kw", "w", "v", "a", "deg", "mph", "kmh"}


def _is_count(toks: list[Tok], i: int) -> bool:
    """ "10 exposures", "8 plates": a whole number of 2 or more before a plural noun that is no unit."""
    t = toks[i]
    if t.kind != "number" or not _is_int(t.text) or int(t.text) < 2 or i + 1 >= len(toks):
        return False
    def plural(w: Tok) -> bool:
        t = w.text.lower()
        return w.kind == "word" and t.endswith("s") and not t.endswith(("us", "ss", "is")) and len(t) >= 4 \
            and t not in _UNITS and t not in _STOP
    # "3 gantry passes": one word of the step's name may stand between
    return plural(toks[i + 1]) or (i + 2 < len(toks) and toks[i + 1].kind == "word" and toks[i + 1].text.lower() not in _STOP
                                   and toks[i + 1].text.lower() not in _UNITS and plural(toks[i + 2]))


_KEEP = {"keep", "keeps", "keeping", "continue", "continues", "continuing", "repeatedly"}


def _before_keep(toks: list[Tok], sg: Seg, ms: list[Mention], new: list[Node]) -> int:
    """ "go to "X" and keep loading bikes ... until ...": the leaves before "keep" are no part of the loop that
    an "until" after them makes (their count; 0 when the segment has no "keep" after a step)."""
    at = next((i for i in sg.toks if toks[i].kind == "word" and toks[i].text.lower() in _KEEP), None)
    if at is None:
        return 0
    k = sum(len(assign(nd, toks, vs)) for _p, nd, vs in sg.ellipsis.values())
    k += sum(len(assign(m.node, toks, m.values)) for m in ms if m.start < at)
    return min(k, len(new))


def _with_value(items: list[Node], toks: list[Tok], i: int, byname: dict) -> list[Node] | None:
    """The steps with value i in place of the one of its kind they had: the leaf port that fits it best (a port
    its words name: "for row 4" → ``row``), and every leaf with that port and that old value."""
    t = toks[i]
    ctx = _context(toks, i)
    best = None
    for order, lf in enumerate(_leaves(items)):
        nd = byname.get(lf.tag)
        for p in nd.ports if nd else []:
            if p.name not in lf.attrs or (t.kind != "tuple" and not _fits(p, t)):
                continue
            key = (-_affinity(p, ctx), -_same_kind(p, t) if t.kind != "tuple" else 0, order)
            if best is None or key < best[0]:
                best = (key, lf, p)
    if best is None:
        return None
    _k, lf, p = best
    if t.kind == "tuple":
        ports = _coord_ports(byname[lf.tag], len(t.parts))
        olds = {q.name: lf.attrs.get(q.name) for q in ports}
        for x in _leaves(items):
            if all(x.attrs.get(k) == v for k, v in olds.items()):
                x.attrs.update({q.name: v for q, v in zip(ports, t.parts)})
        return items
    old = lf.attrs[p.name]
    for x in _leaves(items):
        if x.attrs.get(p.name) == old:
            x.attrs[p.name] = t.text
    return items


#: a port named so takes a count ("\"HitchCarts\" with 4 carts" → count="4"), not a repeat of the step
_COUNT_PORTS = {"count", "number", "num", "n", "qty", "quantity", "amount", "total", "items", "pieces"}


def _flags(node: NodeWords, toks: list[Tok], idx: list[int]) -> dict:
    """A bool port switched by the segment's words: "with the brushes on" / "brushes on" → true, "without the
    brushes" / "no brushes" / "brushes off" → false."""
    out = {}
    for p in node.ports:
        if _port_kind(p) != "bool":
            continue
        names = {stem(p.name.lower()), stem(name_words(p.name)[-1])} if name_words(p.name) else {stem(p.name.lower())}
        for i in idx:
            if toks[i].kind != "word" or toks[i].stem not in names:
                continue
            before = [toks[k].text.lower() for k in range(max(0, i - 2), i)]
            after = toks[i + 1].text.lower() if i + 1 < len(toks) else ""
            if after == "off" or any(w in ("without", "no", "not") for w in before):
                out[p.name] = "false"
            elif after == "on" or "with" in before:
                out[p.name] = "true"
    return out


def _opens(toks: list[Tok], sg: Seg) -> bool:
    """ "4 rounds of: ...", "then 8 times: ...": a count that the steps after it are the body of."""
    end = sg.toks[-1]
    return toks[end].text.lower() == "of" or (end + 1 < len(toks) and toks[end + 1].text == ":")


def _port_taken(m: Mention, toks: list[Tok], i: int) -> bool:
    """Whether the port value i would go to on m's node already has a value of m (then i is a new step)."""
    if toks[i].kind == "tuple":
        return any(toks[v].kind == "tuple" for v in m.values)
    bp = _best_port(m.node, toks, i)
    if bp is None:
        return True
    held = {_best_port(m.node, toks, v).name for v in m.values if toks[v].kind != "tuple" and _best_port(m.node, toks, v)}
    if bp.name not in held:
        return False
    # "(nominal 1435 mm, +/-3 mm)": another port of its kind is free and the words fit it as well ("room 3, then
    # room 5": the taken port is the one the words name, so 5 is a new step)
    ctx = _context(toks, i)
    return not any(p.name not in held and _fits(p, toks[i]) and _same_kind(p, toks[i])
                   and (_affinity(p, ctx) or not _affinity(bp, ctx)) for p in m.node.ports)


def _records(toks: list[Tok], ms: list[Mention], names: set[str], skip: set[int], steps: bool = False) -> list[list[int]]:
    """The sentence's records: a run of 2 or more comma-separated parts that each hold 2 or more values of the
    same kinds in the same order ("P1" gets 120 kg, "P2" gets 95 kg; rack "R2" slot 14 -> drive 1, ...), and no
    mention of a step but a light verb ("goes on")."""
    strong = {i: m for m in ms if not (m.weak or m.nouns_only) for i in range(m.start, m.end + 1)}
    parts, cur = [], []
    for i, t in enumerate(toks):
        if t.kind == "punct" and t.text in (",", ";", ".", ":") or (t.kind == "word" and t.text.lower() == "and"):
            parts.append(cur)
            cur = []
        else:
            cur.append(i)
    parts.append(cur)
    best: list[list[int]] = []
    run: list[list[int]] = []
    sig = None
    for part in parts:
        if not part:
            continue  # ", and ...": no part between the comma and the "and"
        vals = [i for i in part if toks[i].kind in ("quoted", "number", "tuple") and i not in skip
                and toks[i].text.lower() not in names]
        s = tuple(toks[i].kind for i in vals)
        # "V-101 is turned 6 turns in direction "close"": the step the record gives values for may be named in it
        names_ = [toks[v].text for v in vals if toks[v].kind == "quoted"]
        # "then to (2, 6) for nest row 2": a step written again, no record; "zone "front" ... zone "front"": one thing
        ok = len(vals) >= 2 and len(set(names_)) == len(names_) and toks[part[0]].text.lower() != "then" and not any(
            i in strong and not (steps and all(_takes(strong[i].node, toks[v]) for v in vals)) for i in part)
        if ok and s == sig:
            run.append(vals)
        else:
            if len(run) > len(best):
                best = run
            run, sig = ([vals], s) if ok else ([], None)
    if len(run) > len(best):
        best = run
    return best if len(best) >= 2 else []


def _number_list(toks: list[Tok], vals: list[int]) -> list[int]:
    """ "Harvest beds 3, 6 and 11": bare numbers after a noun, joined by commas and "and" (no unit after
    them): the stops of an "at each" that follows."""
    run: list[int] = []
    for i in vals:
        if toks[i].kind != "number":
            continue
        if run and all(toks[k].text.lower() in (",", "and", "or", "then") for k in range(run[-1] + 1, i)) and i > run[-1] + 1:
            run.append(i)
        elif len(run) >= 2:
            break
        else:
            run = [i] if i > 0 and toks[i - 1].kind == "word" and toks[i - 1].stem not in G.NUMBER_WORDS else []
    if len(run) < 2 or (run[-1] + 1 < len(toks) and toks[run[-1] + 1].text.lower() in _UNITS):
        return []
    return run


def _cue_token(toks: list[Tok], sg: Seg, at) -> int:
    """The token of the segment at character ``at`` of its text (a match: its start)."""
    at = at if isinstance(at, int) else at.start()
    pos = 0
    for i in sg.toks:
        if pos >= at:
            return i
        pos += len(toks[i].text) + 1
    return sg.toks[-1] + 1


def _top_leaves(items: list[Node]) -> list[Node]:
    """The leaves of a sequence of steps, through Sequences and decorators but not into a choice's branches."""
    out = []
    for it in items:
        if not it.children:
            out.append(it)
        elif it.tag in ("Sequence", "RetryUntilSuccessful", "Repeat", "Timeout", "Delay", "ForceSuccess", "ForceFailure"):
            out += _top_leaves(it.children)
    return out


def _stop_group(items: list[Node]) -> Node:
    """One stop's steps as a Sequence marked as a stop (a later "after each ..." adds to every stop)."""
    n = seq(items)
    if n.tag != "Sequence" or n.attrs:
        n = Node("Sequence", {}, [n])
    n.stop = True
    return n


def _leaves(items: list[Node]) -> list[Node]:
    out = []
    for it in items:
        out += _leaves(it.children) if it.children else [it]
    return out


def _owner(toks: list[Tok], i: int, ms: list[Mention]) -> Mention | None:
    """The segment's mention that value i belongs to: a port named by the words around it first ("0.75 liters"
    → the node with a ``liters`` port), then the nearest mention before it, then the nearest after."""
    best, bk = None, None
    for m in ms:
        node = m.node
        if not _takes(node, toks[i]):
            continue
        aff = max((_affinity(p, _context(toks, i)) + _same_kind(p, toks[i]) for p in node.ports
                   if toks[i].kind == "tuple" or _fits(p, toks[i])), default=0.0)
        dist = (i - m.end) if m.end < i else 1000 + (m.start - i)
        if m.start > i and toks[m.start].kind == "quoted" and all(
                toks[k].text.lower() in ("with", "using", "via", "through", "by", "(", "from") for k in range(i + 1, m.start)) \
                and m.start > i + 1:
            aff += 1.5  # "broadcast "UV cycle starting" with "AnnounceWarning"": the value is that node's
        key = (-aff, dist)
        if bk is None or key < bk:
            best, bk = m, key
    return best


def _first_value(node: NodeWords, text: str, kinds=("number", "quoted")) -> dict:
    """The node's attributes from the first value of the text it takes ("must stay above 25 %" → percent=25)."""
    toks = tokens(text)
    vals = [i for i, t in enumerate(toks) if t.kind in kinds and _takes(node, t)][:1]
    return assign(node, toks, vals)[0] if vals else {}


def _naming(items: list[Node], words, tags: set[str] = frozenset()) -> list[int]:
    """The indices of the items with a leaf of those tags, or whose leaves' IDs have one of the words ("if anything
    goes wrong in the spray/wipe part", "the whole lane sweep has a hard limit ...")."""
    return [k for k, x in enumerate(items) if (_tags([x]) & tags) or any(
        same_word(w, stem(nw)) for lf in _leaves([x]) for nw in name_words(lf.tag) for w in words)]


def _seconds(v: float, unit: str) -> float:
    """A duration in seconds from its number and unit (ms, s, min, h in their written forms)."""
    u = unit.lower()
    if u in ("ms", "msec") or u.startswith("milli"):
        return v / 1000
    return v * (3600 if u.startswith("h") else 60 if u.startswith("min") else 1)


def _in_ms(p) -> bool:
    """The port counts milliseconds ("ms", "msec", "milliseconds" in its name)."""
    return bool(re.search(r"ms|msec|milli", p.name, re.I))


def _walk(items: list[Node]):
    """Every node of the trees, depth first."""
    for x in items:
        yield x
        yield from _walk(x.children)


def _copy(items: list[Node]) -> list[Node]:
    return [Node(n.tag, dict(n.attrs), _copy(n.children), again=n.again) for n in items]


def _tags(items: list[Node]) -> set[str]:
    out = set()
    for it in items:
        out.add(it.tag)
        out |= _tags(it.children)
    return out


def _takes(node: NodeWords, tok: Tok) -> bool:
    if tok.kind == "tuple":
        return bool(_coord_ports(node, len(tok.parts)))
    return any(_fits(p, tok) for p in node.ports)


def _char_at(sg: Seg, toks: list[Tok], i: int) -> int:
    """Where token i begins in the segment's text."""
    return len(" ".join(toks[j].text for j in sg.toks[: sg.toks.index(i)])) if i in sg.toks else 0


def _run_of_same(items: list[Node], k: int) -> list[int]:
    """The indices of the run of leaves of one node type (one written per value of a list) ending at k."""
    it = items[k]
    if it.children or not it.attrs:
        return []
    j = k
    while j - 1 >= 0 and items[j - 1].tag == it.tag and not items[j - 1].children \
            and set(items[j - 1].attrs) == set(it.attrs):
        j -= 1
    return list(range(j, k + 1))


def _cond_leaf(n: Node, nodes: list[NodeWords]) -> bool:
    conds = {x.name for x in nodes if x.category == "Condition"}
    return n.tag in conds or (n.tag == "Inverter" and n.children and n.children[0].tag in conds)


def _negate(n: Node) -> Node:
    return n.children[0] if n.tag == "Inverter" else Node("Inverter", {}, [n])


_BULLET = re.compile(r"(?:^|(?<=[\s;:.]))[-\u2022*]\s+")
_ID_LIST = re.compile(r'\(\s*"[^"\n]{1,100}"(?:\s*,\s*(?:and\s+)?"[^"\n]{1,100}")+\s*\)')
_SUMMARY = re.compile(r"^(?:(?:ok|okay|so|hey|hi|right|alright|well|basically|now)\b\s*,?\s*)*(?:[^,.;:]{0,60},\s*)?(?:"
                      r"(?:the|a|an|our|this)\s+(?:[\w-]+\s+){0,3}(?:robot|drone|rover|vehicle|rov|auv|uav|bot|crawler|amr|agv|ugv"
                      r"|usv|quadruped|manipulator|mower|tug|cobot|handler|system)\s+shall\b|the behaviou?r tree represents|(?:the|an?|our|this)\s+(?:[\w-]+\s+){0,3}is tasked|the (?:robot|drone|rover|arm|vehicle|agent|rov|auv|uav|bot|crawler|amr|agv|ugv|usv|quadruped|manipulator|mower|tug|cobot)(?:'s (?:job|task) is| is tasked| has| must| needs)"
                      r"|the (?:task|goal|job|mission) (?:is|of))\b", re.I)
_LIST_SENTENCE = re.compile(r"\b(?:available (?:actions|nodes|skills)|actions|nodes|skills|conditions?|use|using|palette)\b", re.I)


def _is_list_sentence(s: str, names: set[str]) -> bool:
    """ "The available actions are: "A", "B"" / "Use "A" and "B"." / "Actions: ...": the quoted names and a few
    words, naming the palette rather than the job."""
    qs = G.quoted_in(s)
    if not qs or not any(q.lower() in names for q in qs):
        return False
    rest = G.without_quoted(s)
    words = re.findall(r"[A-Za-z]+", rest)
    # one ID after a step's words is that step ("set segment 1 in place using "PlaceSegment"")
    listed = sum(q.lower() in names for q in qs) >= 2 or re.match(r"^\W*(?:use|using|available|actions|nodes|skills|palette|conditions?)\b", rest, re.I)
    return bool(_LIST_SENTENCE.search(rest)) and len(words) <= 8 and bool(listed)


_LINE_START = re.compile(r"^\s*(?:\(?\d{1,2}[.)]|[-*\u2022]\s|->|=>|//|(?:after|finally|once|when|then)\b)", re.I)


def _tables(text: str) -> str:
    """A table written with "|" ("trellis | min_ripeness" over "T4 | 0.80" rows) as one line of records that
    name their columns ("trellis "T4" min_ripeness 0.80, trellis "T8" ..."), for the list reading."""
    lines = text.splitlines()
    out: list[str] = []
    k = 0
    while k < len(lines):
        j = k
        while j < len(lines) and lines[j].count("|") >= 1:
            j += 1
        if j - k >= 2:
            rows = [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in lines[k:j]]
            rows = [r for r in rows if not all(re.fullmatch(r":?-{2,}:?", c) for c in r)]
            head, body = rows[0], rows[1:]
            if body and all(len(r) == len(head) for r in body) and all(re.fullmatch(r"[A-Za-z_][\w ]*", h) for h in head):
                recs = []
                for r in body:
                    cells = [c if re.fullmatch(r"-?\d+(?:\.\d+)?", c) else '"' + c.replace('"', "") + '"' for c in r]
                    recs.append(" ".join(f"{h.replace(' ', '_')} {c}" for h, c in zip(head, cells)))
                out.append(", ".join(recs) + ".")
                k = j
                continue
        out.append(lines[k])
        k += 1
    return "\n".join(out)


def _join_lines(text: str) -> str:
    """The description with its spaces collapsed; a line break stays where a new step begins (a step's number,
    a bullet, an arrow, a comment) or after a sentence's end: a hard-wrapped sentence is one line."""
    out, prev = "", ""
    lines = [ln for ln in text.splitlines() if ln.strip()]
    # a written procedure, one step a line ("takeOff to 12 m" / "repeat 5 times: A -> B"): every break stays
    stepwise = len(lines) >= 3 and sum(bool(_LINE_START.match(ln) or "->" in ln) for ln in lines) * 2 >= len(lines)
    for line in lines:
        line = re.sub(r"\s+", " ", line).strip()
        if out and (stepwise or _LINE_START.match(line) or re.search(r"[.!?:;]$", out) or prev.startswith("//")):
            out += "\n" + line  # a comment line ends at its line's end
        else:
            out += (" " if out else "") + line
        prev = line
    return out


#: beyond these a description is no task description (a pasted file): no draft (its matching grows with both)
MAX_CHARS = 6000
MAX_NODES = 400


_ARROW = re.compile(r"\s*(?:->|=>)\s*")
_ARROW_FOR = re.compile(r"\s*(?:->|=>)\s*(?=for\s+[^:\n>]{1,80}:)", re.I)


def _mid_for(body: str) -> str:
    """ "A -> B -> for cutter positions 14, 27 and 33: C at that position, then D -> E": the for-list and its steps
    (up to the next arrow) are a sentence of their own, between the chain's steps before and after it."""
    out, pos = [], 0
    for m in _ARROW_FOR.finditer(body):
        if m.start() < pos or not body[body.rfind("\n", 0, m.start()) + 1:m.start()].strip():
            continue  # "-> for wells B1, B2: A -> B" on a line of its own: the line is the list's steps
        colon = body.index(":", m.end())
        nl = body.find("\n", colon)
        end = nl if nl != -1 else len(body)
        nxt = _ARROW.search(body, colon, end)
        if nxt is not None and not re.search(r",|;|\bthen\b|\band\b", body[colon:nxt.start()]):
            continue  # "-> for wells B1, B2: A -> B -> C": the list's steps are the arrows after it
        out += [body[pos:m.start()], "\n", body[m.end():nxt.start() if nxt else end], "\n"]
        pos = nxt.end() if nxt else end
    return "".join(out) + body[pos:]


def draft(description: str, palette) -> str | None:
    """The draft tree's XML for the description on the palette, or None (no palette node is mentioned, or the
    description or palette is beyond MAX_CHARS / MAX_NODES)."""
    if palette is None or not description or len(description) > MAX_CHARS or len(palette.user) > MAX_NODES:
        return None
    d = _Draft(palette)
    text = _join_lines(_tables(description))
    # "The available actions are: ..." names the palette, not the job (the paper's tasks put it last)
    m = re.search(r"\bthe available actions are\b", text, re.I)
    body = text[: m.start()] if m else text
    listed = {q.lower() for q in G.quoted_in(text[m.start():])} if m else set()
    for sent in sentences(text):
        for part in re.split(r"\s*;\s*", sent):
            if _is_list_sentence(part, d.names):
                listed |= {q.lower() for q in G.quoted_in(part)}
    for nd in d.nodes:
        nd.listed = nd.name.lower() in listed
    # a written procedure: "1) rinse; 2) foam ..." / "- travel ...; - at each one ...": a step a sentence
    body = G.STEP_MARKER.sub(lambda mm: "\n\x00" + re.sub(r"\D", "", mm.group()) + "\x00", body)
    body = _BULLET.sub("\n", body)
    # ("A", "B", "C"): a list of the palette's IDs in brackets names the palette, not a step
    body = _ID_LIST.sub(lambda mm: "" if all(q.lower() in d.names for q in G.quoted_in(mm.group())) else mm.group(), body)
    body = _MID_EACH.sub("\n", body)
    body = _mid_for(body)
    sents = sentences(body)
    title = re.match(r"\s*//(?:(?!//)[^\n])*\n", body)  # a first comment on a line of its own: the job's title
    head = re.match(r"^\s*([^:\n.!?\"\x00]{1,60}):\s+(?=\S)", body)
    if title is None and head and not re.search(r"\b(?:for|each|every|steps?|then|after|before|if|until|when|once)\b", head.group(1), re.I) \
            and stem(head.group(1).split()[0]) not in _SYN and len(head.group(1).split()) <= 8:
        # "order A17, fries in basket 2: oil needs ...", "Roof survey, warehouse 7:": a title, its values the job's
        body = head.group(1) + ".\n" + body[head.end():]
        title = head
    sents = sentences(body)
    if len(sents) > 1 and (_SUMMARY.match(sents[0]) or title):
        # "The robot is tasked to inspect the welds ...": a summary; the nodes the next sentences name are
        # their steps, not the summary's, and a noun alone there is the robot ("a mobile manipulator")
        later = {m.node.name for x in sents[1:] for m in mentions(tokens(x), d.nodes)}
        d.summary = later
    for s in sents:
        if s.startswith("\x00"):
            d.step, s = s[1:].split("\x00", 1)
        for part in re.split(r"(?<=[.!?])\s*;\s*|\s*;\s*(?=(?:then|finally|after that)\b)", s.strip(" ;")):
            if part and not _is_list_sentence(part, d.names):
                d.sentence(part)
    t = d.tree()
    return to_xml(t) if t is not None else None
