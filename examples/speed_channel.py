"""Where a controller flies fast: airspeed near obstacles and, for PPO, its speed channel's mean.

A PPO policy's command is its Gaussian's mean clipped to [−1, 1]. A mean far beyond +1 on the
speed channel flies v_max in nearly every step and nearly every sample, so PPO sees almost no
other speed (docs/training.md, "Bound loss"). This diagnostic flies each controller as
``apf-marl eval`` does on development fields of ``monte_carlo_5km`` and prints the share of
steps flown within 0.1 m/s of v_max, the mean airspeed within 30 m of an obstacle surface and
beyond, and, for a ``ppo:`` policy, the median and standard deviation of its speed channel's
unclipped mean. It is how baselines/rl/INTRO.md's speed-channel figures were made:

    python examples/speed_channel.py negotiated_apf \\
        ppo:baselines/rl/replication/ppo_mc5km_rays_geodesic_stage9_more_seed4/model.zip \\
        --first-episode 1001 --episodes 2

Development fields only (reset seeds of ``--split development``, as ``apf-marl eval``).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass

import numpy as np

NEAR = 30.0
"""Obstacle clearance, m, within which a step counts as near an obstacle."""


@dataclass
class SpeedTrace:
    """Every step of one controller: airspeed (m/s), nearest obstacle clearance (m) and, for a
    PPO policy, the speed channel's unclipped mean (else empty)."""

    airspeed: np.ndarray
    clearance: np.ndarray
    speed_mean: np.ndarray


class SpeedMeans:
    """A PPO policy that records its speed channel's unclipped mean at every step it flies."""

    def __init__(self, policy) -> None:
        self.policy, self.means = policy, []

    def reset(self, seed: int | None = None) -> None:
        self.policy.reset(seed=seed)

    def act(self, observations: dict) -> dict:
        batch = np.stack(list(observations.values()))
        self.means.append(self.policy.mean_actions(self.policy.features(batch))[0][:, 0])
        return self.policy.act(observations)


def speed_trace(spec: str, first: int, episodes: int) -> SpeedTrace:
    """Fly ``spec`` on development fields ``first`` … ``first + episodes − 1`` of monte_carlo_5km
    (``apf_marl.rollout.run_episode``, as ``apf-marl eval``)."""
    import apf_marl
    from apf_marl import policies
    from apf_marl.evaluation import SPLITS, episode_seed
    from apf_marl.rollout import run_episode

    airspeed, clearance, means = [], [], []
    for episode in range(first, first + episodes):
        env = apf_marl.parallel_env("monte_carlo_5km")
        policy = policies.make(spec, env)
        if hasattr(policy, "mean_actions") and policy.base is None:
            policy = SpeedMeans(policy)
        flown = run_episode(env, policy, seed=episode_seed(SPLITS["development"], episode))
        steps = np.isfinite(flown.speeds[1:])  # the samples after each step, while the UAV flew
        airspeed.append(flown.speeds[1:][steps])
        clearance.append(flown.clearances[1:][steps])
        means += getattr(policy, "means", [])
    return SpeedTrace(np.concatenate(airspeed), np.concatenate(clearance),
                      np.concatenate(means) if means else np.zeros(0))


def main() -> None:
    import apf_marl

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("controllers", nargs="+", help="controller specs, as apf-marl eval takes them")
    parser.add_argument("--first-episode", type=int, default=0, help="first development field")
    parser.add_argument("--episodes", type=int, default=2, help="development fields per controller")
    args = parser.parse_args()
    v_max = float(apf_marl.scenarios.load("monte_carlo_5km").uav.speed[1])
    for spec in args.controllers:
        trace = speed_trace(spec, args.first_episode, args.episodes)
        near = trace.clearance < NEAR

        def mean(where: np.ndarray) -> str:
            return f"{trace.airspeed[where].mean():5.1f} m/s" if where.any() else "  n/a"

        line = (f"{spec}: {len(trace.airspeed)} steps; at v_max {100 * (trace.airspeed >= v_max - 0.1).mean():.1f} %; "
                f"mean airspeed within {NEAR:.0f} m of an obstacle {mean(near)}, beyond {mean(~near)}")
        if trace.speed_mean.size:
            line += (f"; speed channel's mean: median {np.median(trace.speed_mean):+.2f}, "
                     f"σ {trace.speed_mean.std():.2f}")
        print(line)


if __name__ == "__main__":
    main()
