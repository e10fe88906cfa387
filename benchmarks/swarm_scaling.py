"""How one world's step and the negotiated APF's act grow with the number of UAVs.

    python benchmarks/swarm_scaling.py [--sizes 100,300,1000,3000] [--seconds 2]

N UAVs fly lanes across a 10 km x 10 km field of 300 obstacles (100 cylinders, 100 boxes,
100 U-shapes, a third of them moving) with a 100 ms link, flown by the negotiated APF; for each N
the time of its act and of the env step that follows are measured separately, over the first
seconds of the flight (the swarm still whole).  Prints the time of each and the
growth exponent fitted between successive sizes and over the sizes from 300 on (a step that costs
O(N log N) fits about 1.1; all-pairs work fits 2).
"""

from __future__ import annotations

import argparse
import math
import time
from typing import Any

import numpy as np

import apf_marl
from apf_marl import controllers


def swarm_scenario(n_agents: int, n_obstacles: int = 300, size: float = 10_000.0, seed: int = 0) -> dict[str, Any]:
    rng = np.random.default_rng(seed)
    obstacles: list[dict[str, Any]] = []
    for k in range(n_obstacles):
        x, y = rng.uniform(800, size - 800, 2)
        vel = [float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 0.0] if k % 3 == 0 else [0.0, 0.0, 0.0]
        kind = ("cylinder", "box", "u_shape")[k % 3]
        if kind == "cylinder":
            obstacles.append({"type": "cylinder", "center": [x, y], "radius": 40.0, "height": [0.0, 300.0],
                              "velocity": vel})
        elif kind == "box":
            obstacles.append({"type": "box", "center": [x, y, 150.0], "size": [80.0, 60.0, 300.0],
                              "yaw": float(rng.uniform(-3, 3)), "velocity": vel})
        else:
            obstacles.append({"type": "u_shape", "center": [x, y], "width": 120.0, "depth": 100.0, "thickness": 10.0,
                              "height": [0.0, 300.0], "yaw": float(rng.uniform(-3, 3)), "velocity": vel})
    lanes = np.linspace(50.0, size - 50.0, n_agents)
    agents = [{"start": [30.0, float(y), 100.0 + (i % 10) * 20.0], "goal": [size - 30.0, float(y), 100.0]}
              for i, y in enumerate(lanes)]
    return {"name": f"swarm_{n_agents}", "dt": 0.1, "max_steps": 10_000,
            "bounds": {"min": [0.0, 0.0, 0.0], "max": [size, size, 600.0]}, "agents": agents,
            "obstacles": obstacles, "link": {"delay": 0.1, "drop": 0.0}, "uav": {"sensing_range": 400.0}}


def measure(n: int, seconds: float) -> tuple[float, float]:
    env = apf_marl.parallel_env(swarm_scenario(n))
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
    return step_time / steps, act_time / steps


def exponent(n0: int, t0: float, n1: int, t1: float) -> float:
    return math.log(t1 / t0) / math.log(n1 / n0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", default="100,300,1000,3000")
    parser.add_argument("--seconds", type=float, default=2.0, help="measuring time per size")
    args = parser.parse_args()
    sizes = [int(x) for x in args.sizes.split(",")]
    rows = []
    print(f"{'N':>6}{'env step [ms]':>15}{'env-steps/s':>13}{'negotiated act [ms]':>21}{'act / step':>12}"
          f"{'step exp.':>11}{'act exp.':>10}")
    for k, n in enumerate(sizes):
        step, act = measure(n, args.seconds)
        e_step = e_act = ""
        if k:
            n0, s0, a0 = rows[-1]
            e_step, e_act = f"{exponent(n0, s0, n, step):.2f}", f"{exponent(n0, a0, n, act):.2f}"
        rows.append((n, step, act))
        print(f"{n:>6}{step * 1e3:>15.2f}{1 / step:>13.1f}{act * 1e3:>21.2f}{act / step:>12.2f}{e_step:>11}{e_act:>10}")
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
