"""Parameter-shared multi-agent training with Stable-Baselines3 on any scenario or generator.

    >>> from apf_marl.training import TrainConfig, train
    >>> train(TrainConfig(scenario="monte_carlo_5km", residual="negotiated_apf", timesteps=200_000), "runs/res")

writes ``runs/res/model.zip`` (the final policy), ``train_config.yaml`` (what produced it),
``checkpoints/model_<steps>_steps.zip`` and ``logs/`` (``progress.csv`` and TensorBoard events).
Every UAV of every sub-env is one slot of a :class:`VectorSwarmVecEnv` (the ``n_envs`` worlds of
one :func:`apf_marl.vector_env`) driving one shared policy;
training resets draw fields from the training seed range (apf_marl.training.splits).
"""

from __future__ import annotations

import json
import re
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from apf_marl.training.config import (INIT_FROM, POLICY_INPUTS, TrainConfig, TrainConfigError, algorithm_class,
                                     is_recurrent)
from apf_marl.training.residual import ResidualEnv
from apf_marl.training.vector_vec_env import VectorSwarmVecEnv

__all__ = ["latest_checkpoint", "make_vec_env", "policy_sha256", "train", "training_fields_seed"]

CHECKPOINT = re.compile(r"model_(\d+)_steps\.zip$")


def training_fields_seed(config: TrainConfig, trained_before: int) -> int:
    """The seed of a run's training fields: ``config.seed`` from scratch; after ``trained_before``
    agent-steps (a resumed run, or one started ``--init-from`` other weights) a fresh stream, so
    that it does not replay the first fields, separated further by ``config.field_stream``."""
    if trained_before == 0:
        return config.seed
    entropy = [config.seed, trained_before] + ([config.field_stream] if config.field_stream else [])
    return int(np.random.SeedSequence(entropy).generate_state(1)[0])


def make_env(config: TrainConfig) -> Any:
    """One ParallelEnv of the run: the scenario, wrapped in a ResidualEnv for residual RL."""
    import apf_marl

    env = apf_marl.parallel_env(config.scenario, **config.scenario_arguments())
    if config.residual is not None:
        env = ResidualEnv(env, config.residual, alpha=config.alpha, gate=config.gate, channels=config.residual_channels,
                          charge=config.residual_charge, speed=config.residual_speed)
    return env


def make_vec_env(config: TrainConfig, seed: int | None = None) -> VectorSwarmVecEnv:
    """``config.n_envs`` worlds in one vector env as one SB3 VecEnv (one slot per (env, UAV)),
    reset seeds from ``seed``; residual RL's base controller acts on the whole batch.  It feeds
    PPO what :class:`SwarmVecEnv` over ``n_envs`` :func:`make_env` envs does, only faster."""
    return VectorSwarmVecEnv(config.scenario, config.n_envs, seed=config.seed if seed is None else seed,
                             residual=config.residual, alpha=config.alpha, gate=config.gate,
                             residual_channels=config.residual_channels, residual_charge=config.residual_charge,
                             residual_speed=config.residual_speed,
                             feature_switches=config.feature_switches(), progress=config.progress_reward,
                             progress_margin=config.geodesic_margin,
                             centralised_critic=config.critic == "centralised",
                             closing_weight=config.closing_reward, closing_horizon=config.closing_horizon,
                             closing_distance=config.closing_distance,
                             energy_weight=config.energy_reward, **config.scenario_arguments())


def latest_checkpoint(out: Path) -> Path | None:
    """The checkpoint of ``out`` with the most steps, or None."""
    found = [(int(m.group(1)), p) for p in (out / "checkpoints").glob("model_*_steps.zip")
             if (m := CHECKPOINT.search(p.name))]
    return max(found)[1] if found else None


def _progress_callback(total: int, start: int) -> Any:
    from stable_baselines3.common.callbacks import BaseCallback
    from tqdm import tqdm

    class Progress(BaseCallback):
        def _on_training_start(self) -> None:
            self.bar = tqdm(total=total, initial=start, unit="step", desc="train", dynamic_ncols=True)

        def _on_step(self) -> bool:
            self.bar.n = min(self.num_timesteps, total)
            self.bar.refresh() if self.n_calls % 50 == 0 else None
            return True

        def _on_training_end(self) -> None:
            self.bar.n = min(self.num_timesteps, total)
            self.bar.close()

    return Progress()


def _logger(folder: Path) -> Any:
    from stable_baselines3.common.logger import configure

    formats = ["csv"]
    try:
        import tensorboard  # noqa: F401

        formats.append("tensorboard")
    except ImportError:  # pragma: no cover
        warnings.warn("tensorboard is not installed: writing CSV logs only", stacklevel=2)
    return configure(str(folder), formats)


