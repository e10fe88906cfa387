"""The C library's transcendental functions (``apf_marl._libm``): equal to :mod:`math`'s with and
without the kernels, numpy's conventions where :mod:`math` raises, and trajectories that do not
depend on the SIMD code numpy picks for the CPU."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from apf_marl import _jit, _libm

CASES = [
    ("exp", _libm.exp, math.exp, 1),
    ("tanh", _libm.tanh, math.tanh, 1),
    ("arctan2", _libm.arctan2, math.atan2, 2),
    ("power", _libm.power, math.pow, 2),
]


@pytest.mark.parametrize("compiled", [False, True] if _jit.AVAILABLE else [False])
@pytest.mark.parametrize(("name", "fn", "scalar", "arity"), CASES)
def test_results_are_the_c_library_s(monkeypatch, compiled, name, fn, scalar, arity):
    monkeypatch.setattr(_jit, "ENABLED", compiled)
    rng = np.random.default_rng(0)
    args = [rng.uniform(0.0 if name == "power" else -6.0, 6.0, (40, 25)) for _ in range(arity)]
    args[0][0, :3] = [0.0, -0.0, 1e-300]
    out = fn(*args)
    assert out.shape == (40, 25) and out.dtype == np.float64
    expected = np.array([scalar(*v) for v in zip(*(a.ravel().tolist() for a in args))]).reshape(40, 25)
    assert out.tobytes() == expected.tobytes()


@pytest.mark.parametrize("compiled", [False, True] if _jit.AVAILABLE else [False])
def test_numpy_s_conventions_where_math_raises(monkeypatch, compiled):
    monkeypatch.setattr(_jit, "ENABLED", compiled)
    assert _libm.exp(np.array([1000.0, -1000.0])).tolist() == [math.inf, 0.0]
    out = _libm.power(np.array([1e300, -2.0, 0.0, -1e300]), np.array([2.0, 0.5, -1.0, 3.0]))
    assert out[0] == math.inf and math.isnan(out[1]) and out[2] == math.inf and out[3] == -math.inf
    assert math.isnan(_libm.power(np.array(-2.0), 0.5))
    assert _libm.power(np.array(-1e300), 3.0) == -math.inf
    # broadcasting, 0-d and non-contiguous input
    assert _libm.power(np.arange(4.0)[::2], 2.0).tolist() == [0.0, 4.0]
    assert _libm.arctan2(np.array(1.0), np.array([1.0, -1.0])).shape == (2,)
    assert _libm.tanh(np.array(0.5)).shape == ()


FINGERPRINT = """
import hashlib, numpy as np, apf_marl
from apf_marl import controllers
from apf_marl.rollout import run_episode
h = hashlib.sha256()
for scenario, link in [("u_trap", {}), ("ring_swap_6uav", {"delay": 0.25, "drop": 0.1})]:
    env = apf_marl.parallel_env(scenario, link=link)
    episode = run_episode(env, controllers.make("negotiated_apf", env), seed=0, max_steps=1000)
    h.update(np.ascontiguousarray(episode.positions).tobytes())
print(h.hexdigest())
"""


def _fingerprint(**env: str) -> str:
    run = subprocess.run([sys.executable, "-c", FINGERPRINT], env={**os.environ, **env}, capture_output=True,
                         text=True, check=True)
    return run.stdout.strip()


def test_trajectories_do_not_depend_on_numpy_s_simd_code():
    """With numpy's dispatched SIMD code switched off (what a CPU without AVX2/AVX-512 runs) the
    trajectories are byte for byte those of this CPU (with numpy's own exp, tanh and arctan2 both
    episodes diverged between the two)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    simd = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
    here = _fingerprint(APF_MARL_JIT="0")
    assert _fingerprint(APF_MARL_JIT="0", NPY_DISABLE_CPU_FEATURES=" ".join(simd)) == here
    if _jit.AVAILABLE:
        assert _fingerprint(APF_MARL_JIT="1") == here


def test_cached_kernels_are_dropped_when_a_kernel_source_changes(tmp_path):
    """numba checks only a kernel's own file, so ``_jit`` drops the package's cached kernels
    whenever any kernel source changed (a callee in another file included)."""
    for name in _jit.KERNEL_SOURCES:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(f"# {name}\n")
    cached = tmp_path / "world" / "__pycache__" / "compiled.step-1.py311.nbi"
    cached.parent.mkdir()
    cached.write_bytes(b"index")
    assert _jit.drop_stale_cache(tmp_path) and not cached.exists()  # no digest yet: dropped
    cached.write_bytes(b"index")
    assert not _jit.drop_stale_cache(tmp_path) and cached.exists()  # nothing changed: kept
    (tmp_path / "world" / "obstacles.py").write_text("U_SHAPE = 3\n")
    assert _jit.drop_stale_cache(tmp_path) and not cached.exists()
