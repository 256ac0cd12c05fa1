"""bf16 linear layers with their weights prepacked for oneDNN, for decoding K rows at once on CPU.

``nn.Linear`` on a bf16 CPU tensor re-lays out its weight for oneDNN's kernel at every call, and the
plain kernel costs a batch of 4 rows about 1.5-1.7x one row on these cores (measured on the decoder's
seven projection shapes of Gemma 3 270M, 18 layers, 2 threads). The same weight packed once for a batch of
4 (``torch.ops.mkldnn._reorder_linear_weight``, the op torch's own compiler uses for CPU linear layers)
costs 4 rows about what one row costs. One row alone (a single greedy sample) still runs the plain kernel
on the plain weight, where the packed one measured 10-30 % slower, so ``--samples 1`` decodes exactly as
before. ``pack_linears`` swaps every bf16 ``nn.Linear`` of the decoder stack for a PackedLinear that holds
both (the packed copy costs 0.2 GB for Gemma 3 270M). The output head is left alone (decode.py reads its
rows directly).

Where torch has no oneDNN, the weight is not bf16, or the packed layer does not reproduce the plain one
on a probe input (within bf16 rounding), the layer stays as it was. TREEWRIGHT_PACKED_LINEAR=0 turns
this off.
"""
from __future__ import annotations

import functools
import os


def available() -> bool:
    import torch

    return (torch.backends.mkldnn.is_available() and hasattr(torch.ops.mkldnn, "_reorder_linear_weight")
            and hasattr(torch.ops.mkldnn, "_linear_pointwise"))


@functools.cache
def packed_linear_class():
    """The PackedLinear module class, built on first use (importing this module does not import torch)."""
    import torch

    class PackedLinear(torch.nn.Module):
        """y = x W^T + b with W prepacked for oneDNN (inference only: no gradient, no .to())."""

        def __init__(self, lin: torch.nn.Linear, batch: int):
            super().__init__()
            self.in_features, self.out_features = lin.in_features, lin.out_features
            self.batch = batch
            self.weight = lin.weight  # one row (greedy --samples 1) runs the plain kernel on it, as before
            self.bias = lin.bias
            self.packed = torch.ops.mkldnn._reorder_linear_weight(lin.weight.detach(), batch)

        def forward(self, x):
            if x.numel() == self.in_features:
                return torch.nn.functional.linear(x, self.weight, self.bias)
            if not x.is_contiguous():
                x = x.contiguous()
            return torch.ops.mkldnn._linear_pointwise(x, self.packed, self.bias, "none", [], "")

        def extra_repr(self) -> str:
            return f"in_features={self.in_features}, out_features={self.out_features}, packed for batch {self.batch}"

    return PackedLinear


def pack_linears(model, batch: int = 4) -> int:
    """Swap the bf16 nn.Linear layers of ``model.model`` (the decoder stack; the head stays) for PackedLinear.
    Returns how many were swapped (0 where oneDNN is missing, the setting is off, or nothing is bf16)."""
    import torch

    if os.environ.get("TREEWRIGHT_PACKED_LINEAR", "").strip() == "0" or not available():
        return 0
    stack = getattr(model, "model", None)
    if stack is None:
        return 0
    cls = packed_linear_class()
    n = 0
    for parent in list(stack.modules()):
        for name, child in list(parent.named_children()):
            if type(child) is not torch.nn.Linear or child.weight.dtype != torch.bfloat16 or child.weight.device.type != "cpu":
                continue
            try:
                new = cls(child, batch)
                probe = torch.randn(2, child.in_features, generator=torch.Generator().manual_seed(n)).to(torch.bfloat16)
                with torch.no_grad():
                    want = torch.nn.functional.linear(probe, child.weight, child.bias).float()
                    got = new(probe).float()
                if got.shape != want.shape or not torch.allclose(got, want, rtol=2e-2, atol=2e-2):
                    continue
            except RuntimeError:
                continue  # this torch's oneDNN cannot pack it: the plain layer stays
            setattr(parent, name, new)
            n += 1
    return n
