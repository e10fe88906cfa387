"""Angles wrapped to [−π, π): the one rule of the world, the controllers, the rewards and the metrics.

``wrap_angle`` takes arrays (numpy); ``wrap_angle_scalar`` is its kernel twin for one float.  Both
compute ``(a + π) mod 2π − π`` in the same order (numba's float ``%`` follows Python's rule, the
divisor's sign, which is numpy's ``mod`` too), so the kernels and their numpy references agree
bit for bit.
"""

from __future__ import annotations

import math

import numpy as np

from apf_marl._jit import njit

__all__ = ["wrap_angle", "wrap_angle_scalar"]


def wrap_angle(angle: np.ndarray | float) -> np.ndarray:
    """``angle`` (radians, any shape) wrapped to [−π, π)."""
    return np.mod(np.asarray(angle) + np.pi, 2.0 * np.pi) - np.pi


@njit
def wrap_angle_scalar(angle: float) -> float:
    """One angle (radians) wrapped to [−π, π): :func:`wrap_angle` in a kernel."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
