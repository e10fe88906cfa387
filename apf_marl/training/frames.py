"""The UAV's heading frame (x forward, y left, z up), shared by the policy's input blocks."""

from __future__ import annotations

import numpy as np

__all__ = ["to_heading_frame", "to_heading_frame_3d"]


def to_heading_frame(xy: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
    """Rotate ``(..., 2)`` world vectors by −φ; ``cos``/``sin`` broadcast over the leading axes."""
    x, y = xy[..., 0], xy[..., 1]
    return np.stack([cos * x + sin * y, -sin * x + cos * y], axis=-1)


def to_heading_frame_3d(v: np.ndarray, cos: np.ndarray, sin: np.ndarray, scale: float) -> np.ndarray:
    """``(..., 3)`` world vectors: horizontal part rotated by −φ, z kept, all divided by ``scale``."""
    return np.concatenate([to_heading_frame(v[..., 0:2], cos, sin), v[..., 2:3]], axis=-1) / scale
