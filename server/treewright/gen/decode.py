"""Decoding K samples of one prompt as one batch, under the palette's grammar.

    decode_batch(lm, prompt, k=4, ebnf=..., temperature=0.8, ...) -> [Completion, ...]

The prompt is run once; its KV cache is then repeated for the K rows, so the samples share the prompt's
cost and every further token costs one batched forward pass (on CPU a batch of 4 costs little more than
one row: the weights are read once per step). Row 0 is greedy (argmax), so ``k=1`` is exactly the
greedy decode; rows 1..K-1 are sampled at ``temperature`` with nucleus filtering (top-p), each from its
own seeded generator, so a run is reproducible; row i is sampled at temperature T * (1 + spread * (i - 1))
over the tokens the grammar allows (no top-p cut by default: a fine-tuned model puts more than 0.95 on its
top token at most steps, and a nucleus would make every row the greedy one). Each row has its own xgrammar matcher: the bitmask of
the tokens the grammar allows is filled per row and applied to the batch's logits in place. A row ends
at a stop token (or when its grammar is complete); finished rows are dropped from the batch.

Cancellation is checked between tokens (raises treewright.cancel.Cancelled); past ``deadline`` every
row stops with reason "time".
"""
from __future__ import annotations

import os
import re
import threading
import time
from dataclasses import dataclass
from typing import Callable

from ..cancel import Cancelled
from . import prompts as P
from .backend import attention_dtype
from .grammar import GRAMMARS
from .kvcache import grow_in_place

Progress = Callable[[str, "float | None"], None]


@dataclass
class Completion:
    text: str
    new_tokens: int
    stop: str  # eos | max_tokens | time
    greedy: bool
    mix: bool = False  # decoded with the mix adapter (gen/rowadapter.py)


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


class _Head:
    """The output head computed only for the tokens the grammar allows at this step.

    Gemma 3 270M's head is 168M of its 268M parameters (a 262,144-token vocabulary); under a grammar
    most steps allow a handful of tokens (a tag name, a quote, a grounded value), so the decoder runs
    as usual and the head multiplies the hidden state by the allowed rows only. When a step allows
    more than ``max_rows`` tokens (free text) the full head runs and the mask is applied: the same
    logits either way (up to float summation order), so greedy decoding picks the same tokens."""

    def __init__(self, model, vocab: int, max_rows: int = 8192):
        import numpy as np

        base = model.get_base_model() if hasattr(model, "get_base_model") else model
        self.decoder = base.model
        lin = base.get_output_embeddings()
        self.weight = lin.weight
        self.bias = getattr(lin, "bias", None)
        cfg = getattr(base, "config", None)
        self.softcap = getattr(cfg, "final_logit_softcapping", None)
        self.V = vocab
        self.max_rows = max_rows
        self._np = np

    def _cap(self, x):
        import torch

        if self.softcap:
            x = torch.tanh(x / self.softcap) * self.softcap
        return x

    def allowed_logits(self, h, mask_row):
        """(token ids or None for all, logits over them) for one row's hidden state and bitmask."""
        import torch

        np = self._np
        words = mask_row.numpy()
        nz = np.flatnonzero(words)  # the 32-bit words with any allowed token: few under a grammar
        r, c = np.nonzero(np.unpackbits(words[nz].view(np.uint8), bitorder="little").reshape(len(nz), 32))
        idx = nz[r] * 32 + c
        idx = idx[idx < self.V]
        if len(idx) <= self.max_rows:
            ti = torch.from_numpy(idx).to(self.weight.device)
            x = self.weight.index_select(0, ti) @ h
            if self.bias is not None:
                x = x + self.bias.index_select(0, ti)
            return ti, self._cap(x.float())
        x = self.weight[: self.V] @ h
        if self.bias is not None:
            x = x + self.bias[: self.V]
        x = self._cap(x.float())
        blocked = torch.ones(self.V, dtype=torch.bool)
        blocked[torch.from_numpy(idx)] = False
        x[blocked.to(x.device)] = float("-inf")
        return None, x


def _own_running() -> int:
    """This process's threads in state R (running or runnable): torch's OpenMP workers spin for a while
    after a parallel region, and must not count as someone else's load."""
    n = 0
    try:
        for tid in os.listdir("/proc/self/task"):
            try:
                with open(f"/proc/self/task/{tid}/stat", encoding="ascii", errors="replace") as fh:
                    if fh.read().rsplit(")", 1)[1].split()[0] == "R":
                        n += 1
            except (OSError, IndexError):
                continue
    except OSError:
        return 1
    return max(1, n)


