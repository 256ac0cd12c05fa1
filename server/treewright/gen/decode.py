"""Decoding K samples of one prompt as one batch, under the palette's grammar.

    decode_batch(lm, prompt, k=4, ebnf=..., temperature=0.8, ...) -> [Completion, ...]

The prompt is run once; its KV cache is then repeated for the K rows, so the samples share the prompt's
cost and every further token costs one batched forward pass (on CPU a batch of 4 costs little more than
one row: the weights are read once per step). Row 0 is greedy (argmax), so ``k=1`` is exactly the
greedy decode; rows 1..K-1 are sampled at ``temperature`` with nucleus filtering (top-p), each from its
own seeded generator, so a run is reproducible. Each row has its own xgrammar matcher: the bitmask of
the tokens the grammar allows is filled per row and applied to the batch's logits in place. A row ends
at a stop token (or when its grammar is complete); finished rows are dropped from the batch.

Cancellation is checked between tokens (raises treewright.cancel.Cancelled); past ``deadline`` every
row stops with reason "time".
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from typing import Callable

from ..cancel import Cancelled
from . import prompts as P

Progress = Callable[[str, "float | None"], None]


@dataclass
class Completion:
    text: str
    new_tokens: int
    stop: str  # eos | max_tokens | time
    greedy: bool


def stop_token_ids(tokenizer, style: str) -> list[int]:
    ids = []
    if tokenizer.eos_token_id is not None:
        ids.append(tokenizer.eos_token_id)
    if style == "chat":
        for t in ("<end_of_turn>", "<|eot_id|>", "<|im_end|>", "<|end|>"):
            tid = tokenizer.convert_tokens_to_ids(t)
            if isinstance(tid, int) and tid != tokenizer.unk_token_id and tid >= 0 and tid not in ids:
                ids.append(tid)
    return ids


def vocab_size(model) -> int:
    emb = model.get_output_embeddings()
    return int(emb.weight.shape[0]) if emb is not None else int(model.config.vocab_size)


def _sample(logits, temperature: float, top_p: float, gen):
    import torch

    probs = torch.softmax(logits / max(temperature, 1e-5), dim=-1)
    if top_p < 1.0:
        sp, si = torch.sort(probs, descending=True)
        keep = torch.cumsum(sp, dim=-1) - sp < top_p
        keep[0] = True
        sp = sp * keep
        j = int(torch.multinomial(sp / sp.sum(), 1, generator=gen))
        return int(si[j])
    return int(torch.multinomial(probs, 1, generator=gen))


def decode_batch(lm, prompt: str, *, k: int = 1, ebnf: str | None, max_new_tokens: int, temperature: float,
                 seed: int, top_p: float = 0.95, greedy_first: bool = True, cancel: threading.Event | None = None,
                 deadline: float | None = None, progress: Progress | None = None) -> tuple[list[Completion], int]:
    """K completions of one prompt (row 0 greedy) and the prompt's token count."""
    import torch

    from .grammar import GRAMMARS

    tok, model = lm.tokenizer, lm.model
    stops = stop_token_ids(tok, lm.prompt_style)
    ids = P.encode_prompt(tok, prompt)
    n_prompt = len(ids)
    V = vocab_size(model)
    k = max(1, int(k))
    matchers, bitmask = None, None
    if ebnf is not None:
        import xgrammar as xgr

        compiled = GRAMMARS.compiled(tok, V, stops, ebnf)
        matchers = [xgr.GrammarMatcher(compiled) for _ in range(k)]
        bitmask = xgr.allocate_token_bitmask(k, compiled.tokenizer_info.vocab_size)
    gens = []
    for i in range(k):
        g = torch.Generator()
        g.manual_seed(int(seed) * 1009 + i)
        gens.append(g)
    outs: list[list[int]] = [[] for _ in range(k)]
    why = ["max_tokens"] * k
    live = list(range(k))  # rows still decoding, in batch order
    pad = tok.pad_token_id if tok.pad_token_id is not None else (stops[0] if stops else 0)
    t0 = time.time()

    def check():
        if cancel is not None and cancel.is_set():
            raise Cancelled()

    with lm.lock, torch.no_grad():
        check()
        out = model(input_ids=torch.tensor([ids], device=lm.device), use_cache=True)
        cache = out.past_key_values
        logits = out.logits[:, -1, :].float()
        if k > 1:
            cache.batch_repeat_interleave(k)
            logits = logits.expand(k, -1).clone()
        for step in range(max_new_tokens):
            check()
            if deadline is not None and time.time() > deadline:
                for i in live:
                    why[i] = "time"
                break
            if matchers is not None:
                import xgrammar as xgr

                for b, i in enumerate(live):
                    matchers[i].fill_next_token_bitmask(bitmask, b)
                xgr.apply_token_bitmask_inplace(logits, bitmask[: len(live)].to(logits.device))
            chosen = []
            for b, i in enumerate(live):
                row = logits[b, :V] if logits.shape[-1] > V else logits[b]
                if (i == 0 and greedy_first) or temperature <= 0:
                    t = int(torch.argmax(row))
                else:
                    t = _sample(row, temperature, top_p, gens[i])
                chosen.append(t)
            keep = []
            for b, (i, t) in enumerate(zip(live, chosen)):
                if matchers is not None and not matchers[i].accept_token(t):
                    why[i] = "grammar"  # cannot happen under the mask; stop the row rather than loop
                    continue
                if t in stops:
                    why[i] = "eos"
                    continue
                outs[i].append(t)
                if matchers is not None and matchers[i].is_terminated():
                    why[i] = "eos"
                    continue
                keep.append(b)
            if progress and (step + 1) % 32 == 0:
                dt = max(1e-6, time.time() - t0)
                n = sum(len(o) for o in outs)
                progress(f"generating: {max(len(o) for o in outs)} tokens, {len(live)} of {k} samples, "
                         f"{n / dt:.1f} tokens/s", None)
            if not keep:
                live = []
                break
            if len(keep) < len(live):
                cache.batch_select_indices(torch.tensor(keep, device=lm.device))
            nxt = [chosen[b] for b in keep]
            live = [live[b] for b in keep]
            out = model(input_ids=torch.tensor(nxt, device=lm.device)[:, None], past_key_values=cache, use_cache=True)
            cache = out.past_key_values
            logits = out.logits[:, -1, :].float()
    res = []
    for i in range(k):
        text = tok.decode([t for t in outs[i] if t not in stops and t != pad], skip_special_tokens=True)
        res.append(Completion(text, len(outs[i]), "eos" if why[i] == "grammar" else why[i],
                              (i == 0 and greedy_first) or temperature <= 0))
    return res, n_prompt
