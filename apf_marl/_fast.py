"""Small numpy helpers for hot paths (np.clip's dispatch costs more than the work on tiny arrays)."""

from __future__ import annotations

import numpy as np


def clip(x, lo, hi):
    """``np.clip`` for the hot paths: min(max(x, lo), hi)."""
    return np.minimum(np.maximum(x, lo), hi)


def stack_last(*arrays):
    """``np.stack(arrays, axis=-1)``, at a third of its dispatch cost when the shapes agree."""
    shape = arrays[0].shape
    if any(a.shape != shape for a in arrays[1:]):
        return np.stack(np.broadcast_arrays(*arrays), axis=-1)
    return np.concatenate([a[..., None] for a in arrays], axis=-1)