def runnable_now(samples: int = 5, gap_s: float = 0.002) -> int | None:
    """Threads of other processes the kernel has runnable (the 4th field of /proc/loadavg less this process's
    running threads): the least of ``samples`` readings ``gap_s`` apart, so a process that runs for a moment
    does not count and one that keeps a core busy does. None where there is no such file."""
    seen = []
    for i in range(max(1, samples)):
        try:
            with open("/proc/loadavg", encoding="ascii") as fh:
                total = int(fh.read().split()[3].split("/")[0])
        except (OSError, IndexError, ValueError):
            return None
        seen.append(max(0, total - _own_running()))
        if i + 1 < samples:
            time.sleep(gap_s)
    return min(seen)


def step_threads(cores: int | None = None, load: float | None = None, runnable: int | None = None) -> int | None:
    """Torch threads for the token-by-token steps (None: leave torch's setting).

    One token's matrix-vector products are too small to share well between cores, and when another
    CPU-bound process holds a core, torch's threads wait on each other at every layer: measured on 2 cores
    with one busy process beside, 14 tokens/s on 2 threads against 38 on 1 (the quiet figure is 47); with one
    per core, 11 against 19. So the steps leave a core to every other runnable thread: cores minus the
    others' runnable threads right now (runnable_now; at least 1), and one thread when the 1-minute load
    average is above 3/4 of the cores (where /proc gives no instant reading). TREEWRIGHT_DECODE_THREADS (a
    number) overrides both."""
    env = os.environ.get("TREEWRIGHT_DECODE_THREADS", "").strip()
    if env:
        try:
            n = int(env)
        except ValueError:
            n = 0
        return n if n > 0 else None
    cores = cores or os.cpu_count() or 1
    if cores <= 1:
        return None
    if runnable is None:
        runnable = runnable_now()
    if runnable is not None:
        return max(1, cores - runnable) if runnable > 0 else None
    if load is None:
        try:
            load = os.getloadavg()[0]
        except OSError:
            return None
    return 1 if load > 0.75 * cores else None


_TAG = re.compile(r"<(/?)([A-Za-z_][\w.:-]*)((?:\s+[\w.:-]+\s*=\s*(?:\"[^\"]*\"|'[^']*'))*)\s*(/?)>")
def _closing_ids(tok, V: int):
    """(ids whose token holds "</", ids whose token starts with "/"), found once per tokenizer from the raw
    vocabulary (SentencePiece and byte-level BPE both keep '<' and '/' as themselves) and kept on it."""
    ids = getattr(tok, "_treewright_closing_ids", None)
    if ids is None:
        import torch

        raw = tok.convert_ids_to_tokens(list(range(min(V, len(tok)))))
        close = [i for i, p in enumerate(raw) if p and "</" in p]
        slash = [i for i, p in enumerate(raw) if p and p.lstrip("\u2581\u0120 ").startswith("/")]
        ids = (torch.tensor(close, dtype=torch.long), torch.tensor(slash, dtype=torch.long))
        tok._treewright_closing_ids = ids
    return ids


