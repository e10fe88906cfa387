"""How strongly a learned swarm policy steers when it is on a collision course, on development fields.

Each step of each UAV is sorted by whether it is on a collision course: whether the closest
approach to another flying UAV, predicted on straight lines over the next 5 s from the true
positions and velocities (``apf_marl.training.closing.ClosingCharge``), misses by less than
L_safe. The script prints the policy's mean |turn| and |climb| commands (fractions of full scale)
on both kinds of step. A policy that avoids other UAVs turns or climbs harder on a collision
course. It is how ``baselines/rl/README.md``'s response of the third swarm stages was measured:

    python examples/collision_course_response.py \\
        ppo:baselines/rl/ppo_swarm_mc5km_rays_stage3_separation10_seed0/model.zip --n-uavs 16 --episodes 8

Development fields only (reset seeds of ``--split development``, run seed 0, as ``apf-marl eval``),
with the link of every swarm development comparison (100 ms, no loss).
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor

import numpy as np


def fly(job: tuple[str, int, int]) -> tuple[np.ndarray, np.ndarray]:
    """One development field: the |turn| and |climb| commands ``(k, 2)`` on collision-course steps
    and on the others."""
    controller, n_uavs, episode = job
    import apf_marl
    from apf_marl import policies
    from apf_marl.evaluation import episode_seed
    from apf_marl.training.closing import ClosingCharge

    env = apf_marl.parallel_env("monte_carlo_5km_swarm", generator={"n_uavs": n_uavs},
                                link={"delay": 0.1, "drop": 0.0})
    policy = policies.make(controller, env)
    safe = env.scenario.uav.safe_distance
    course = ClosingCharge(-1.0, horizon=5.0, distance=safe)
    obs, _ = env.reset(seed=episode_seed(0, episode))
    policy.reset(seed=episode_seed(0, episode))
    names = list(env.possible_agents)
    on, off = [], []
    while env.agents:
        flying = np.array([[a in env.agents for a in names]])
        miss = course.predicted_miss([env.world], flying)[0]
        actions = policy.act({a: obs[a] for a in env.agents})
        for a, action in actions.items():
            (on if miss[names.index(a)] < safe else off).append(np.abs(action[1:3]))
        obs, *_ = env.step(actions)
    return np.reshape(on, (-1, 2)), np.reshape(off, (-1, 2))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("controllers", nargs="+", help="ppo:PATH specs")
    parser.add_argument("--n-uavs", type=int, default=8)
    parser.add_argument("--episodes", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    for controller in args.controllers:
        with ProcessPoolExecutor(args.workers) as pool:
            fields = list(pool.map(fly, [(controller, args.n_uavs, e) for e in range(args.episodes)]))
        on = np.concatenate([f[0] for f in fields])
        off = np.concatenate([f[1] for f in fields])
        print(f"{controller}, N = {args.n_uavs}, {args.episodes} development fields: on a collision course "
              f"{len(on)} UAV-steps, mean |turn| {on.mean(axis=0)[0]:.3f}, |climb| {on.mean(axis=0)[1]:.3f}; "
              f"otherwise {len(off)}, |turn| {off.mean(axis=0)[0]:.3f}, |climb| {off.mean(axis=0)[1]:.3f}")


if __name__ == "__main__":
    main()
