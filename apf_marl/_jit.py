"""Compilation of the hot paths with numba (a core dependency).

The hot entry points — the world step, the link and the observation encoder, the controllers'
slot geometry, the negotiated APF's act — have a numpy reference beside their kernel; with
``APF_MARL_JIT=0`` in the environment (or ``ENABLED`` set False, as the tests do) the reference
runs instead.  The two give bit-identical results (``tests/test_compiled.py`` checks every such
kernel against its reference and whole trajectories with the kernels on and off), so numbers
never depend on the switch — only the speed does.  Small helpers (the shared force terms) are
kernels only; ``NUMBA_DISABLE_JIT=1`` runs every kernel as plain Python for a debugger.

``ENABLED`` is read at each call, so a test may switch it off and on.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any, Callable

__all__ = ["AVAILABLE", "ENABLED", "njit", "prange"]

# numba vectorises loops of exp, pow, ... with Intel's SVML when that library is installed, whose
# results differ from the C library's the numpy reference uses (apf_marl._libm): keep it off.
os.environ.setdefault("NUMBA_DISABLE_INTEL_SVML", "1")

try:
    import numba
except ImportError:  # a broken install: the references run, the kernel-only helpers as Python
    numba = None

AVAILABLE: bool = numba is not None
ENABLED: bool = AVAILABLE and os.environ.get("APF_MARL_JIT", "1") != "0"

# The kernels' sources and what they read at compile time (constants, numba options).
KERNEL_SOURCES = (
    "_jit.py", "_libm.py", "slots.py", "controllers/compiled.py", "controllers/compiled_forces.py",
    "controllers/compiled_negotiated.py", "environment/compiled.py", "environment/compiled_vector.py",
    "world/angles.py", "world/compiled.py", "world/obstacles.py", "training/compiled_rays.py",
    "training/compiled_features.py",
)


def drop_stale_cache(root: Path = Path(__file__).parent) -> bool:
    """Delete the package's cached kernels when any kernel source changed since they were built.

    numba keys a cached kernel on its own file's timestamp only, so a kernel whose callee (or an
    imported constant) in another file changed would load stale machine code.  A digest of
    :data:`KERNEL_SOURCES` is kept beside the cache (``__pycache__/kernels.sha256``); when it
    differs, every ``.nbi``/``.nbc`` file under the package goes.  Returns whether it deleted.
    A read-only install (numba then caches under ``NUMBA_CACHE_DIR`` or the user's cache) is
    left alone.
    """
    digest = hashlib.sha256(b"".join((root / name).read_bytes() for name in KERNEL_SOURCES)).hexdigest()
    stamp = root / "__pycache__" / "kernels.sha256"
    try:
        if stamp.read_text() == digest:
            return False
    except OSError:
        pass
    try:
        for cached in [*root.rglob("__pycache__/*.nbi"), *root.rglob("__pycache__/*.nbc")]:
            cached.unlink(missing_ok=True)
        stamp.parent.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:
        return False
    return True


if AVAILABLE:
    drop_stale_cache()


prange = numba.prange if numba is not None else range
"""numba's parallel range in a ``@njit(parallel=True)`` kernel (``range`` without numba)."""


def njit(fn: Callable[..., Any] | None = None, *, inline: bool = False, parallel: bool = False) -> Any:
    """Compile ``fn`` in nopython mode, cached on disk, with numpy's division semantics
    (x / 0 gives ±inf or nan, no exception) and no fast-math, so IEEE results match numpy's.
    ``@njit(inline=True)`` inlines a small helper into its callers at numba's IR level: one that
    takes a named tuple of arrays and runs in an inner loop would otherwise copy the whole tuple
    at every call.  ``@njit(parallel=True)`` runs a kernel's ``prange`` loops on numba's threads
    (the vector env's loop over envs).  Without numba, ``fn`` is returned as is (a plain Python
    function)."""
    if fn is None:
        return lambda f: njit(f, inline=inline, parallel=parallel)
    if numba is None:
        return fn
    return numba.njit(cache=True, nogil=True, error_model="numpy", inline="always" if inline else "never",
                      parallel=parallel)(fn)

