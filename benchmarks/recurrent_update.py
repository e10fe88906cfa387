"""RecurrentPPO's update: the whole-sequence LSTM pass against sb3-contrib's step-by-step one.

    python benchmarks/recurrent_update.py [--scenario train_fields_2km] [--n-envs 16] [--n-steps 128] [--epochs 1]

One rollout of ``--n-envs`` × ``--n-steps`` agent-steps is collected once with sb3-contrib's
``MlpLstmPolicy``; then, from the same weights and the same rollout, PPO updates it for
``--epochs`` epochs with that policy and with ``apf_marl.training.recurrent.SequenceLstmPolicy``
(the policy ``algo: recurrent_ppo`` trains).  Prints each update's wall time, their ratio, and
the largest difference between the two updated policies' weights (the passes compute the same
outputs, so it should stay at float rounding).  One thread, as ``apf-marl train`` runs.
"""

from __future__ import annotations

import argparse
import copy
import time

import numpy as np
import torch as th
from sb3_contrib import RecurrentPPO
from stable_baselines3.common.callbacks import BaseCallback

from apf_marl.training import TrainConfig
from apf_marl.training.recurrent import SequenceLstmPolicy
from apf_marl.training.trainer import make_vec_env


class _Nothing(BaseCallback):
    def _on_step(self) -> bool:
        return True


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="train_fields_2km")
    ap.add_argument("--n-envs", type=int, default=16)
    ap.add_argument("--n-steps", type=int, default=128)
    ap.add_argument("--epochs", type=int, default=1)
    args = ap.parse_args()
    th.set_num_threads(1)
    config = TrainConfig(algo="recurrent_ppo", scenario=args.scenario, n_envs=args.n_envs, surface_features=True,
                         bounds_features=True, net_arch=[128, 128], lstm_hidden_size=128)
    venv = make_vec_env(config)
    kwargs = dict(n_steps=args.n_steps, batch_size=1024, n_epochs=args.epochs, seed=0, device="cpu",
                  policy_kwargs={"net_arch": [128, 128], "lstm_hidden_size": 128, "log_std_init": -0.5})
    reference = RecurrentPPO("MlpLstmPolicy", venv, **kwargs)
    callback = _Nothing()
    callback.init_callback(reference)
    reference._setup_learn(args.n_envs * args.n_steps, callback=None)
    t0 = time.perf_counter()
    reference.collect_rollouts(venv, callback, reference.rollout_buffer, n_rollout_steps=args.n_steps)
    rollout = time.perf_counter() - t0
    ours = RecurrentPPO(SequenceLstmPolicy, venv, **kwargs)
    ours.policy.load_state_dict(reference.policy.state_dict())
    ours.policy.optimizer.load_state_dict(reference.policy.optimizer.state_dict())
    ours.rollout_buffer = copy.deepcopy(reference.rollout_buffer)
    ours._current_progress_remaining = reference._current_progress_remaining = 1.0
    times = {}
    for name, model in (("sb3-contrib MlpLstmPolicy", reference), ("SequenceLstmPolicy", ours)):
        th.manual_seed(0)
        np.random.seed(0)  # noqa: NPY002 (the rollout buffer draws its minibatch split from this generator)
        model._logger = reference.logger
        t0 = time.perf_counter()
        model.train()
        times[name] = time.perf_counter() - t0
    weights = [p.detach().numpy() for p in reference.policy.parameters()]
    gap = max(float(np.max(np.abs(a - b.detach().numpy()))) for a, b in zip(weights, ours.policy.parameters()))
    steps = args.n_envs * args.n_steps
    print(f"rollout of {steps} agent-steps: {rollout:.1f} s; update, {args.epochs} epochs:")
    for name, seconds in times.items():
        print(f"  {name:<26} {seconds:7.1f} s")
    ratio = times["sb3-contrib MlpLstmPolicy"] / times["SequenceLstmPolicy"]
    print(f"ratio (step-by-step / whole sequence): {ratio:.1f}x; largest weight difference after the update: {gap:.1e}")
    venv.close()


if __name__ == "__main__":
    main()
