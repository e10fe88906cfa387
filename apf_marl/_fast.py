"""Small numpy helpers for hot paths (np.clip's dispatch costs more than the work on tiny arrays)."""

from __future__ import annotations

import numpy as np


def clip(x, lo, hi):
    """``np.clip`` for the hot paths: min(max(x, lo), hi)."""
    return np.minimum(np.maximum(x, lo), hi)
