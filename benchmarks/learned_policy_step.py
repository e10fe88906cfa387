"""A learned policy's ``act`` time per step, against SB3's ``predict`` and numpy inputs, in one run.

    python benchmarks/learned_policy_step.py [--steps 300] [--repeat 3]

Scoring a learned policy spends most of its time in the policy, not the env. ``LearnedPolicy``
takes its deterministic action from the network's layers directly (the action net's output,
clipped to [−1, 1]); SB3's ``model.predict(deterministic=True)`` returns the same numbers
(``tests/test_training.py``, ``tests/test_shipped_models.py``) but builds the distribution,
checks its input and switches the network to evaluation mode at every call. ``PolicyFeatures``
computes its blocks before the surface block with a numba kernel, bit-identical to its numpy
reference (the surface block is compiled either way). The reference column flies SB3's
``predict`` on the numpy blocks. For the shipped swarm model at N = 8 and 16 and the shipped
single-UAV model, each on its own scenario, the script times the env step and ``act`` both ways
over the same steps, after 50 untimed ones, and prints the ratio of the whole step (env + act),
the reference's over the installed path's. Times are this process's CPU time
(``time.process_time``), so runs beside other work stay comparable.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import apf_marl
from apf_marl import policies

from controller_speed import time_controller

RL = Path(__file__).resolve().parents[1] / "baselines" / "rl"
CASES = (("swarm, N = 8", "monte_carlo_5km_swarm", {"generator": {"n_uavs": 8}},
          "ppo_swarm_mc5km_rays_stage3_separation10"),
         ("swarm, N = 16", "monte_carlo_5km_swarm", {"generator": {"n_uavs": 16}},
          "ppo_swarm_mc5km_rays_stage3_separation10"),
         ("one UAV", "monte_carlo_5km", {}, "ppo_mc5km_rays_geodesic_stage4_clearance30_devsel"))


def measure(scenario: str, overrides: dict, run: str, steps: int, through_predict: bool) -> tuple[float, float]:
    """(act, env step) µs of CPU time per step of ``run``'s model flying ``scenario``."""
    env = apf_marl.parallel_env(scenario, **overrides)
    ctrl = policies.make(f"ppo:{RL / run / 'model.zip'}", env)
    if through_predict:  # the reference: SB3's predict, and the numpy blocks before the surface block
        ctrl._deterministic_action = lambda x: ctrl.model.predict(x, deterministic=True)[0]
        ctrl.features._compiled_blocks = ctrl.features._blocks
    return time_controller(env, ctrl, steps, clock=time.process_time)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--repeat", type=int, default=3, help="best of this many runs per cell (this VM is noisy)")
    args = parser.parse_args()
    print(f"{'case':16}{'env µs':>10}{'act µs':>10}{'reference µs':>14}{'step speed-up':>15}")
    for label, scenario, overrides, run in CASES:
        fast = min((measure(scenario, overrides, run, args.steps, False) for _ in range(args.repeat)), key=sum)
        slow = min((measure(scenario, overrides, run, args.steps, True) for _ in range(args.repeat)), key=sum)
        env_us = float(np.mean([fast[1], slow[1]]))
        print(f"{label:16}{env_us:10.0f}{fast[0]:10.0f}{slow[0]:14.0f}{sum(slow) / sum(fast):14.2f}x")


if __name__ == "__main__":
    main()
