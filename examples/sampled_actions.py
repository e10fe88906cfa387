"""Fly learned policies with sampled actions instead of their mean, on development fields.

``apf-marl eval`` flies every learned policy deterministically (the mean of its Gaussian, as SB3's
``predict(deterministic=True)``).  This diagnostic flies the same policies on the same
development fields with actions sampled from the policy (one torch seed a field), to ask whether a
failure is the mean action's or the policy's.  It is how ``baselines/rl/README.md``'s
sampled-action counts of ``ppo_mc5km_rays_geodesic`` were made:

    python examples/sampled_actions.py ppo:baselines/rl/ppo_mc5km_rays_geodesic_seed0/model.zip \\
        ppo:baselines/rl/ppo_mc5km_rays_geodesic_seed1/model.zip ...  --episodes 40

Development fields only (reset seeds of ``--split development``, run seed 0, as ``apf-marl eval``).
"""

from __future__ import annotations

import argparse
from collections import Counter
from concurrent.futures import ProcessPoolExecutor


def fly_sampled(job: tuple[str, str, int]) -> dict:
    """One episode of ``controller`` on development field ``episode`` of ``scenario``, with
    sampled actions: its episodes.csv metrics."""
    controller, scenario, episode = job
    import torch

    import apf_marl
    from apf_marl import metrics, policies
    from apf_marl.evaluation import episode_seed
    from apf_marl.rollout import run_episode

    torch.manual_seed(1000 + episode)
    env = apf_marl.parallel_env(scenario)
    policy = policies.make(controller, env)
    policy.deterministic = False
    row = metrics.episode_metrics(run_episode(env, policy, seed=episode_seed(0, episode))).row()
    return {"controller": controller, **row}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("controllers", nargs="+", help="ppo:PATH or residual:PATH specs")
    parser.add_argument("--scenario", default="monte_carlo_5km")
    parser.add_argument("--episodes", type=int, default=40)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    jobs = [(c, args.scenario, e) for c in args.controllers for e in range(args.episodes)]
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(fly_sampled, jobs))
    for c in args.controllers:
        mine = [r for r in rows if r["controller"] == c]
        print(f"{c}: success {sum(bool(r['success']) for r in mine)}/{len(mine)}, "
              f"safe success {sum(bool(r['safe_success']) for r in mine)}/{len(mine)}, "
              f"failure modes {dict(Counter(r['failure_mode'] for r in mine if r['failure_mode'] != 'none'))}")


if __name__ == "__main__":
    main()
