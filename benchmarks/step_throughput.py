"""Env-steps/s and agent-steps/s of random-action rollouts, beside mpe2's simple_spread (v4; v3 before mpe2 1.2).

    python benchmarks/step_throughput.py [--seconds 3] [--profile N]

apf-marl runs N = 3, 30 and 300 UAVs among 30 obstacles (10 cylinders, 10 boxes, 10 U-shapes,
a third of them moving) with a 100 ms, 10 %-loss link; mpe2's simple_spread (continuous
actions) runs at N = 3 and 30 when mpe2 is installed.  Both draw actions from a pre-sampled pool,
so the figures measure the env, not the sampler; both truncate after 200 steps and reset.
Twenty untimed steps come first (numba compiles or loads its kernels on first use).
Ratios are taken against mpe2 measured in the same run.
"""

from __future__ import annotations

import argparse
import time
from typing import Any, Callable

import numpy as np

import apf_marl

EPISODE = 200


def benchmark_scenario(n_agents: int, n_obstacles: int = 30, seed: int = 0) -> dict[str, Any]:
    """N UAVs on parallel lanes across a 4 km field with ``n_obstacles`` mixed obstacles."""
    rng = np.random.default_rng(seed)
    size = 4000.0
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
    lanes = np.linspace(100.0, size - 100.0, n_agents)
    agents = [{"start": [50.0, float(y), 100.0 + (i % 5) * 20.0], "goal": [size - 50.0, float(y), 100.0]}
              for i, y in enumerate(lanes)]
    return {
        "name": f"bench_{n_agents}",
        "dt": 0.1,
        "max_steps": EPISODE,
        "bounds": {"min": [0.0, 0.0, 0.0], "max": [size, size, 500.0]},
        "agents": agents,
        "obstacles": obstacles,
        "link": {"delay": 0.1, "drop": 0.1},
    }


def _measure(env: Any, seconds: float, seed: int = 0) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    pool = {a: rng.uniform(env.action_space(a).low, env.action_space(a).high,
                           (64,) + env.action_space(a).shape).astype(np.float32)
            for a in env.possible_agents}
    env.reset(seed=seed)
    for k in range(20):  # untimed: numba compiles (or loads) the kernels on first use
        if not env.agents:
            env.reset()
        env.step({a: pool[a][k] for a in env.agents})
    env.reset(seed=seed)
    steps = agent_steps = 0
    t0 = time.perf_counter()
    while True:
        for _ in range(50):
            if not env.agents:
                env.reset()
            k = steps % 64
            agent_steps += len(env.agents)
            env.step({a: pool[a][k] for a in env.agents})
            steps += 1
        elapsed = time.perf_counter() - t0
        if elapsed >= seconds:
            return steps / elapsed, agent_steps / elapsed


def apf_env(n: int) -> Any:
    return apf_marl.parallel_env(benchmark_scenario(n))


def mpe_env(n: int) -> Any | None:
    try:
        from mpe2 import simple_spread_v4 as simple_spread  # mpe2 >= 1.2
    except ImportError:
        try:
            from mpe2 import simple_spread_v3 as simple_spread
        except ImportError:
            return None
    return simple_spread.parallel_env(N=n, max_cycles=EPISODE, continuous_actions=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=3.0, help="measuring time per row")
    parser.add_argument("--profile", type=int, default=0, help="profile apf-marl at this N instead")
    parser.add_argument("--no-reference", action="store_true", help="measure apf-marl alone, without mpe2")
    args = parser.parse_args()
    if not args.no_reference and mpe_env(3) is None:
        parser.error("the reference, mpe2's simple_spread, is not installed: pip install 'apf-marl[bench]' "
                     "(or pass --no-reference to measure apf-marl alone)")
    if args.profile:
        import cProfile
        import pstats

        env = apf_env(args.profile)
        cProfile.runctx("_measure(env, args.seconds)", globals(), {"env": env, "args": args}, "/tmp/apf_step.prof")
        pstats.Stats("/tmp/apf_step.prof").sort_stats("tottime").print_stats(20)
        return
    rows: list[tuple[str, int, float, float]] = []
    makers: list[tuple[str, Callable[[int], Any], tuple[int, ...]]] = [
        ("apf-marl (30 obstacles)", apf_env, (3, 30, 300)),
        *([] if args.no_reference else [("mpe2 simple_spread", mpe_env, (3, 30))]),
    ]
    for label, make, sizes in makers:
        for n in sizes:
            env = make(n)
            eps, aps = _measure(env, args.seconds)
            rows.append((label, n, eps, aps))
    mpe = {n: eps for label, n, eps, _ in rows if label.startswith("mpe2")}
    print(f"{'env':<26}{'N':>5}{'env-steps/s':>14}{'agent-steps/s':>16}{'x mpe2 (same N)':>18}")
    for label, n, eps, aps in rows:
        ratio = f"{eps / mpe[n]:.1f}" if n in mpe and not label.startswith("mpe2") else ""
        print(f"{label:<26}{n:>5}{eps:>14.0f}{aps:>16.0f}{ratio:>18}")
    goals = {3: ("x mpe2 at N=3", 5.0), 30: ("x mpe2 at N=30", 20.0)}
    apf = {n: eps for label, n, eps, _ in rows if label.startswith("apf")}
    for n, (what, target) in goals.items():
        if n in mpe and n in apf:
            r = apf[n] / mpe[n]
            print(f"goal N={n}: >= {target:.0f}{what[1:]}: {r:.1f} -> {'met' if r >= target else 'NOT met'}")
    if 300 in apf:
        print(f"goal N=300: >= 300 env-steps/s: {apf[300]:.0f} -> {'met' if apf[300] >= 300 else 'NOT met'}")


if __name__ == "__main__":
    main()