def merge_progress(logs: Path, earlier: list[dict[str, str]]) -> None:
    """Put the ``progress.csv`` rows of the run before a resume back in front of the resumed
    run's (SB3 rewrites the file), with the resumed rows' ``time/time_elapsed`` counted on from
    the earlier run's last value, so one file holds the whole curve and the whole wall time."""
    import csv

    path = logs / "progress.csv"
    later = list(csv.DictReader(path.open(newline=""))) if path.exists() else []
    if not earlier:
        return
    offset = max((float(r["time/time_elapsed"]) for r in earlier if r.get("time/time_elapsed")), default=0.0)
    for r in later:
        if r.get("time/time_elapsed"):
            r["time/time_elapsed"] = f"{float(r['time/time_elapsed']) + offset:g}"
    fields = list(dict.fromkeys([k for r in earlier + later for k in r]))
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(earlier + later)


def _earlier_progress(logs: Path) -> list[dict[str, str]]:
    import csv

    path = logs / "progress.csv"
    return list(csv.DictReader(path.open(newline=""))) if path.exists() else []


def policy_sha256(model_zip: str | Path) -> str:
    """SHA-256 of an SB3 ``model.zip``'s policy weights (``policy.pth``): the same for the same
    weights, whenever the file was written (the zip's own bytes carry its date)."""
    import hashlib
    import zipfile

    with zipfile.ZipFile(model_zip) as z:
        return hashlib.sha256(z.read("policy.pth")).hexdigest()


def _start_from_weights(model: Any, source_model: Any, source: Path, out: Path,
                        log_std: float | None = None) -> None:
    """Give ``model`` the policy weights of ``source_model`` (loaded from ``source``; the optimiser
    starts afresh), with every log σ set to ``log_std`` unless it is None, and record where they
    came from in ``out/init_from.json``."""
    import json

    import torch

    if (source_model.observation_space != model.observation_space
            or source_model.action_space != model.action_space):
        raise TrainConfigError(f"--init-from {source}: its observation or action space is not this run's "
                               f"({source_model.observation_space.shape}, {source_model.action_space.shape} "
                               f"against {model.observation_space.shape}, {model.action_space.shape})")
    try:
        model.policy.load_state_dict(source_model.policy.state_dict())
    except RuntimeError as e:  # another net_arch
        raise TrainConfigError(f"--init-from {source}: its network is not this run's net_arch ({e})") from None
    if log_std is not None:
        if not isinstance(getattr(model.policy, "log_std", None), torch.nn.Parameter):
            raise TrainConfigError("reset_log_std: this policy has no log σ of its own to reset")
        with torch.no_grad():
            model.policy.log_std.fill_(log_std)
    record = {"init_from": str(source), "policy_sha256": policy_sha256(source),
              "its_agent_steps": int(source_model.num_timesteps)}
    (out / INIT_FROM).write_text(json.dumps(record, indent=1) + "\n")


