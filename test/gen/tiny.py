"""A tiny causal LM built offline: a byte-level BPE tokenizer trained on a few
strings and a random-init LlamaForCausalLM, saved with save_pretrained so the
tests go through the real loading path (backend.resolve_model/load_model)."""
from __future__ import annotations

from pathlib import Path

CORPUS = [
    '<root BTCPP_format="4" main_tree_to_execute="MainTree">',
    '<BehaviorTree ID="MainTree">', "</BehaviorTree>", "</root>",
    "<Sequence>", "</Sequence>", "<Fallback>", "</Fallback>", '<MoveTo x="1" y="2"/>',
    '<RetryUntilSuccessful num_attempts="3">', "<Inverter>", "<ReactiveSequence>",
    "The behavior tree represents a mobile robot tasked to visit locations.",
    "You will be provided a summary of a task performed by a robot.",
    "Nodes: Action MoveTo(x: double, y: double) Condition IsClear",
    "[INST] <<SYS>> <</SYS>> [/INST] <start_of_turn>user model<end_of_turn>",
]
LLAMA_CHAT_TEMPLATE = (
    "{{ bos_token }}{% for m in messages %}{% if m['role'] == 'user' %}[INST] {{ m['content'] }} [/INST]"
    "{% else %} {{ m['content'] }} {{ eos_token }}{% endif %}{% endfor %}"
)


def build_tiny_model(folder: Path, seed: int = 0, chat_template: str | None = LLAMA_CHAT_TEMPLATE,
                     hidden: int = 32, layers: int = 2) -> Path:
    import torch
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, trainers
    from transformers import LlamaConfig, LlamaForCausalLM, PreTrainedTokenizerFast

    folder = Path(folder)
    tk = Tokenizer(models.BPE(unk_token=None))
    tk.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    tk.decoder = decoders.ByteLevel()
    trainer = trainers.BpeTrainer(vocab_size=400, special_tokens=["<s>", "</s>", "<pad>"],
                                  initial_alphabet=pre_tokenizers.ByteLevel.alphabet(), show_progress=False)
    tk.train_from_iterator(CORPUS * 4, trainer)
    tok = PreTrainedTokenizerFast(tokenizer_object=tk, bos_token="<s>", eos_token="</s>", pad_token="<pad>")
    if chat_template:
        tok.chat_template = chat_template
    torch.manual_seed(seed)
    cfg = LlamaConfig(vocab_size=len(tok), hidden_size=hidden, intermediate_size=hidden * 2,
                      num_hidden_layers=layers, num_attention_heads=4, num_key_value_heads=2,
                      max_position_embeddings=4096, bos_token_id=tok.bos_token_id, eos_token_id=tok.eos_token_id,
                      pad_token_id=tok.pad_token_id, tie_word_embeddings=False)
    model = LlamaForCausalLM(cfg)
    folder.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(folder)
    tok.save_pretrained(folder)
    return folder


def memorize(folder: Path, out: Path, prompt: str, answer: str, steps: int = 150, lr: float = 1e-2) -> Path:
    """Fully fine-tune the tiny model until greedy decoding of ``prompt`` gives
    ``answer`` (+ EOS); saved to ``out`` as a normal model folder."""
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    tok = AutoTokenizer.from_pretrained(folder)
    model = AutoModelForCausalLM.from_pretrained(folder)
    p = tok(prompt, add_special_tokens=not prompt.startswith(tok.bos_token))["input_ids"]
    a = tok(answer, add_special_tokens=False)["input_ids"] + [tok.eos_token_id]
    ids = torch.tensor([p + a])
    labels = ids.clone()
    labels[0, : len(p)] = -100
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    model.train()
    for _ in range(steps):
        loss = model(input_ids=ids, labels=labels).loss
        opt.zero_grad()
        loss.backward()
        opt.step()
        if float(loss.detach()) < 0.01:
            break
    model.eval()
    model.save_pretrained(out)
    tok.save_pretrained(out)
    return Path(out)


def memorize_pairs(folder: Path, out: Path, pairs: list[tuple[str, str]], steps: int = 300, lr: float = 1e-2) -> Path:
    """Like ``memorize``, for several (prompt, answer) pairs at once."""
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    tok = AutoTokenizer.from_pretrained(folder)
    model = AutoModelForCausalLM.from_pretrained(folder)
    batch = []
    for prompt, answer in pairs:
        p = tok(prompt, add_special_tokens=not prompt.startswith(tok.bos_token))["input_ids"]
        a = tok(answer, add_special_tokens=False)["input_ids"] + [tok.eos_token_id]
        ids = torch.tensor([p + a])
        labels = ids.clone()
        labels[0, : len(p)] = -100
        batch.append((ids, labels))
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    model.train()
    for _ in range(steps):
        total = 0.0
        for ids, labels in batch:
            loss = model(input_ids=ids, labels=labels).loss
            opt.zero_grad()
            loss.backward()
            opt.step()
            total = max(total, float(loss.detach()))
        if total < 0.01:
            break
    model.eval()
    model.save_pretrained(out)
    tok.save_pretrained(out)
    return Path(out)
