"""``exp``, ``tanh``, ``arctan2`` and ``power`` of float64 arrays with the C library's results.

numpy (≥ 1.22) evaluates these four with its own SIMD code on CPUs that have AVX2 or AVX-512
and with the C library's elsewhere, and the two disagree in the last bit for many arguments
(measured with numpy 2.4 on 300 000 random arguments, AVX-512 against the C library: ``exp``
13 851, ``tanh`` 81 363, ``arctan2`` 23 186, ``power`` 15 692 differ; ``sin``, ``cos`` and
``sqrt`` agree).  A last bit is enough to move a trajectory, so with numpy's versions every
published number would depend on the CPU it was computed on.  The controllers therefore take
these functions from here: the same C library calls as Python's :mod:`math` and the compiled
kernels (numba calls the C library too), element by element.  With the kernels enabled the
loop runs compiled; otherwise it runs over Python floats (a few µs for the arrays of one step).
Results follow numpy's conventions where :mod:`math` raises: overflow gives ±inf, a negative
base to a fractional power nan.
"""

from __future__ import annotations

import math

import numpy as np

from apf_marl import _jit

__all__ = ["arctan2", "exp", "power", "tanh"]


def _exp(x: float) -> float:
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf


def _pow(x: float, y: float) -> float:
    try:
        return math.pow(x, y)
    except OverflowError:
        return math.copysign(math.inf, x) if x < 0 and y == int(y) and int(y) % 2 else math.inf
    except ValueError:  # a negative base to a fractional power, or 0 to a negative one
        return math.inf if x == 0.0 else math.nan


_EXP, _TANH, _ATAN2, _POW = 0, 1, 2, 3


@_jit.njit
def _kernel(op, a, b):
    """``op`` (one of the constants above) of ``a`` and ``b`` element by element, flat; ``b`` of
    size 1 pairs its one value with every element of ``a`` (unary ``op``s ignore ``b``)."""
    out = np.empty(a.size)
    single = b.size == 1
    for i in range(a.size):
        v, w = a[i], b[0] if single else b[i]
        if op == _EXP:
            out[i] = math.exp(v)
        elif op == _TANH:
            out[i] = math.tanh(v)
        elif op == _ATAN2:
            out[i] = math.atan2(v, w)
        else:
            out[i] = v**w
    return out


def _float_array(a: np.ndarray | float) -> np.ndarray:
    return a if type(a) is np.ndarray and a.dtype == np.float64 else np.asarray(a, dtype=np.float64)


def _unary(op: int, scalar, x: np.ndarray) -> np.ndarray:
    x = _float_array(x)
    flat = x.ravel()  # a view when contiguous, else a copy
    if _jit.ENABLED:
        return _kernel(op, flat, flat).reshape(x.shape)
    return np.fromiter(map(scalar, flat.tolist()), dtype=np.float64, count=flat.size).reshape(x.shape)


def _binary(op: int, scalar, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a, b = _float_array(a), _float_array(b)
    shape = a.shape
    if b.shape != shape:
        shape = np.broadcast_shapes(a.shape, b.shape)
        a, b = np.broadcast_to(a, shape), np.broadcast_to(b, shape)
    fa, fb = a.ravel(), b.ravel()
    if _jit.ENABLED:
        return _kernel(op, fa, fb).reshape(shape)
    return np.fromiter(map(scalar, fa.tolist(), fb.tolist()), dtype=np.float64, count=fa.size).reshape(shape)


def exp(x: np.ndarray) -> np.ndarray:
    """e**x, element by element, as the C library's ``exp``."""
    return _unary(_EXP, _exp, x)


def tanh(x: np.ndarray) -> np.ndarray:
    """tanh x, element by element, as the C library's ``tanh``."""
    return _unary(_TANH, math.tanh, x)


def arctan2(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The angle of (x, y) in [−π, π], element by element, as the C library's ``atan2``."""
    return _binary(_ATAN2, math.atan2, y, x)


def power(x: np.ndarray, y: np.ndarray | float) -> np.ndarray:
    """x**y, element by element, as the C library's ``pow``."""
    if _jit.ENABLED and isinstance(y, (float, int)):  # a scalar exponent (the controllers' n)
        x = _float_array(x)
        return _kernel(_POW, x.ravel(), np.array([float(y)])).reshape(x.shape)
    return _binary(_POW, _pow, x, y)
