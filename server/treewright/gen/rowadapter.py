"""A second LoRA adapter for some rows of one decoding batch (the search's "mix").

The search decodes K candidates as one batch. With a mix adapter, some of those rows decode as if the
model carried that adapter instead of its own, in the same batch and at nearly the same cost: the model's
own adapter stays merged into its weights, and each LoRA-targeted linear layer gets a forward hook that
adds, on the marked rows only, the low-rank difference between the two adapters,

    y += x A^T B^T,   A = [A_mix; A_own],   B = [s_mix B_mix, -s_own B_own]

(s = lora_alpha / r, or lora_alpha / sqrt(r) with rsLoRA). So one row computes (W + D_own) x and a
marked row (W + D_own + D_mix - D_own) x = (W + D_mix) x, the difference in float32. The hooks do
not exist while no rows are marked (``rows(None)`` takes them off), so one sample (``--samples 1``)
decodes exactly as without the mix.

Only plain LoRA (no DoRA, no LoRA bias, no embedding or conv targets) is taken; anything else gets a
ModelError that says so. Importing this module does not import torch.
"""
from __future__ import annotations

import json
import math
from pathlib import Path


class RowAdapterError(ValueError):
    """An adapter the row mix cannot take: the message says why and what to do."""


def lora_factors(adapter: Path) -> dict[str, tuple[object, object, float]]:
    """{module path in the causal LM: (A (r, in), B (out, r), scaling)} of a peft LoRA folder, in float32."""
    import torch
    from safetensors.torch import load_file

    cfg_file = adapter / "adapter_config.json"
    try:
        cfg = json.loads(cfg_file.read_text())
    except (OSError, ValueError) as e:
        raise RowAdapterError(f"{cfg_file}: {e}") from e
    if cfg.get("peft_type", "LORA") != "LORA" or cfg.get("use_dora") or cfg.get("lora_bias"):
        raise RowAdapterError(f"{adapter}: only plain LoRA adapters can be mixed by rows (no DoRA, no LoRA bias)")
    if cfg.get("rank_pattern") or cfg.get("alpha_pattern"):
        raise RowAdapterError(f"{adapter}: per-module ranks or alphas are not supported by the row mix")
    r, alpha = int(cfg["r"]), float(cfg["lora_alpha"])
    scale = alpha / math.sqrt(r) if cfg.get("use_rslora") else alpha / r
    weights = adapter / "adapter_model.safetensors"
    if not weights.is_file():
        raise RowAdapterError(f"{adapter}: no adapter_model.safetensors")
    w = load_file(str(weights))
    out: dict[str, tuple[object, object, float]] = {}
    for k, a in w.items():
        if not k.endswith(".lora_A.weight"):
            continue
        kb = k[: -len(".lora_A.weight")] + ".lora_B.weight"
        if kb not in w:
            raise RowAdapterError(f"{adapter}: {k} has no matching lora_B")
        path = k[: -len(".lora_A.weight")].removeprefix("base_model.model.")
        if a.dim() != 2:
            raise RowAdapterError(f"{adapter}: {k} is not a linear layer's LoRA")
        out[path] = (a.to(torch.float32), w[kb].to(torch.float32), scale)
    if not out:
        raise RowAdapterError(f"{adapter}: no LoRA weights found")
    return out


class RowAdapter:
    """Hooks on a model's linear layers adding the mix adapter's difference on the marked rows."""

    def __init__(self, model, mix: Path, own: Path | None):
        import torch

        self.path = Path(mix)
        self._mask = None
        mods = dict(model.named_modules())
        theirs = lora_factors(self.path)
        mine = lora_factors(Path(own)) if own is not None else {}
        self.handles = []
        self._layers = []
        # the factors and the difference stay float32 (measured: bf16 products this small cost more on CPU)
        self.factor_bytes = 0
        for path in sorted(set(theirs) | set(mine)):
            mod = mods.get(path)
            if mod is None:
                raise RowAdapterError(f"{self.path}: the model has no layer {path} (an adapter for another model?)")
            As, Bs = [], []
            if path in theirs:
                a, b, s = theirs[path]
                As.append(a)
                Bs.append(s * b)
            if path in mine:
                a, b, s = mine[path]
                As.append(a)
                Bs.append(-s * b)
            A = torch.cat(As, 0).contiguous()  # (r, in)
            Bt = torch.cat(Bs, 1).t().contiguous()  # (r, out)
            self.factor_bytes += (A.numel() + Bt.numel()) * A.element_size()
            self._layers.append((mod, self._hook(A, Bt)))
        self.layers = len(self._layers)

    def _hook(self, A, Bt):
        import torch

        def hook(_mod, inp, out):
            h = torch.nn.functional.linear(inp[0].to(torch.float32), A)
            h.mul_(self._mask.view(-1, *([1] * (h.dim() - 1))))
            return out.add_(torch.matmul(h, Bt))  # in place: the layer's fresh output, cast back to its dtype

        return hook

    def rows(self, flags) -> None:
        """Mark the rows of the next forward calls (a list of bools, one per batch row); None or no True: no
        row, and the hooks are taken off (a model without marked rows runs exactly as without the mix)."""
        import torch

        if flags is None or not any(flags):
            self._mask = None
            for h in self.handles:
                h.remove()
            self.handles = []
            return
        self._mask = torch.tensor([1.0 if f else 0.0 for f in flags], dtype=torch.float32)
        if not self.handles:
            self.handles = [mod.register_forward_hook(hook) for mod, hook in self._layers]
