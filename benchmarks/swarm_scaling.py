"""How one world's step and the negotiated APF's act grow with the number of UAVs.

    python benchmarks/swarm_scaling.py [--sizes 100,300,1000,3000] [--seconds 2]

N UAVs of ``swarm_1000``'s kind (random missions at least 2 km long across a 10 km x 10 km field
of 300 obstacles, a third of them moving; starts 20 m apart; a 100 ms link; generator
``swarm_field_v1`` with ``n_uavs`` = N), flown by the negotiated APF; for each N the time of its
act and of the env step that follows are measured separately, over the first seconds of the
flight (the share of UAVs still flying is printed).  Prints the time of each and the
growth exponent fitted between successive sizes and over the sizes from 300 on (a step that costs
O(N log N) fits about 1.1; all-pairs work fits 2).
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

import apf_marl
from apf_marl import controllers


def measure(n: int, seconds: float) -> tuple[float, float, float]:
    env = apf_marl.parallel_env("swarm_1000", generator={"type": "swarm_field_v1", "n_uavs": n})
    ctrl = controllers.make("negotiated_apf", env)
    obs, _ = env.reset(seed=0)
    for _ in range(2):  # untimed: kernels load
        obs, *_ = env.step(ctrl.act(obs))
    step_time = act_time = 0.0
    steps = 0
    while step_time + act_time < seconds or steps < 2:
        t0 = time.perf_counter()
        actions = ctrl.act(obs)
        act_time += time.perf_counter() - t0
        t0 = time.perf_counter()
        obs, *_ = env.step(actions)
        step_time += time.perf_counter() - t0
        steps += 1
    return step_time / steps, act_time / steps, len(env.agents) / n


def exponent(n0: int, t0: float, n1: int, t1: float) -> float:
    return math.log(t1 / t0) / math.log(n1 / n0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", default="100,300,1000,3000")
    parser.add_argument("--seconds", type=float, default=2.0, help="measuring time per size")
    args = parser.parse_args()
    sizes = [int(x) for x in args.sizes.split(",")]
    rows = []
    print(f"{'N':>6}{'flying':>8}{'env step [ms]':>15}{'env-steps/s':>13}{'negotiated act [ms]':>21}"
          f"{'act / step':>12}{'step exp.':>11}{'act exp.':>10}")
    for k, n in enumerate(sizes):
        step, act, flying = measure(n, args.seconds)
        e_step = e_act = ""
        if k:
            n0, s0, a0 = rows[-1]
            e_step, e_act = f"{exponent(n0, s0, n, step):.2f}", f"{exponent(n0, a0, n, act):.2f}"
        rows.append((n, step, act))
        print(f"{n:>6}{flying:>8.0%}{step * 1e3:>15.2f}{1 / step:>13.1f}{act * 1e3:>21.2f}{act / step:>12.2f}"
              f"{e_step:>11}{e_act:>10}")
    big = [r for r in rows if r[0] >= 300]
    if len(big) >= 2:
        logn = np.log([r[0] for r in big])
        fit_step = np.polyfit(logn, np.log([r[1] for r in big]), 1)[0]
        fit_act = np.polyfit(logn, np.log([r[2] for r in big]), 1)[0]
        print(f"fitted growth exponent from N = 300 on: env step {fit_step:.2f}, negotiated act {fit_act:.2f} "
              f"(goal <= 1.3: {'met' if fit_step <= 1.3 else 'NOT met'})")
    at = {r[0]: r for r in rows}
    if 1000 in at:
        _, step, act = at[1000]
        print(f"goal N = 1000: >= 100 env-steps/s: {1 / step:.1f} -> {'met' if 1 / step >= 100 else 'NOT met'}; "
              f"act <= step: {act / step:.2f} -> {'met' if act <= step else 'NOT met'}")


if __name__ == "__main__":
    main()
