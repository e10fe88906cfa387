"""Resident memory and step time over a long run, resets included.

    python benchmarks/soak.py [--steps 1000000] [--scenario crossing_3uav]
    python benchmarks/soak.py --uavs 100 --agent-steps 1000000     # a swarm: moving obstacles, wind

Prints RSS and the mean step time every 10 % of the run and their growth from the first 10 %
(after warm-up) to the last; the goal is flat within 5 %.  Random actions from a pre-sampled
pool; 100 ms delay, 20 % packet loss.  ``--uavs N`` flies N UAVs on step_throughput.py's field
(30 obstacles, a third of them moving) with a 5 m/s wind, and counts agent-steps.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

import apf_marl


def rss_mib() -> float:
    with open(f"/proc/{os.getpid()}/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1_000_000, help="env steps (without --uavs)")
    parser.add_argument("--scenario", default="crossing_3uav")
    parser.add_argument("--uavs", type=int, default=0, help="fly this many UAVs on the benchmark field instead")
    parser.add_argument("--agent-steps", type=int, default=1_000_000, help="agent-steps to fly (with --uavs)")
    args = parser.parse_args()
    if args.uavs:
        sys.path.insert(0, str(Path(__file__).parent))
        from step_throughput import benchmark_scenario

        env = apf_marl.parallel_env(benchmark_scenario(args.uavs), link={"delay": 0.1, "drop": 0.2},
                                    wind={"velocity": [5.0, -2.0, 0.0]}, max_steps=500)
        target, unit = args.agent_steps, "agent-steps"
    else:
        env = apf_marl.parallel_env(args.scenario, link={"delay": 0.1, "drop": 0.2}, max_steps=500)
        target, unit = args.steps, "steps"
    rng = np.random.default_rng(0)
    pool = {a: rng.uniform(-1, 1, (97,) + env.action_space(a).shape).astype(np.float32) for a in env.possible_agents}
    env.reset(seed=0)
    checkpoints = [target * k // 10 for k in range(1, 11)]
    samples: list[tuple[int, float, float]] = []  # (count, rss MiB, mean µs per env step in the window)
    episodes, count, steps, window_t, window_steps = 1, 0, 0, time.perf_counter(), 0
    while count < target:
        if not env.agents:
            env.reset(seed=episodes)
            episodes += 1
        live = len(env.agents)
        env.step({a: pool[a][steps % 97] for a in env.agents})
        steps += 1
        window_steps += 1
        count += live if args.uavs else 1
        if checkpoints and count >= checkpoints[0]:
            checkpoints.pop(0)
            now = time.perf_counter()
            samples.append((count, rss_mib(), (now - window_t) / window_steps * 1e6))
            window_t, window_steps = now, 0
            print(f"{unit} {count:>9}  env steps {steps:>8}  episodes {episodes:>6}  rss {samples[-1][1]:8.1f} MiB  "
                  f"{samples[-1][2]:8.1f} us/step", flush=True)
    (_, rss0, t0), (_, rss1, t1) = samples[0], samples[-1]
    rss_growth, time_growth = (rss1 - rss0) / rss0 * 100, (t1 - t0) / t0 * 100
    print(f"growth from the first to the last 10 %: rss {rss_growth:+.2f} % ({rss0:.1f} -> {rss1:.1f} MiB), "
          f"step time {time_growth:+.2f} % ({t0:.0f} -> {t1:.0f} us) -> "
          f"{'flat (< 5 %)' if rss_growth < 5 and time_growth < 5 else 'NOT flat'}")


if __name__ == "__main__":
    main()
