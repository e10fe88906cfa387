"""Resident memory over a long run: 10^6 env steps at N = 3, resets included.

    python benchmarks/soak.py [--steps 1000000] [--scenario crossing_3uav]

Prints RSS every 10 % of the run and the growth after warm-up (the first 10 %); the goal is
under 5 %.  Random actions from a pre-sampled pool; 100 ms delay, 20 % packet loss.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

import apf_marl


def rss_mib() -> float:
    with open(f"/proc/{os.getpid()}/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1_000_000)
    parser.add_argument("--scenario", default="crossing_3uav")
    args = parser.parse_args()
    env = apf_marl.parallel_env(args.scenario, link={"delay": 0.1, "drop": 0.2}, max_steps=500)
    rng = np.random.default_rng(0)
    pool = {a: rng.uniform(-1, 1, (97,) + env.action_space(a).shape).astype(np.float32) for a in env.possible_agents}
    env.reset(seed=0)
    checkpoints = [args.steps * k // 10 for k in range(1, 11)]
    samples: list[tuple[int, float]] = []
    episodes, t0 = 1, time.perf_counter()
    for step in range(1, args.steps + 1):
        if not env.agents:
            env.reset(seed=episodes)
            episodes += 1
        env.step({a: pool[a][step % 97] for a in env.agents})
        if step in checkpoints:
            samples.append((step, rss_mib()))
            print(f"step {step:>9}  episodes {episodes:>6}  rss {samples[-1][1]:8.1f} MiB  "
                  f"{step / (time.perf_counter() - t0):7.0f} steps/s", flush=True)
    base = samples[0][1]
    growth = (samples[-1][1] - base) / base * 100
    print(f"growth after warm-up: {growth:+.2f} % ({base:.1f} -> {samples[-1][1]:.1f} MiB) -> "
          f"{'flat (< 5 %)' if growth < 5 else 'NOT flat'}")


if __name__ == "__main__":
    main()
