"""A KV cache that grows in place, for decoding token by token.

transformers' DynamicCache appends each token's keys and values with ``torch.cat``: every step copies the
whole cache of every layer, and a bf16 model whose attention runs in float32 on CPU
(backend._sdpa_fp32) then casts the whole cache to float32 again. With K rows decoded as one batch both
copies grow K times (measured: a third of a K = 4 step). ``grow_in_place(cache, dtype)`` swaps the layers
of a filled DynamicCache for ones that keep their keys and values in a preallocated buffer (capacity
doubled when full), already in the attention's dtype; each step writes one position and hands attention
a view. The values are the same (bf16 -> float32 is exact), so the logits are the same bits.

Sliding-window layers keep transformers' rule: the cache holds the last ``window - 1`` positions and a
step sees those plus its own.
"""
from __future__ import annotations

import functools


class _InPlace:
    """Mixin over DynamicLayer / DynamicSlidingWindowLayer: ``self.keys`` / ``self.values`` are views of
    ``[:, :, :n]`` of the buffers, so everything that reads them (sequence length, masks) works unchanged."""

    _n: int

    def _adopt(self, keys, values, dtype, spare: int) -> None:
        b, h, n, d = keys.shape
        self._kb = keys.new_empty((b, h, n + spare, d), dtype=dtype)
        self._vb = values.new_empty((b, h, n + spare, values.shape[-1]), dtype=dtype)
        self._kb[:, :, :n].copy_(keys)
        self._vb[:, :, :n].copy_(values)
        self._n = n
        self.dtype = dtype
        self._views()

    def _views(self) -> None:
        self.keys = self._kb[:, :, : self._n]
        self.values = self._vb[:, :, : self._n]

    def _grow(self, need: int) -> None:
        cap = self._kb.shape[2]
        if need <= cap:
            return
        new = max(need, 2 * cap)
        for name in ("_kb", "_vb"):
            old = getattr(self, name)
            buf = old.new_empty((old.shape[0], old.shape[1], new, old.shape[3]))
            buf[:, :, : self._n].copy_(old[:, :, : self._n])
            setattr(self, name, buf)

    def update(self, key_states, value_states, *args, **kwargs):
        m = key_states.shape[-2]
        sliding = self.is_sliding
        if sliding:
            self.cumulative_length += m
        self._grow(self._n + m)
        n = self._n
        self._kb[:, :, n: n + m].copy_(key_states)
        self._vb[:, :, n: n + m].copy_(value_states)
        self._n = n + m
        full_k, full_v = self._kb[:, :, : self._n], self._vb[:, :, : self._n]
        keep = self.sliding_window - 1 if sliding else None
        if keep is not None and self._n > keep:
            # the step sees everything written; the cache keeps the last window - 1 (moved to the front)
            full_k, full_v = full_k.clone(), full_v.clone()
            self._kb[:, :, :keep].copy_(full_k[:, :, -keep:])
            self._vb[:, :, :keep].copy_(full_v[:, :, -keep:])
            self._n = keep
        self._views()
        return full_k, full_v

    def crop(self, tokens_to_remove: int) -> None:
        if tokens_to_remove > 0:
            raise ValueError("crop takes a negative count (tokens to remove)")
        self._n = max(0, self._n + tokens_to_remove)
        self._views()

    def reorder_cache(self, beam_idx) -> None:
        self.batch_select_indices(beam_idx.to(self._kb.device))

    def batch_repeat_interleave(self, repeats: int) -> None:
        self._kb = self._kb.repeat_interleave(repeats, dim=0)
        self._vb = self._vb.repeat_interleave(repeats, dim=0)
        self._views()

    def batch_select_indices(self, indices) -> None:
        self._kb = self._kb[indices]
        self._vb = self._vb[indices]
        self._views()


@functools.cache
def layer_classes():
    """(dynamic, sliding, in-place dynamic, in-place sliding) layer classes; built on first use, so importing
    this module (the language server does, through gen/api) does not import torch."""
    from transformers.cache_utils import DynamicLayer, DynamicSlidingWindowLayer

    class InPlaceLayer(_InPlace, DynamicLayer):
        pass

    class InPlaceSlidingLayer(_InPlace, DynamicSlidingWindowLayer):
        pass

    return DynamicLayer, DynamicSlidingWindowLayer, InPlaceLayer, InPlaceSlidingLayer


def grow_in_place(cache, dtype=None, spare: int = 256) -> bool:
    """Swap, in place, the filled layers of a DynamicCache for InPlace ones holding ``dtype`` (None: the
    cache's own) with room for ``spare`` more positions. False (cache untouched) where a layer is of another
    kind (static, quantized, offloaded: they have their own storage), not filled yet, or recording its past
    (assisted decoding's crop protocol)."""
    DynamicLayer, DynamicSlidingWindowLayer, InPlaceLayer, InPlaceSlidingLayer = layer_classes()
    layers = getattr(cache, "layers", None)
    if not layers or getattr(cache, "offloading", False):
        return False
    if any(type(l) not in (DynamicLayer, DynamicSlidingWindowLayer) or not l.is_initialized or l.keys is None
           or l.keys.dim() != 4 or getattr(l, "record_past", False) for l in layers):
        return False
    for i, old in enumerate(layers):
        if type(old) is DynamicSlidingWindowLayer:
            new = InPlaceSlidingLayer(sliding_window=old.sliding_window)
            new.cumulative_length = old.cumulative_length
            new._sliding_window_tensor = old._sliding_window_tensor
        else:
            new = InPlaceLayer()
        new.is_initialized = True
        new.device = old.keys.device
        new._adopt(old.keys, old.values, dtype or old.keys.dtype, spare)
        layers[i] = new
    return True