def train(
    config: TrainConfig,
    out: str | Path,
    resume: bool = False,
    progress: bool = True,
    check_nan: bool = True,
    init_from: str | Path | None = None,
) -> Path:
    """Train ``config`` into ``out``; return the path of the saved ``model.zip``.

    ``resume``: continue from the newest checkpoint in ``out`` up to ``config.timesteps`` (the
    run's other settings must be unchanged). ``check_nan``: wrap the env in SB3's
    ``VecCheckNan(raise_exception=True)``. ``init_from``: a model file whose policy weights the
    run starts from (same inputs, actions and network; the optimiser starts afresh), recorded in
    ``init_from.json``: the next stage of a curriculum, with rewards or fields of its own.
    """
    import torch
    from stable_baselines3.common.callbacks import CheckpointCallback
    from stable_baselines3.common.vec_env import VecCheckNan

    out = Path(out)
    saved = out / "train_config.yaml"
    checkpoint = latest_checkpoint(out) if resume else None
    if init_from is not None and checkpoint is not None:
        raise TrainConfigError("--init-from: only for a run's start; a resumed run continues from its checkpoint")
    if init_from is not None and not Path(init_from).is_file():
        raise TrainConfigError(f"--init-from: no model file {str(init_from)!r}")
    if resume:
        if not saved.is_file() or checkpoint is None:
            raise TrainConfigError(f"--resume: {out} holds no train_config.yaml and checkpoint to resume from")
        before = TrainConfig.from_file(saved).model_dump(exclude={"timesteps"})
        now = config.model_dump(exclude={"timesteps"})
        changed = sorted(k for k in now if now[k] != before[k])
        if changed:
            raise TrainConfigError(f"--resume: settings differ from the saved run in {', '.join(changed)}")
    elif saved.exists() or (out / "model.zip").exists():
        raise TrainConfigError(f"--out {out}: already holds a run; pass --resume or choose another folder")
    config.training_scenario()  # a bad scenario override fails here, before the folder is written
    algo = algorithm_class(config.algo)
    source_model = None
    if init_from is not None:
        try:
            source_model = algo.load(str(init_from), device="cpu")
        except Exception as e:  # not an SB3 model file of this algorithm
            raise TrainConfigError(f"--init-from {init_from}: cannot be read as a {config.algo} model ({e})") from None
    out.mkdir(parents=True, exist_ok=True)
    config.dump(saved)
    torch.set_num_threads(1)
    start = 0
    if checkpoint is not None:
        start = int(CHECKPOINT.search(checkpoint.name).group(1))
    # a resumed run, or one that starts from another's weights, draws fresh training fields
    # rather than replaying the first ones (seeded by the steps trained before it)
    trained_before = start if source_model is None else int(source_model.num_timesteps)
    env_seed = training_fields_seed(config, trained_before)
    slots = make_vec_env(config, seed=env_seed)
    venv: Any = slots
    if check_nan:
        venv = VecCheckNan(venv, raise_exception=True)
    if checkpoint is not None:
        model = algo.load(str(checkpoint), env=venv, device="cpu")
    else:
        policy_kwargs: dict[str, Any] = {"net_arch": list(config.net_arch), "log_std_init": config.log_std_init}
        policy: Any = "MlpPolicy"
        if is_recurrent(config.algo):
            from apf_marl.training.recurrent import SequenceLstmPolicy

            policy = SequenceLstmPolicy
            policy_kwargs["lstm_hidden_size"] = config.lstm_size
        if config.critic == "centralised":
            from apf_marl.training.centralised import CentralisedCriticPolicy

            policy = CentralisedCriticPolicy
            policy_kwargs["actor_inputs"] = slots.actor_size
        ent_coef = config.ent_coef
        if config.bound_loss > 0:
            from apf_marl.training.bound_loss import BoundedMeanPolicy

            # the policy returns ent_coef·H − bound_loss·excess as its entropy (bound_loss module doc)
            policy = BoundedMeanPolicy
            policy_kwargs.update(entropy_weight=config.ent_coef, bound_weight=config.bound_loss)
            ent_coef = 1.0
        model = algo(
            policy,
            venv,
            learning_rate=config.learning_rate_value(),
            n_steps=config.n_steps,
            batch_size=config.batch_size,
            n_epochs=config.n_epochs,
            gamma=config.gamma,
            gae_lambda=config.gae_lambda,
            clip_range=config.clip_range,
            ent_coef=ent_coef,
            # the mask normalises the real samples itself (or leaves them raw, as asked)
            normalize_advantage=config.normalize_advantage and not config.mask_padding,
            use_sde=config.use_sde,
            sde_sample_freq=config.sde_sample_freq,
            policy_kwargs=policy_kwargs,
            seed=config.seed,
            device="cpu",
            verbose=0,
        )
        if init_from is not None:
            try:
                _start_from_weights(model, source_model, Path(init_from), out,
                                    config.log_std_init if config.reset_log_std else None)
            except TrainConfigError:
                saved.unlink()  # a refused start leaves the folder as it was
                if not any(out.iterdir()):
                    out.rmdir()
                raise
    if slots.features is not None:  # once the run has started: a refused start leaves the folder as it was
        (out / POLICY_INPUTS).write_text(json.dumps(slots.features.record(), indent=1) + "\n")
    # the log up to the checkpoint resumed from (a killed run may have logged past it)
    earlier = [r for r in _earlier_progress(out / "logs") if checkpoint is not None
               and float(r.get("time/total_timesteps") or 0) <= start]
    model.set_logger(_logger(out / "logs"))
    callbacks = [
        CheckpointCallback(save_freq=max(config.checkpoint_every // venv.num_envs, 1),
                           save_path=str(out / "checkpoints"),
                           name_prefix="model"),
    ]
    if config.mask_padding:
        from apf_marl.training.padding_mask import padding_mask_callback

        callbacks.append(padding_mask_callback(normalise=config.normalize_advantage))
    if config.critic_warmup:
        from apf_marl.training.critic_warmup import critic_warmup_callback

        callbacks.append(critic_warmup_callback(config.critic_warmup))
    if progress:
        callbacks.append(_progress_callback(config.timesteps, start))
    remaining = max(config.timesteps - start, 0)
    if remaining:
        model.learn(total_timesteps=remaining, callback=callbacks, reset_num_timesteps=checkpoint is None)
    model.logger.close()
    merge_progress(out / "logs", earlier)
    path = out / "model.zip"
    model.save(str(path))
    venv.close()
    return path
