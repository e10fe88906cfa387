"""Env-steps/s of B worlds stepped together: apf_marl.vector_env beside VMAS's navigation.

    python benchmarks/vector_throughput.py [--seconds 3] [--batches 1,32,1024] [--episode 200]

apf-marl runs B copies of two 3-UAV scenes: ``crossing_3uav`` (no obstacles, a 100 ms link, as
VMAS's navigation has none) and the 30-obstacle field of ``step_throughput.py`` (10 cylinders,
10 boxes, 10 U-shapes, a third of them moving; a 100 ms link losing 10 %).  VMAS 1.5.2's
``navigation`` (3 agents, continuous actions, CPU, its lidar on) runs the same B in the same run
when it is installed (``pip install 'apf-marl[bench]'``).  Actions come from a pre-sampled pool;
every episode is truncated at ``--episode`` steps (200; apf-marl resets each world in its step,
one by one in Python; VMAS is reset, all envs at once, when they are done; ``--episode 100000``
measures the step alone).  An env-step is one step of one world.  Untimed steps come first
(numba compiles or loads its kernels; torch warms up).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

import apf_marl

sys.path.insert(0, str(Path(__file__).parent))
from step_throughput import benchmark_scenario  # noqa: E402

EPISODE = 200


def apf_rate(scenario: Any, b: int, seconds: float, episode: int = EPISODE) -> float:
    vec = apf_marl.vector_env(scenario, num_envs=b, max_steps=episode)
    pool = np.random.default_rng(0).uniform(-1, 1, (8,) + vec.action_space.shape).astype(np.float32)
    pool[..., 0] = np.abs(pool[..., 0])
    vec.reset(seed=0)
    for k in range(5):
        vec.step(pool[k % 8])
    steps, t0 = 0, time.perf_counter()
    while True:
        for _ in range(10):
            vec.step(pool[steps % 8])
            steps += 1
        elapsed = time.perf_counter() - t0
        if elapsed >= seconds:
            return steps * b / elapsed


def vmas_rate(b: int, seconds: float, episode: int = EPISODE) -> float | None:
    try:
        import torch
        import vmas
    except ImportError:
        return None
    env = vmas.make_env("navigation", num_envs=b, device="cpu", continuous_actions=True, n_agents=3,
                        max_steps=episode, seed=0)
    gen = torch.Generator().manual_seed(0)
    pool = [[torch.rand((b, 2), generator=gen) * 2 - 1 for _ in env.agents] for _ in range(8)]
    env.reset()
    for k in range(5):
        env.step(pool[k % 8])
    steps, t0 = 0, time.perf_counter()
    with torch.no_grad():
        while True:
            for _ in range(10):
                _, _, dones, _ = env.step(pool[steps % 8])
                steps += 1
                if bool(dones.all()):
                    env.reset()
            elapsed = time.perf_counter() - t0
            if elapsed >= seconds:
                return steps * b / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=3.0, help="measuring time per row")
    parser.add_argument("--batches", default="1,32,1024", help="comma-separated B")
    parser.add_argument("--no-reference", action="store_true", help="apf-marl alone, without VMAS")
    parser.add_argument("--episode", type=int, default=EPISODE, help="steps per episode (both envs)")
    args = parser.parse_args()
    batches = [int(x) for x in args.batches.split(",")]
    if not args.no_reference:
        try:
            import vmas  # noqa: F401
        except ImportError:
            parser.error("the reference, VMAS, is not installed: pip install 'apf-marl[bench]' "
                         "(or pass --no-reference to measure apf-marl alone)")
        import torch

        torch.set_num_threads(os.cpu_count() or 1)
    crossing, field = "crossing_3uav", benchmark_scenario(3)
    print(f"{os.cpu_count()} cores; env-steps/s (one step of one world), episodes of {args.episode} steps")
    print(f"{'B':>6}{'VMAS navigation':>18}{'apf crossing_3uav':>20}{'x VMAS':>8}{'apf 30 obstacles':>19}{'x VMAS':>8}")
    results = {}
    for b in batches:
        ref = None if args.no_reference else vmas_rate(b, args.seconds, args.episode)
        ours = apf_rate(crossing, b, args.seconds, args.episode)
        dense = apf_rate(field, b, args.seconds, args.episode)
        results[b] = (ref, ours, dense)
        r1 = f"{ours / ref:.2f}" if ref else ""
        r2 = f"{dense / ref:.2f}" if ref else ""
        print(f"{b:>6}{(f'{ref:.0f}' if ref else '-'):>18}{ours:>20.0f}{r1:>8}{dense:>19.0f}{r2:>8}")
    if 1024 in results and results[1024][0]:
        ref, ours, _ = results[1024]
        r = ours / ref
        print(f"goal B=1024, 3 UAVs: >= 1.5x VMAS's env-steps/s: {r:.2f} -> {'met' if r >= 1.5 else 'NOT met'}")


if __name__ == "__main__":
    main()
