"""Prompts: the BTGenBot paper's templates for the Llama-2 family, the model's
own chat template for the others, and the palette rendered as text.

About the ``\\n`` in the paper's prompts: the PDFs of AIRLab-POLIMI/BTGenBot
(prompt/*.pdf, extracted in models/data/btgenbot/derived/eval_task_prompts.json)
print the two characters backslash-n inside the Llama-2 chat markup
``<s>[INST] <<SYS>>\\n{system}\\n<</SYS>>\\n\\n{task} [/INST]``. That markup is
Meta's Llama-2 chat format, whose reference code builds it from Python string
literals "<<SYS>>\\n" and "\\n<</SYS>>\\n\\n": real newline characters, shown
escaped in the PDF (the prose around them contains no other escapes, and a
literal backslash-n would be an unseen token pattern for the fine-tuned
adapters). So the templates below use real newlines; ``literal_newlines=True``
reproduces the PDF text itself, byte for byte (tested against the JSON).

``<s>`` and ``</s>`` are written into the text as in the paper; the tokenizer
must then not add its own BOS (see ``encode_prompt``).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..bt.palette import Palette

#: paper, zero-shot system prompt
SYSTEM_ZERO_SHOT = (
    "You will be provided a summary of a task performed by a robot, and your objective is to express "
    "this task as a behavior tree in XML format."
)
#: paper, one-shot system prompt, also the fixed "instruction" of every BTGenBot training sample
SYSTEM_ONE_SHOT = (
    "You will be provided a summary of a task performed by a behavior tree, and your objective is to "
    "express this behavior tree in XML format."
)
LLAMA2_ZERO_SHOT = "<s>[INST] <<SYS>>\n{system}\n<</SYS>>\n\n{task} [/INST]"
LLAMA2_ONE_SHOT = (
    "<s>[INST] <<SYS>>\n{system}\n<</SYS>>\n\n{example_description} [/INST] {example_bt} </s>"
    "<s>[INST] {task} [/INST]"
)
#: follow-up turn of the repair loop
REPAIR_REQUEST = (
    "The behavior tree above has these problems:\n{problems}\n"
    "Write the whole corrected behavior tree in XML format."
)
OUTPUT_HINT = "Answer with the BehaviorTree.CPP v4 XML only."

_AVAILABLE_RE = re.compile(r"available actions", re.I)

_NAMED_ACTIONS = re.compile(r"available actions are:?\s*(.+)$", re.I | re.S)


def actions_named_in(text: str) -> list[str]:
    """Names quoted after 'The available actions are:' (the paper's task texts)."""
    m = _NAMED_ACTIONS.search(text or "")
    return re.findall(r'"([^"]+)"', m.group(1)) if m else []


def llama2_zero_shot(task: str, system: str = SYSTEM_ZERO_SHOT, literal_newlines: bool = False) -> str:
    s = LLAMA2_ZERO_SHOT.format(system=system, task=task)
    return s.replace("\n", "\\n") if literal_newlines else s


def llama2_one_shot(
    task: str, example_description: str, example_bt: str, system: str = SYSTEM_ONE_SHOT,
    literal_newlines: bool = False,
) -> str:
    head = LLAMA2_ONE_SHOT.split("{example_bt}")[0].format(system=system, example_description=example_description)
    tail = LLAMA2_ONE_SHOT.split("{example_bt}")[1].format(task=task)
    if literal_newlines:
        head, tail = head.replace("\n", "\\n"), tail.replace("\n", "\\n")
    return head + example_bt + tail  # the example tree is inserted as written


def user_nodes(palette: Palette | None, only: list[str] | None = None):
    if palette is None:
        return []
    ms = [m for m in palette.user.values() if m.category in ("Action", "Condition")]
    if only:
        want = {a.lower() for a in only}
        ms = [m for m in ms if m.name.lower() in want]
    return ms


def render_palette(palette: Palette | None, only: list[str] | None = None) -> str:
    """The palette's actions and conditions with their ports, one per line:
    ``Action MoveTo(x: double, y: double)``; output ports are marked ``out``."""
    lines = []
    for m in user_nodes(palette, only):
        ports = []
        for p in m.ports.values():
            s = p.name
            if p.direction != "input":
                s += f" {('out' if p.direction == 'output' else 'inout')}"
            if p.type:
                s += f": {p.type}"
            ports.append(s)
        lines.append(f"{m.category} {m.name}({', '.join(ports)})")
    return "\n".join(lines)


def available_actions_sentence(palette: Palette | None, only: list[str] | None = None) -> str:
    names = [m.name for m in user_nodes(palette, only)]
    return ("The available actions are: " + ", ".join(f'"{n}"' for n in names)) if names else ""


@dataclass
class Example:
    description: str
    tree: str


@dataclass
class PromptParts:
    """What goes into a prompt, before a model's format is applied."""

    description: str
    palette: Palette | None = None
    actions: list[str] | None = None
    example: Example | None = None  # one-shot
    history: list[tuple[str, str]] = field(default_factory=list)  # (assistant answer, user follow-up)
    ports_in_prompt: bool | None = None  # None: chat style yes, llama2 style no (byte-for-byte paper)


def chat_user_text(description: str, palette: Palette | None, actions: list[str] | None, with_system: str | None,
                   ports: bool = True) -> str:
    """The single user message of the chat format (also the training format)."""
    parts = []
    if with_system:
        parts.append(with_system)
    parts.append(description.strip())
    nodes = render_palette(palette, actions) if ports else ""
    if nodes:
        parts.append("Nodes:\n" + nodes)
    parts.append(OUTPUT_HINT)
    return "\n\n".join(parts)


def build_messages(parts: PromptParts) -> list[dict]:
    """Chat messages (system folded into the first user turn: Gemma has no system role)."""
    ports = True if parts.ports_in_prompt is None else parts.ports_in_prompt
    msgs = []
    system = SYSTEM_ONE_SHOT if parts.example else SYSTEM_ZERO_SHOT
    if parts.example:
        msgs.append({"role": "user", "content": chat_user_text(parts.example.description, parts.palette,
                                                                 parts.actions, system, ports)})
        msgs.append({"role": "assistant", "content": parts.example.tree.strip()})
        msgs.append({"role": "user", "content": chat_user_text(parts.description, parts.palette, parts.actions,
                                                                 None, ports)})
    else:
        msgs.append({"role": "user", "content": chat_user_text(parts.description, parts.palette, parts.actions,
                                                                 system, ports)})
    for answer, follow in parts.history:
        msgs.append({"role": "assistant", "content": answer.strip()})
        msgs.append({"role": "user", "content": follow})
    return msgs


def paper_task_text(parts: PromptParts) -> str:
    """The task text of the paper's prompts: the description as given; the
    palette's actions are appended in the paper's words only when the description
    does not already list them, and their ports only when asked for."""
    task = parts.description.strip()
    if parts.palette is not None and not _AVAILABLE_RE.search(task):
        sentence = available_actions_sentence(parts.palette, parts.actions)
        if sentence:
            task = f"{task} {sentence}"
    if parts.ports_in_prompt:
        nodes = render_palette(parts.palette, parts.actions)
        if nodes:
            task = f"{task}\nNodes:\n{nodes}"
    return task


def build_prompt(parts: PromptParts, style: str, tokenizer=None) -> str:
    """The full prompt text for a model style: llama2 | chat | plain."""
    if style == "llama2":
        task = paper_task_text(parts)
        if parts.example:
            ex = PromptParts(parts.example.description, parts.palette, parts.actions,
                             ports_in_prompt=parts.ports_in_prompt)
            s = llama2_one_shot(task, paper_task_text(ex), parts.example.tree.strip())
        else:
            s = llama2_zero_shot(task)
        for answer, follow in parts.history:
            s += f" {answer.strip()} </s><s>[INST] {follow} [/INST]"
        return s
    msgs = build_messages(parts)
    if style == "chat" and tokenizer is not None and getattr(tokenizer, "chat_template", None):
        return tokenizer.apply_chat_template(msgs, tokenize=False, add_generation_prompt=True)
    # plain: a minimal, explicit turn format for base models without a chat template
    out = []
    for m in msgs:
        tag = "User" if m["role"] == "user" else "Assistant"
        out.append(f"### {tag}:\n{m['content']}\n")
    out.append("### Assistant:\n")
    return "\n".join(out)


def encode_prompt(tokenizer, prompt: str) -> list[int]:
    """Token ids of a prompt; no second BOS when the text already starts with one."""
    bos = getattr(tokenizer, "bos_token", None)
    add = not (bos and prompt.startswith(bos))
    return tokenizer(prompt, add_special_tokens=add)["input_ids"]


def simulation_problems(sim: dict | None) -> str:
    """The repair request's problem lines for a simulation verdict (SimulationReport.to_dict()): the first
    failing seed's reason. The generator's repair loop and the data engine's repair pairs both use it, so the
    model is trained on the words it is later shown."""
    for s in (sim or {}).get("seeds") or []:
        if not s.get("passed"):
            reason = s.get("reason") or s.get("error") or "the task was not done"
            return f"- in simulation (seed {s.get('seed')}): {reason}"
    return "- the tree does not do the task in simulation"


def format_problems(diagnostics, index=None, limit: int = 8) -> str:
    lines = []
    for d in diagnostics[:limit]:
        where = ""
        if index is not None:
            line, col = index.position(d.span.start)
            where = f"line {line + 1}: "
        lines.append(f"- {where}{d.code}: {d.message}")
    if len(diagnostics) > limit:
        lines.append(f"- ... and {len(diagnostics) - limit} more")
    return "\n".join(lines)
