"""Where a residual's speed correction stops a UAV: the speed trace of one development field.

Flies one residual policy as ``apf-marl eval`` flies it on one development field of
``monte_carlo_5km`` and prints, every few steps before the UAV first drops below 1 m/s (and the
last steps of the mission), its speed, the base's speed command, the residual's speed output,
the gate, the speed command flown (both normalised to [−1, 1]: −1 is 0 m/s), the clearance to the
nearest obstacle and the base's turn command. It is how the RL report's stall diagnosis was made
("A residual charged for its energy": development field 40):

    python examples/residual_speed_trace.py \\
        residual:baselines/rl/residual_mc5km_energy_uncharged_seed2/model.zip 40

Development fields only (reset seeds of ``--split development``, as ``apf-marl eval``).
"""

from __future__ import annotations

import argparse

import numpy as np

COLUMNS = ("step", "speed [m/s]", "base v", "residual v", "gate", "flown v", "clearance [m]", "base ω")


def speed_trace(spec: str, episode: int) -> np.ndarray:
    """``(T, 8)``: one row per step of ``spec`` on development field ``episode`` (:data:`COLUMNS`)."""
    import apf_marl
    from apf_marl import policies, scenarios
    from apf_marl.evaluation import SPLITS, episode_seed

    env = apf_marl.parallel_env(scenarios.load("monte_carlo_5km"))
    policy = policies.make(spec, env)
    if policy.base is None:
        raise SystemExit(f"{spec}: not a residual policy")
    seed = episode_seed(SPLITS["development"], episode)
    obs, _ = env.reset(seed=seed)
    policy.reset(seed=seed)
    rows, step = [], 0
    while env.agents:
        agents = list(env.agents)
        batch = np.stack([obs[a] for a in agents])
        base, r = policy.outputs(batch, agents)
        gate = policy.gate(batch) if policy.gate is not None else np.ones(len(agents))
        command = policy.combine(batch, base, r)  # as act_batch flies it
        clearance = env.world.clearance.min(axis=1)[0] if env.world.obstacles.n else np.inf
        rows.append((step, env.world.speed[0], base[0, 0], r[0, 0], gate[0], command[0, 0], clearance, base[0, 1]))
        obs, *_ = env.step(dict(zip(agents, command)))
        step += 1
    return np.array(rows, dtype=float)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("controller", help="a residual:PATH spec")
    parser.add_argument("episode", type=int, help="the development field (episode index)")
    parser.add_argument("--every", type=int, default=5, help="print every k-th step of the approach")
    args = parser.parse_args()
    trace = speed_trace(args.controller, args.episode)
    slow = np.flatnonzero(trace[:, 1] < 1.0)
    first = int(slow[0]) if slow.size else len(trace) - 1
    print(" | ".join(COLUMNS))
    for row in np.concatenate([trace[max(0, first - 60):first + 5:args.every], trace[-3:]]):
        print(" | ".join(f"{v:.0f}" if k == 0 else f"{v:.3f}" for k, v in enumerate(row)))
    print(f"{len(trace)} steps; first below 1 m/s at step {first if slow.size else 'never'}")


if __name__ == "__main__":
    main()
