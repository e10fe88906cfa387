"""The surface block (range rays and closest points), compiled rays against numpy, and a flown policy's step.

    python benchmarks/surface_rays.py [--repeat 5]

Observations are recorded along the negotiated APF's paths on the surface-block policies'
training fields (cylinders and U-shapes in sensing range). The 13 rays of
:class:`~apf_marl.training.surface.SurfaceView` are traced for one UAV at a time (a policy flown
by ``apf-marl eval``) and for batches of 256 (a training rollout's 32 envs × 8 steps), with the
kernel and with the numpy reference (``apf_marl._jit.ENABLED`` off) in the same run; the last
column is their ratio. Then the whole ``act`` of ``ppo:baselines/rl/ppo_mc5km_rays/model.zip``
for one UAV, both ways.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import apf_marl
from apf_marl import _jit, controllers, policies
from apf_marl.training.surface import SurfaceView

MODEL = Path(__file__).resolve().parent.parent / "baselines" / "rl" / "ppo_mc5km_rays" / "model.zip"


def recorded_observations(steps: int = 200) -> tuple[np.ndarray, object]:
    env = apf_marl.vector_env("train_fields_2km", num_envs=8)
    obs, _ = env.reset(seed=list(range(8)))
    ctrl = controllers.make_vector("negotiated_apf", env)
    ctrl.reset(seeds=env.reset_seeds)
    out = []
    for _ in range(steps):
        out.append(obs.reshape(-1, obs.shape[-1]).astype(np.float64))
        obs, *_ = env.step(ctrl.act(obs, np.ones(obs.shape[:2], dtype=bool)))
    return np.concatenate(out), env


def per_call(fn, batches: list[np.ndarray], repeat: int) -> float:
    """Best mean seconds per call of ``fn`` over ``batches`` (after one untimed pass)."""
    for b in batches[:5]:
        fn(b)
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for b in batches:
            fn(b)
        best = min(best, (time.perf_counter() - t0) / len(batches))
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=5, help="best of this many passes (this VM is noisy)")
    args = parser.parse_args()
    if not _jit.AVAILABLE:
        raise SystemExit("numba is not installed: nothing to compare")
    raw, env = recorded_observations()
    view = SurfaceView(env.layout, env.scenario.bounds.min, env.scenario.bounds.max, env.scenario.uav.sensing_range)
    cases = [("surface block, 1 UAV", [raw[i:i + 1] for i in range(0, len(raw), 3)][:400]),
             ("surface block, 256 UAVs", [raw[i:i + 256] for i in range(0, len(raw) - 256, 256)])]
    print(f"{'case':<28}{'compiled us':>12}{'numpy us':>12}{'speed-up':>10}")
    for name, batches in cases:
        times = []
        for compiled in (True, False):
            _jit.ENABLED = compiled
            times.append(per_call(view, batches, args.repeat))
        print(f"{name:<28}{times[0] * 1e6:>12.1f}{times[1] * 1e6:>12.1f}{times[1] / times[0]:>9.1f}×")
    if MODEL.is_file():
        single = apf_marl.parallel_env("monte_carlo_5km")
        policy = policies.make(f"ppo:{MODEL}", single)
        obs = [raw[i:i + 1].astype(np.float32) for i in range(0, len(raw), 3)][:400]
        times = []
        for compiled in (True, False):
            _jit.ENABLED = compiled
            times.append(per_call(lambda b: policy.act_batch(b, ["uav_0"]), obs, args.repeat))
        print(f"{'ppo_mc5km_rays act, 1 UAV':<28}{times[0] * 1e6:>12.1f}{times[1] * 1e6:>12.1f}"
              f"{times[1] / times[0]:>9.1f}×")
    _jit.ENABLED = True


if __name__ == "__main__":
    main()
