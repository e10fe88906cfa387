"""``make demo``: fly the default scenario with a goal-pointing pilot and print a summary.

The pilot turns toward the goal at the largest rate the bounds allow and ignores everything
else; it is a smoke check of the env, not a collision-avoidance baseline.
"""

from __future__ import annotations

import time

import numpy as np

import apf_marl


def goal_pointing_actions(env: apf_marl.UavSwarmEnv, observations: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Full speed, turn and climb toward the goal (normalised actions)."""
    s = env.scenario.uav
    actions = {}
    for agent in env.agents:
        obs = observations[agent]
        f = env.decode(obs)
        g = f["goal_vector"]
        heading_err = np.angle(np.exp(1j * (np.arctan2(g[1], g[0]) - f["heading"])))
        gamma_err = np.arctan2(g[2], np.hypot(g[0], g[1])) - f["gamma"]
        omega = np.clip(heading_err / env.scenario.dt, *s.turn_rate)
        mu = np.clip(gamma_err / env.scenario.dt, *s.climb_rate)
        a = np.zeros(env.action_space(agent).shape, dtype=np.float32)
        a[0] = 1.0
        a[1] = 2 * (omega - s.turn_rate[0]) / (s.turn_rate[1] - s.turn_rate[0]) - 1
        a[2] = 2 * (mu - s.climb_rate[0]) / (s.climb_rate[1] - s.climb_rate[0]) - 1
        actions[agent] = a
    return actions


def main() -> None:
    env = apf_marl.parallel_env("crossing_3uav")
    observations, _ = env.reset(seed=0)
    events: dict[str, str] = {}
    steps, t0 = 0, time.perf_counter()
    while env.agents:
        observations, _, term, trunc, infos = env.step(goal_pointing_actions(env, observations))
        steps += 1
        for a in term:
            if term[a] or trunc[a]:
                events[a] = infos[a]["event"] or "truncated"
    wall = time.perf_counter() - t0
    summary = ", ".join(f"{a}: {e}" for a, e in sorted(events.items()))
    print(f"crossing_3uav, goal-pointing pilot (no avoidance): {steps} steps, "
          f"{env.world.time:.1f} s simulated in {wall:.2f} s wall; {summary}")


if __name__ == "__main__":
    main()
