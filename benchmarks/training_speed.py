"""Training throughput: agent-steps per second of PPO and residual PPO, beside the bare VecEnv.

    python benchmarks/training_speed.py [--timesteps 16384] [--scenario monte_carlo_5km] [--num-envs 2,16,64]

The same run measures the references first: the per-env adapter (``SwarmVecEnv`` over
``n_envs`` = 2 ParallelEnvs, the training route before the vector env) stepped with random
actions and under PPO, then for each ``--num-envs`` B the vector route ``train`` uses now
(``VectorSwarmVecEnv``): the bare VecEnv, PPO from scratch and residual PPO on the negotiated APF,
all through ``apf_marl.training.train`` (VecCheckNan, logging and checkpoints included), PPO's
rollout length set so that every update learns from 2,048 agent-steps whatever B.  Prints
agent-steps/s and each one's ratio to PPO on the per-env route.  Two short untimed runs come
first, so that no row pays for loading torch, SB3 or the kernels.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

import apf_marl
from apf_marl import controllers
from apf_marl.training import TrainConfig, train
from apf_marl.training.trainer import make_vec_env


def per_env_vec_env(config: TrainConfig, seed: int | None = None):
    """The training route before the vector env: SwarmVecEnv over ``n_envs`` ParallelEnvs."""
    from apf_marl.training.trainer import make_env
    from apf_marl.training.vec_env import SwarmVecEnv

    return SwarmVecEnv([lambda: make_env(config)] * config.n_envs, seed=config.seed if seed is None else seed)


def bare_vec_env(config: TrainConfig, steps: int, make=make_vec_env) -> float:
    venv = make(config, seed=0)
    venv.reset()
    rng = np.random.default_rng(0)
    t0 = time.perf_counter()
    n = 0
    while n < steps:
        venv.step(rng.uniform(-1, 1, (venv.num_envs, 3)).astype(np.float32))
        n += venv.num_envs
    return n / (time.perf_counter() - t0)


def base_alone(scenario: str, steps: int) -> float:
    env = apf_marl.parallel_env(scenario)
    ctrl = controllers.make("negotiated_apf", env)
    obs, _ = env.reset(seed=0)
    t0 = time.perf_counter()
    n = 0
    while n < steps:
        if not env.agents:
            obs, _ = env.reset()
            ctrl.reset()
        obs, *_ = env.step(ctrl.act({a: obs[a] for a in env.agents}))
        n += 1
    return n / (time.perf_counter() - t0)


def trained(config: TrainConfig, per_env: bool = False) -> float:
    from apf_marl.training import trainer

    original = trainer.make_vec_env
    if per_env:
        trainer.make_vec_env = per_env_vec_env
    try:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            train(config, Path(tmp) / "run", progress=False)
            return config.timesteps / (time.perf_counter() - t0)
    finally:
        trainer.make_vec_env = original


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--timesteps", type=int, default=16384)
    ap.add_argument("--scenario", default="monte_carlo_5km")
    ap.add_argument("--num-envs", default="2,16,64", help="comma-separated B of the vector route")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)

    def config(b: int, **extra) -> TrainConfig:
        slots = b * len(apf_marl.parallel_env(args.scenario).possible_agents)
        n_steps = max(2, 2048 // slots)
        return TrainConfig(scenario=args.scenario, timesteps=args.timesteps, n_envs=b, n_steps=n_steps,
                           batch_size=min(256, n_steps * slots), checkpoint_every=10**9, **extra)

    old = config(2)
    warm = TrainConfig(**{**old.model_dump(), "timesteps": 2048})
    trained(warm, per_env=True)  # untimed: torch, SB3 and the numba kernels load before any row is timed
    trained(warm)
    reference = trained(old, per_env=True)
    rows = [("per-env route (SwarmVecEnv, 2 envs), random actions", bare_vec_env(old, args.timesteps // 2,
                                                                               per_env_vec_env)),
            ("per-env route (SwarmVecEnv, 2 envs), PPO (reference)", reference)]
    base = base_alone(args.scenario, args.timesteps // 4)
    rows.append(("negotiated_apf alone (one env: step + act)", base))
    for b in (int(x) for x in args.num_envs.split(",")):
        ppo = config(b)
        residual = config(b, residual="negotiated_apf", log_std_init=-1.5)
        rows += [(f"vector route, B = {b}: random actions", bare_vec_env(ppo, args.timesteps)),
                 (f"vector route, B = {b}: PPO from scratch", trained(ppo)),
                 (f"vector route, B = {b}: residual PPO on negotiated_apf", trained(residual))]
    print(f"{args.scenario}, {args.timesteps} agent-steps per training run, 2,048 agent-steps per PPO update")
    print(f"{'':<62}{'agent-steps/s':>14}{'x PPO per-env':>15}")
    for name, rate in rows:
        print(f"{name:<62}{rate:>14.0f}{rate / reference:>15.2f}")


if __name__ == "__main__":
    main()