class CoverGuard:
    """Keeps the tree's top control open until every node the description names is in the tree.

    Under the grammar a small model often ends a tree one step early: it closes the top Sequence or
    Fallback before the last named action ("... and finish by emptying the tray") is written. The
    guard follows each row's text (the open elements, the node tags written so far); while a named
    node is missing and the only elements open are <root>, <BehaviorTree> and the top control, the
    tokens that would close that control get ``penalty`` subtracted from their logits, so the model
    writes another child instead. It is a bias, not a mask: when closing is all the grammar allows
    (the control is full), closing stays the choice. It holds the control open at most ``max_holds``
    times (a model that wrote no named node in two more children would only repeat itself) and not
    past ``token_budget`` tokens (a tree cut off at the token limit is invalid). Names not in the
    palette are ignored (no tree can hold them)."""

    def __init__(self, tok, V: int, names: list[str], k: int, penalty: float = 30.0, max_holds: int = 2,
                 token_budget: int | None = None):
        self.tok = tok
        self.close_ids, self.slash_ids = _closing_ids(tok, V)
        self._text: dict[int, str] = {}
        self.names = list(dict.fromkeys(names))
        self.penalty = float(penalty)
        self.max_holds = max_holds
        self.token_budget = token_budget
        self.rows = [{"text": "", "pos": 0, "stack": [], "seen": set(), "n": 0, "children": 0, "held_at": -1, "holds": 0}
                     for _ in range(k)]

    def piece(self, token: int) -> str:
        t = self._text.get(token)
        if t is None:
            t = self._text[token] = self.tok.decode([token], skip_special_tokens=True)
        return t

    def missing(self, i: int) -> list[str]:
        return [n for n in self.names if n not in self.rows[i]["seen"]]

    def push(self, i: int, token: int) -> None:
        r = self.rows[i]
        r["text"] += self.piece(token)
        r["n"] += 1
        for m in _TAG.finditer(r["text"], r["pos"]):
            closing, name, _attrs, selfclosing = m.groups()
            if closing:
                if r["stack"]:
                    r["stack"].pop()
                    if len(r["stack"]) == 3:
                        r["children"] += 1  # a child of the top control ended
            else:
                r["seen"].add(name)
                if not selfclosing:
                    r["stack"].append(name)
                elif len(r["stack"]) == 3:
                    r["children"] += 1
            r["pos"] = m.end()

    def _would_close_top(self, i: int, piece: str) -> bool:
        r = self.rows[i]
        depth = len(r["stack"])
        for m in _TAG.finditer(r["text"][r["pos"]:] + piece):
            closing, _n, _a, selfclosing = m.groups()
            if closing:
                depth -= 1
                if depth < 3:
                    return True
            elif not selfclosing:
                depth += 1
        tail = (r["text"][r["pos"]:] + piece).rstrip()
        return depth == 3 and tail.endswith("</")

    def penalize(self, i: int, ids, logits) -> None:
        """Lower, in place, the logits of the tokens (``ids`` the allowed token ids, or None when
        ``logits`` spans the vocabulary) that would close the top control while a name is missing."""
        import torch

        r = self.rows[i]
        if len(r["stack"]) != 3 or not self.missing(i) or r["holds"] > self.max_holds:
            return
        if self.token_budget is not None and r["n"] >= self.token_budget:
            return  # past half the token limit: let the tree end rather than be cut off
        tail = r["text"][r["pos"]:]
        # a token that closes the control holds "</" (possibly after the end of a leaf's tag: "/></"),
        # or, right after a "<", starts with "/"
        cand = torch.cat([self.close_ids, self.slash_ids]) if tail.rstrip().endswith("<") else self.close_ids
        if ids is None:
            pos = cand
            toks = cand
        else:
            hit = torch.isin(ids, cand)
            pos = torch.nonzero(hit).flatten()
            toks = ids[pos]
        if len(pos) == 0:
            return
        bad = [j for j, t in zip(pos.tolist(), toks.tolist()) if self._would_close_top(i, self.piece(t))]
        if bad:
            bad_t = torch.tensor(bad, dtype=torch.long)
            if r["held_at"] != r["children"] and bool(logits[bad_t].max() >= logits.max()):
                # the model's first choice is to close: a hold (one per child written)
                r["held_at"] = r["children"]
                r["holds"] += 1
                if r["holds"] > self.max_holds:
                    return  # it was kept open max_holds times and wrote no named node: let it close
            logits[bad_t] -= self.penalty


