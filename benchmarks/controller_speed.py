"""Controller ``act`` time per step, and its share of env step + act.

    python benchmarks/controller_speed.py [--steps 300] [--repeat 3]

For 3 UAVs (crossing_3uav) and 30 UAVs (30 lanes among 30 obstacles, as in
step_throughput.py), every registered controller flies the env; the env step and the
controller's act are timed separately over the same steps, after 50 untimed steps (numba
compiles on first use).  With the fast extra (numba) installed, each case runs with the compiled
kernels and with the numpy reference (``apf_marl._jit.ENABLED`` off), and the last column is the
ratio of the two totals, measured in the same run.  The goal for 3 UAVs is env step + negotiated
act within 150 µs per step.
"""

from __future__ import annotations

import argparse
import time

import apf_marl
from apf_marl import _jit, controllers

from step_throughput import benchmark_scenario


def time_controller(env, ctrl, steps: int, warmup: int = 50, clock=time.perf_counter) -> tuple[float, float]:
    """(act, env step) µs per step of ``ctrl`` flying ``env`` from reset seed 0 (resetting when
    every agent has ended), after ``warmup`` untimed steps, by ``clock``."""
    obs, _ = env.reset(seed=0)
    ctrl.reset(seed=0)
    t_act = t_env = 0.0
    n = 0
    while n < steps + warmup:
        if not env.agents:
            obs, _ = env.reset()
            ctrl.reset()
        if n == warmup:
            t_act = t_env = 0.0
        t0 = clock()
        actions = ctrl.act({a: obs[a] for a in env.agents})
        t1 = clock()
        obs, *_ = env.step(actions)
        t2 = clock()
        t_act += t1 - t0
        t_env += t2 - t1
        n += 1
    return t_act / steps * 1e6, t_env / steps * 1e6


def measure(env, name: str, steps: int, compiled: bool = _jit.AVAILABLE, warmup: int = 50) -> tuple[float, float]:
    _jit.ENABLED = compiled
    return time_controller(env, controllers.make(name, env), steps, warmup)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=3, help="best of this many runs per cell (this VM is noisy)")
    args = parser.parse_args()

    def best(make, name: str, compiled: bool = _jit.AVAILABLE) -> tuple[float, float]:
        return min((measure(make(), name, args.steps, compiled) for _ in range(args.repeat)), key=sum)

    cases = [("crossing_3uav", lambda: apf_marl.parallel_env("crossing_3uav")),
             ("30 UAVs, 30 obstacles", lambda: apf_marl.parallel_env(benchmark_scenario(30)))]
    ratio = f"{'numpy us':>10}{'speed-up':>10}" if _jit.AVAILABLE else ""
    print(f"{'case':<24}{'controller':<16}{'act us/step':>13}{'env us/step':>13}{'act share':>11}"
          f"{'total us':>10}{ratio}")
    for label, make in cases:
        for name in controllers.names():
            try:
                act, env_t = best(make, name)
            except controllers.ControllerError as e:  # e.g. a formation controller on a scene without one
                print(f"{label:<24}{name:<16} skipped: {e}")
                continue
            row = f"{label:<24}{name:<16}{act:>13.0f}{env_t:>13.0f}{act / (act + env_t):>10.0%}{act + env_t:>10.0f}"
            if _jit.AVAILABLE:
                ref = sum(best(make, name, compiled=False))
                row += f"{ref:>10.0f}{ref / (act + env_t):>9.2f}x"
            print(row)
    act, env_t = best(lambda: apf_marl.parallel_env("crossing_3uav"), "negotiated_apf")
    total = act + env_t
    verdict = "met" if total <= 150 else "NOT met"
    print(f"goal: 3 UAVs, env step + negotiated act <= 150 us: {total:.0f} us -> {verdict}")


if __name__ == "__main__":
    main()
