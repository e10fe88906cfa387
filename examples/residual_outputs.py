"""What a residual policy outputs, where its base controller's command sits at a bound.

A residual r is added to the base command as clip(base + α·r) (docs/training.md, "Residual RL").
Where the base already commands a bound (the negotiated APF at its maximum speed), a correction
towards that bound changes nothing, so PPO gets no signal to keep it at 0 there. This diagnostic
flies residual policies as they fly in ``apf-marl eval`` on the first development fields of
``monte_carlo_5km_swarm`` (N = 8, link delay 0.1 s, no drops, the swarm residuals' development
setting) and prints, per command slot, how often the base sits at its upper bound and the mean
residual output there, elsewhere, and within 30 m of an obstacle. It is how docs/training.md's
"Residual charge" numbers were made:

    python examples/residual_outputs.py residual:baselines/rl/residual_swarm_mc5km_buffer15_seed0/model.zip \\
        --episodes 3

Development fields only (reset seeds of ``--split development``, as ``apf-marl eval``).
"""

from __future__ import annotations

import argparse

import numpy as np

SLOTS = ("speed", "turn", "climb")
NEAR_BOUND = 0.01
"""A normalised command this close to +1 counts as at its upper bound (speed: 0.1 m/s of 20 m/s)."""


def residual_outputs(spec: str, episodes: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Base commands ``(S, 3)``, residual outputs ``(S, 3)`` and obstacle clearances ``(S,)`` (m)
    of every UAV-step of ``spec`` on the first ``episodes`` swarm development fields."""
    import apf_marl
    from apf_marl import policies, scenarios
    from apf_marl.cli import parse_overrides
    from apf_marl.evaluation import SPLITS, episode_seed

    scenario = scenarios.load("monte_carlo_5km_swarm",
                              **parse_overrides(["generator.n_uavs=8", "link.delay=0.1", "link.drop=0.0"]))
    bases, outputs, clearances = [], [], []
    for episode in range(episodes):
        env = apf_marl.parallel_env(scenario)
        policy = policies.make(spec, env)
        if policy.base is None:
            raise SystemExit(f"{spec}: not a residual policy")
        seed = episode_seed(SPLITS["development"], episode)
        obs, _ = env.reset(seed=seed)
        policy.reset(seed=seed)
        while env.agents:
            agents = list(env.agents)
            batch = np.stack([obs[a] for a in agents])
            base, r = policy.outputs(batch, agents)
            command = policy.combine(batch, base, r)  # as act_batch flies it
            rows = [env.possible_agents.index(a) for a in agents]
            clear = env.world.clearance.min(axis=1)[rows] if env.world.obstacles.n else np.full(len(agents), np.inf)
            bases.append(base[:, :3])
            outputs.append(r)
            clearances.append(clear)
            obs, *_ = env.step(dict(zip(agents, command)))
    return np.concatenate(bases), np.concatenate(outputs), np.concatenate(clearances)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("controllers", nargs="+", help="residual:PATH specs")
    parser.add_argument("--episodes", type=int, default=3, help="development fields per policy")
    args = parser.parse_args()
    for spec in args.controllers:
        base, r, clear = residual_outputs(spec, args.episodes)
        print(f"{spec}: {len(base)} UAV-steps on {args.episodes} development fields")
        for k, slot in enumerate(SLOTS):
            top = base[:, k] >= 1.0 - NEAR_BOUND
            near = clear < 30.0

            def mean(where: np.ndarray) -> str:
                return f"{r[where, k].mean():+.3f}" if where.any() else "  n/a"

            print(f"  {slot:5s}: base within {NEAR_BOUND} of its upper bound {100 * top.mean():5.1f} % of steps; "
                  f"mean output there {mean(top)}, elsewhere {mean(~top)}, within 30 m of an obstacle {mean(near)}")


if __name__ == "__main__":
    main()