def decode_batch(lm, prompt: str, *, k: int = 1, ebnf: str | None, max_new_tokens: int, temperature: float,
                 seed: int, top_p: float = 1.0, spread: float = 0.25, greedy_first: bool = True, pruned_head: bool = True, cancel: threading.Event | None = None,
                 deadline: float | None = None, progress: Progress | None = None,
                 sample_length_factor: float | None = 2.0, sample_length_slack: int = 64,
                 cover: list[str] | None = None, row_cap: int | None = None,
                 mix_rows: list[bool] | None = None) -> tuple[list[Completion], int]:
    """K completions of one prompt (row 0 greedy) and the prompt's token count.

    Once the greedy row has ended after n tokens, the sampled rows still running stop at
    max(``sample_length_factor`` * n, n + ``sample_length_slack``) tokens (reason "max_tokens"): a hot sample that loops would
    otherwise hold the whole batch to ``max_new_tokens``, and a tree that long is not the better tree.

    ``cover``: node names the tree must hold before its top control closes (CoverGuard); None: no guard.
    ``row_cap``: every row stops at that many tokens (reason "max_tokens"), for a batch without a greedy row
    whose length would set the cap (the search's later rounds pass the first round's).
    ``mix_rows``: one flag per row; the flagged rows decode with the model's mix adapter (``lm.row_adapter``,
    gen/rowadapter.py) in place of its own, the prompt too. Each group has its own greedy first row (when
    ``greedy_first``) and its own rising temperatures. Ignored where the model has no mix adapter."""
    import torch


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

    head = _Head(model, V) if (ebnf is not None and pruned_head) else None
    guard = CoverGuard(tok, V, cover, k, token_budget=max_new_tokens // 2) if cover else None

    mixer = getattr(lm, "row_adapter", None)
    group = [bool(f) for f in (mix_rows or [])[:k]] + [False] * max(0, k - len(mix_rows or []))
    mix = group if (mixer is not None and k > 1 and any(group)) else None
    if mix is None:
        group = [False] * k
    # a row's place in its group (the model's own rows, the mix adapter's rows): its greedy row and temperature
    place = [group[:i].count(group[i]) for i in range(k)]

    def is_greedy(i: int) -> bool:
        return (place[i] == 0 and greedy_first) or temperature <= 0

    def temp_of(i: int) -> float:
        """Sampled rows get rising temperatures (T, T(1+spread), ...): a fine-tuned model is so sure
        of itself that samples at one temperature mostly repeat the greedy tree."""
        first = 1 if greedy_first else 0
        return temperature * (1.0 + spread * max(0, place[i] - first))
    threads_before = torch.get_num_threads()
    steps_threads = step_threads() if lm.device == "cpu" else None
    try:
        with lm.lock, torch.no_grad():
            check()
            inp = torch.tensor([ids], device=lm.device)
            if mix is not None:
                inp = inp.repeat(2, 1)  # the prompt once under each adapter
                mixer.rows([False, True])
            if head is not None:
                out = head.decoder(input_ids=inp, use_cache=True)
                hidden = out.last_hidden_state[:, -1, :]
            else:
                out = model(input_ids=inp, use_cache=True)
                hidden = out.logits[:, -1, :].float()  # "hidden" is the logits themselves on the full-head path
            cache = out.past_key_values
            grow_in_place(cache, attention_dtype(model), spare=max_new_tokens + 1)
            if mix is not None:
                pick = torch.tensor([1 if f else 0 for f in mix], device=lm.device)
                cache.batch_select_indices(pick)
                hidden = hidden[pick].clone()
                mixer.rows(mix)  # the steps: one flag per row
            elif k > 1:
                cache.batch_repeat_interleave(k)
                hidden = hidden.expand(k, -1).clone()
            if steps_threads:
                torch.set_num_threads(steps_threads)  # the prompt ran on all threads; the steps on what suits the load
            for step in range(max_new_tokens):
                check()
                if deadline is not None and time.time() > deadline:
                    for i in live:
                        why[i] = "time"
                    break
                if matchers is not None:
                    for b, i in enumerate(live):
                        matchers[i].fill_next_token_bitmask(bitmask, b)
                chosen = []
                for b, i in enumerate(live):
                    greedy = is_greedy(i)
                    if head is not None:
                        idx, row = head.allowed_logits(hidden[b], bitmask[b])
                        if guard is not None:
                            guard.penalize(i, idx, row)
                        j = int(torch.argmax(row)) if greedy else _sample(row, temp_of(i), top_p, gens[i])
                        t = int(idx[j]) if idx is not None else j
                    else:
                        row = hidden[b:b + 1]
                        if matchers is not None:
                            import xgrammar as xgr

                            xgr.apply_token_bitmask_inplace(row, bitmask[b:b + 1].to(row.device))
                        row = row[0, :V]
                        if guard is not None:
                            row = row.clone()
                            guard.penalize(i, None, row)
                        t = int(torch.argmax(row)) if greedy else _sample(row, temp_of(i), top_p, gens[i])
                    chosen.append(t)
                keep = []
                cap = None
                if sample_length_factor and greedy_first and k > 1 and why[0] == "eos" and 0 not in live:
                    n0 = len(outs[0])
                    cap = max(int(sample_length_factor * n0), n0 + sample_length_slack)
                if row_cap is not None:
                    cap = row_cap if cap is None else min(cap, row_cap)
                for b, (i, t) in enumerate(zip(live, chosen)):
                    if matchers is not None and not matchers[i].accept_token(t):
                        why[i] = "grammar"  # cannot happen under the mask; stop the row rather than loop
                        continue
                    if t in stops:
                        why[i] = "eos"
                        continue
                    outs[i].append(t)
                    if guard is not None:
                        guard.push(i, t)
                    if matchers is not None and matchers[i].is_terminated():
                        why[i] = "eos"
                        continue
                    if cap is not None and len(outs[i]) >= cap:
                        continue  # stays "max_tokens": cut after the greedy row's length allows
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
                nxt = torch.tensor([chosen[b] for b in keep], device=lm.device)[:, None]
                if mix is not None and len(keep) < len(live):
                    mixer.rows([mix[live[b]] for b in keep])  # the mask follows the rows still decoding
                live = [live[b] for b in keep]
                if head is not None:
                    out = head.decoder(input_ids=nxt, past_key_values=cache, use_cache=True)
                    hidden = out.last_hidden_state[:, -1, :]
                else:
                    out = model(input_ids=nxt, past_key_values=cache, use_cache=True)
                    hidden = out.logits[:, -1, :].float()
                cache = out.past_key_values
    finally:
        torch.set_num_threads(threads_before)
        if mix is not None:
            mixer.rows(None)
    res = []
    for i in range(k):
        text = tok.decode([t for t in outs[i] if t not in stops and t != pad], skip_special_tokens=True)
        res.append(Completion(text, len(outs[i]), "eos" if why[i] == "grammar" else why[i], is_greedy(i),
                              group[i]))
    return res, n_prompt
