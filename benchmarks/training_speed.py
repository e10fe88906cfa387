"""Training throughput: agent-steps per second of PPO and residual PPO, beside the bare VecEnv.

    python benchmarks/training_speed.py [--timesteps 8192] [--scenario monte_carlo_5km]

For each setting the same run measures the reference first: the SwarmVecEnv stepped with
random actions (env + policy features, no learning), then PPO from scratch and residual PPO on
the negotiated APF, both through ``apf_marl.training.train`` (VecCheckNan, logging and
checkpoints included). Prints steps/s and each one's ratio to the reference; residual PPO is
also compared with the base controller flying alone (env step + act, no learning).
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


def bare_vec_env(config: TrainConfig, steps: int) -> float:
    venv = make_vec_env(config, seed=0)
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


def trained(config: TrainConfig) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        train(config, Path(tmp) / "run", progress=False)
        return config.timesteps / (time.perf_counter() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--timesteps", type=int, default=8192)
    ap.add_argument("--scenario", default="monte_carlo_5km")
    ap.add_argument("--n-envs", type=int, default=2)
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    common = dict(scenario=args.scenario, timesteps=args.timesteps, n_envs=args.n_envs, n_steps=1024, batch_size=256,
                  checkpoint_every=10**9)
    ppo = TrainConfig(**common)
    residual = TrainConfig(residual="negotiated_apf", log_std_init=-1.5, **common)
    ref = bare_vec_env(ppo, args.timesteps)
    ref_res = bare_vec_env(residual, args.timesteps // 2)
    base = base_alone(args.scenario, args.timesteps // 2)
    rows = [
        ("SwarmVecEnv, random actions (reference)", ref, 1.0),
        ("PPO from scratch", trained(ppo), None),
        ("ResidualEnv(negotiated_apf) in SwarmVecEnv, random residuals", ref_res, None),
        ("negotiated_apf alone (env step + act)", base, None),
        ("residual PPO on negotiated_apf", trained(residual), None),
    ]
    print(f"{args.scenario}, {args.n_envs} envs, {args.timesteps} agent-steps per training run")
    print(f"{'':<62}{'steps/s':>10}{'× reference':>13}")
    for name, rate, _ in rows:
        print(f"{name:<62}{rate:>10.0f}{rate / ref:>13.2f}")


if __name__ == "__main__":
    main()
