"""``make demo``: the four APF baselines on seed 000's scenarios, as a results table.

Each controller flies each scenario once (seed 0, 100 ms latency, at most 3000 steps = 300 s);
rows print as they finish.  The full Monte Carlo evaluation comes with ``apf-marl eval``.
"""

from __future__ import annotations

import time

import apf_marl
from apf_marl import controllers
from apf_marl.rollout import run_episode

SCENARIOS = ["crossing_3uav", "target_near_obstacle", "collinear", "local_min_single",
             "local_min_multi", "u_trap", "complex_u_clutter"]
LABELS = {"a_apf": "a_apf*", "b_apf": "b_apf*"}


def main(max_steps: int = 3000) -> None:
    print(f"{'scenario':<22}{'controller':<16}{'result':<12}{'time [s]':>9}{'min clear [m]':>15}{'min sep [m]':>13}{'wall [s]':>10}")
    for scen in SCENARIOS:
        for name in ("t_apf", "negotiated_apf", "a_apf", "b_apf"):
            env = apf_marl.parallel_env(scen)
            t0 = time.perf_counter()
            ep = run_episode(env, controllers.make(name, env), seed=0, max_steps=max_steps)
            wall = time.perf_counter() - t0
            if ep.success:
                result = "success"
            elif ep.collisions:
                result = "collision"
            else:
                result = "stuck"
            t = max(ep.end_step.values(), default=max_steps) * ep.dt if ep.success else max_steps * ep.dt
            clear = f"{ep.min_clearance:.1f}" if ep.min_clearance < 1e9 else "-"
            sep = f"{ep.min_separation:.1f}" if ep.min_separation < 1e9 else "-"
            print(f"{scen:<22}{LABELS.get(name, name):<16}{result:<12}{t:>9.1f}{clear:>15}{sep:>13}{wall:>10.1f}", flush=True)
    print("* our re-implementations (seed 000 does not describe A-APF and B-APF; see docs/controllers)")


if __name__ == "__main__":
    main()
