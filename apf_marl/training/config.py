"""A training run's settings: one validated record, read from ``configs/*.yaml``, saved with the model."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, ValidationInfo, field_validator

__all__ = ["ALGORITHMS", "INIT_FROM", "POLICY_INPUTS", "TrainConfig", "TrainConfigError", "algorithm_class",
           "init_from_record", "is_recurrent"]

POLICY_INPUTS = "policy_inputs.json"
"""What a run's policy reads, written by ``apf-marl train`` beside ``train_config.yaml``:
``neighbor_slots``, ``obstacle_slots`` and ``size`` of its input vector (the actor's), so that a
flight on another scenario is checked against them rather than inferred from the input size."""

INIT_FROM = "init_from.json"
"""The record a run started from another model's weights keeps (``apf-marl train --init-from``):
``init_from`` (the model's path), ``policy_sha256`` and ``its_agent_steps``."""


def init_from_record(run: str | Path) -> dict[str, Any] | None:
    """``run``'s :data:`INIT_FROM` record, or None for a run trained from scratch."""
    import json

    path = Path(run) / INIT_FROM
    return json.loads(path.read_text()) if path.is_file() else None


class TrainConfigError(ValueError):
    """A bad training setting; the message names the field and what it allows."""


ALGORITHMS = ("ppo", "recurrent_ppo")
"""``algo`` values: SB3's PPO, and sb3-contrib's RecurrentPPO (an LSTM between the features
and the MLP, its state carried through an episode)."""


def algorithm_class(name: str) -> Any:
    """The Stable-Baselines3 class of ``algo`` (SB3 and sb3-contrib are the ``rl`` extra, imported here)."""
    if name not in ALGORITHMS:
        raise TrainConfigError(f"algo: unknown algorithm {name!r}; allowed: {', '.join(ALGORITHMS)}")
    if name == "ppo":
        from stable_baselines3 import PPO

        return PPO
    try:
        from sb3_contrib import RecurrentPPO
    except ImportError as e:  # pragma: no cover
        raise TrainConfigError("algo: recurrent_ppo needs sb3-contrib (pip install 'apf-marl[rl]')") from e
    return RecurrentPPO


def is_recurrent(name: str) -> bool:
    """Whether ``algo`` keeps a state across steps (the policy is fed its last state)."""
    return name == "recurrent_ppo"


Positive = Annotated[float, Field(gt=0)]


class TrainConfig(BaseModel):
    """Everything that determines a training run (saved as ``train_config.yaml`` beside the model)."""

    model_config = ConfigDict(extra="forbid", strict=True)

    algo: Literal["ppo", "recurrent_ppo"] = "ppo"
    scenario: str = "monte_carlo_5km"
    """A bundled scenario name or a scenario file."""
    max_steps: Annotated[int, Field(gt=0)] | None = None
    """Override the scenario's episode limit (steps)."""
    scenario_overrides: dict[str, Any] = {}
    """Patches to ``scenario`` for training, nested as in a scenario file and merged key by key
    (the ``--set`` of ``apf-marl eval``; ``apf-marl train --set`` adds to them):
    ``{rewards: {time: -0.05}}`` changes one weight and keeps the others.  Checked against the
    scenario when the run starts (:meth:`training_scenario`); the episode limit is ``max_steps``."""
    residual: str | None = None
    """Base controller of residual RL (e.g. negotiated_apf); null: plain PPO.  A scripted
    controller only: a config file never names a model to load (a checkpoint is code)."""
    alpha: Annotated[float, Field(gt=0, le=2)] = 0.5
    """Residual scale α of clip(base + α·r)."""
    residual_channels: list[Literal["speed", "turn", "climb"]] | None = None
    """The command slots the residual corrects (``speed`` v, ``turn`` ω, ``climb`` μ); the others
    are flown as the base commands them (a project option; null: all three).  The policy still
    outputs three numbers, and the ones left out are ignored in training and evaluation alike.
    Only with ``residual``."""
    residual_gate: list[Annotated[float, Field(ge=0)]] | None = None
    """[inner, outer] metres: the residual's α fades linearly from full authority at ``outer``
    from the nearest obstacle surface, wall, floor, ceiling or neighbour to none at ``inner``
    (:class:`~apf_marl.training.residual.ResidualGate`, a project addition); null: full
    authority everywhere.  Only with ``residual``."""
    residual_speed: Literal["additive", "relative"] = "additive"
    """How the residual corrects the speed slot: ``additive``, clip(b + α·r) as every slot, or
    ``relative``, v′ = v·(1 + α·r), in proportion to the base's speed, so a correction can never
    stop a UAV its base keeps moving (a project addition,
    :func:`~apf_marl.training.residual.residual_command`).  Only with ``residual``."""
    residual_charge: Annotated[float, Field(le=0)] = 0.0
    """Per step: ``residual_charge · Σ|r|`` over the slots the residual corrects, r the policy's
    output clipped to [−1, 1] (a project addition, :func:`~apf_marl.training.residual.residual_cost`),
    so that a correction has to pay for itself (what it did on the swarm residuals: docs/training.md,
    "Residual charge").  It charges the output, not its effect, so a correction the command bounds
    cut off (v at its maximum) still costs.  0: off.  Training only.  Only with ``residual``."""
    timesteps: Annotated[int, Field(gt=0)] = 100_000
    """Agent-steps to train for (SB3's total_timesteps)."""
    seed: Annotated[int, Field(ge=0)] = 0
    n_envs: Annotated[int, Field(gt=0, le=256)] = 4
    field_stream: Annotated[int, Field(ge=0)] = 0
    """Mixed into the seed of the training fields of a run that starts from other weights
    (``--init-from``) or resumes: 0 draws them from ``[seed, agent-steps trained before]``, as every
    run did before this setting; ``k > 0`` from ``[seed, agent-steps trained before, k]``.  A stage
    whose starting weights have the same agent-step count as an earlier stage's (SB3 counts each
    stage from 0) would otherwise train on that stage's fields in the same order."""
    checkpoint_every: Annotated[int, Field(gt=0)] = 50_000
    """Agent-steps between checkpoints."""
    learning_rate: Positive = 3e-4
    learning_rate_schedule: Literal["constant", "linear"] = "constant"
    """``constant``: ``learning_rate`` throughout; ``linear``: from ``learning_rate`` at the first
    update down to 0 at ``timesteps`` (the PPO paper's Atari runs; CleanRL's PPO default), which
    makes the last updates small so that the final policy and its neighbouring checkpoints agree."""
    n_steps: Annotated[int, Field(gt=1)] = 512
    """Rollout length per slot (PPO)."""
    batch_size: Annotated[int, Field(gt=1)] = 256
    n_epochs: Annotated[int, Field(gt=0)] = 10
    gamma: Annotated[float, Field(gt=0, le=1)] = 0.99
    gae_lambda: Annotated[float, Field(gt=0, le=1)] = 0.95
    clip_range: Positive = 0.2
    ent_coef: Annotated[float, Field(ge=0)] = 0.0
    normalize_advantage: bool = True
    """PPO's advantage normalisation (SB3's ``normalize_advantage``: each minibatch's advantages
    scaled to mean 0 and standard deviation 1; with ``mask_padding``, the rollout's real samples').
    false: the raw GAE advantages, so an update is as large as the advantages themselves.  For a
    residual on a base that is already good the advantages are small and mostly noise, which
    normalisation scales up to the size of a real signal (a project option; SB3's default: true)."""
    log_std_init: float = 0.0
    """Initial log σ of the Gaussian policy (a residual starts quieter with a negative value).
    With ``use_sde``, the log σ of gSDE's noise weights, one per latent feature and action."""
    reset_log_std: bool = False
    """With ``--init-from``: start from the other model's weights but with log σ set to
    ``log_std_init`` (off: its log σ too).  A late stage that explores quietly sees in training
    what its deterministic policy does in evaluation (docs/training.md, "Quiet exploration")."""
    bound_loss: Annotated[float, Field(ge=0)] = 0.0
    """Weight of a penalty on the policy's mean action beyond ±1.1, summed over the channels and
    squared (rl_games' bound loss; :mod:`~apf_marl.training.bound_loss`, a project option): a mean
    far beyond a bound flies the bound in nearly every sample, so PPO cannot learn to fly
    anything else there.  0: off, SB3's ``MlpPolicy`` as before.  ``algo: ppo`` with the local critic only."""
    critic_warmup: Annotated[int, Field(ge=0)] = 0
    """Agent-steps at the start of the run during which only the value function learns: the
    policy network, action head and log σ are frozen (a critic burn-in as in Residual Policy
    Learning, :mod:`~apf_marl.training.critic_warmup`; a project option).  0: off.  PPO only."""
    mask_padding: bool = False
    """Leave the padding slots of a swarm VecEnv (a UAV that has ended, until its world resets)
    out of PPO's policy and value losses (:mod:`~apf_marl.training.padding_mask`; a project
    option, off by default, so every earlier run trains as it did).  PPO only."""
    use_sde: bool = False
    """Explore with generalised state-dependent noise (gSDE, Raffin, Kober & Stulp, CoRL 2021;
    SB3's ``use_sde``) instead of noise drawn afresh at every step: the noise is a linear map of the policy's
    last hidden layer, with weights drawn every ``sde_sample_freq`` steps, so it changes as
    smoothly as the state does.  A charge on turning (``rewards.heading``) then bills the
    policy's own weave rather than the step-to-step jitter of the noise.  Evaluation flies the
    mean and is unaffected."""
    sde_sample_freq: Annotated[int, Field(ge=-1)] = -1
    """Steps between draws of gSDE's noise weights; -1: once per rollout (SB3's default).  Only
    with ``use_sde``."""
    net_arch: list[Annotated[int, Field(gt=0)]] = [64, 64]
    lstm_hidden_size: Annotated[int, Field(gt=0)] | None = None
    """Width of the LSTM of ``algo: recurrent_ppo`` (one layer each for the actor and the critic,
    sb3-contrib's default); null: 128.  Only with ``recurrent_ppo``."""
    bounds_features: bool = False
    """Feed the policy the bounds block of :class:`~apf_marl.training.features.PolicyFeatures`
    (distances to the walls, floor and ceiling).  Off by default so that runs saved before it
    existed load as they were trained; ``configs/ppo_swarm_mc5km.yaml`` turns it on."""
    surface_features: bool = False
    """Feed the policy the surface block of :class:`~apf_marl.training.features.PolicyFeatures`
    (13 range rays and each obstacle slot's closest surface point).  Off by default, like
    ``bounds_features``; ``configs/ppo_mc5km_rays.yaml`` turns it on."""
    course_features: bool = False
    """Feed the policy the collision-course block of :class:`~apf_marl.training.features.PolicyFeatures`
    (each neighbor slot's predicted closest approach: threat, urgency and side; a project
    addition, :mod:`apf_marl.training.course`).  Off by default, like ``bounds_features``."""
    course_distance: Positive | None = None
    """m: the predicted miss below which the collision-course block counts a neighbour as a threat
    (D of :mod:`apf_marl.training.course`); null: 5·L_safe.  Only with ``course_features``."""

    critic: Literal["local", "centralised"] = "local"
    """What the value function reads: ``local``, the policy's own inputs (independent PPO with a
    shared policy); ``centralised``, those and every other UAV of the world as it is, undelayed
    (MAPPO's agent-specific global state; :mod:`apf_marl.training.centralised`).  Training only:
    the actor reads the same inputs either way, so evaluation is unchanged.  ``algo: ppo`` only."""

    progress_reward: Literal["euclidean", "geodesic", "geodesic_climb"] = "euclidean"
    """The progress term of the training reward: ``euclidean``, the scenario's own (the
    reduction of the straight-line goal distance); ``geodesic``, the reduction of the shortest
    path to the goal that keeps L_safe from the obstacles (:mod:`apf_marl.training.geodesic`, a
    project addition: it has none of the straight line's local minima behind a U-shape);
    ``geodesic_climb``, the same with the altitude difference costed at the steepest
    flight-path angle (a UAV cannot climb faster than v·sin γ_max; a second addition).
    Training only: the policy's inputs and every evaluation are unchanged."""
    geodesic_margin: Annotated[float, Field(ge=0)] | None = None
    """m: the clearance from every obstacle that Φ's paths keep (a geodesic ``progress_reward``
    only); null: the scenario's L_safe.  A wider margin pays the way round that keeps a buffer
    outside L_safe, so a policy that follows Φ's path loosely still keeps L_safe."""

    closing_reward: Annotated[float, Field(le=0)] = 0.0
    """Per step: a charge for flying on a collision course with another UAV (a project addition,
    :mod:`apf_marl.training.closing`): ``closing_reward · max(0, 1 − d*/closing_distance)``, with d*
    the closest approach to any other flying UAV predicted on straight lines over the next
    ``closing_horizon`` seconds.  0: off.  Training only, like ``progress_reward``; the env's own
    ``rewards.separation`` charges a step only once two UAVs are closer than L_safe."""
    closing_horizon: Positive = 5.0
    """s: how far ahead ``closing_reward`` predicts.  Only with ``closing_reward``."""
    closing_distance: Positive | None = None
    """m: the predicted miss below which ``closing_reward`` charges; null: the scenario's L_safe.
    Only with ``closing_reward``."""
    energy_reward: Annotated[float, Field(le=0)] = 0.0
    """Per step: ``energy_reward`` per kJ of the step's propulsion energy, as the ``energy`` metric
    counts it (a project addition, :mod:`apf_marl.training.energy`); 0: off.  Training only, like
    ``progress_reward``.  :func:`~apf_marl.training.energy.range_weight` gives the weight at which
    a policy that reads one step ahead flies at the speed of least energy per metre."""

    def learning_rate_value(self) -> Any:
        """The ``learning_rate`` argument of the SB3 algorithm: a number, or a schedule of SB3's
        ``progress_remaining`` (1 at the start of the run, 0 at ``timesteps``; a resumed run
        continues the same line because SB3 counts its progress over the whole run)."""
        if self.learning_rate_schedule == "constant":
            return self.learning_rate
        from stable_baselines3.common.utils import LinearSchedule

        return LinearSchedule(self.learning_rate, 0.0, 1.0)

    def scenario_arguments(self) -> dict[str, Any]:
        """The keyword overrides of ``apf_marl.parallel_env(scenario, ...)`` for this run:
        ``scenario_overrides`` and ``max_steps``."""
        limit = {"max_steps": self.max_steps} if self.max_steps is not None else {}
        return {**self.scenario_overrides, **limit}

    def training_scenario(self) -> Any:
        """The validated scenario this run trains on; raises :class:`TrainConfigError` naming
        ``scenario_overrides`` when a patch does not fit it."""
        from apf_marl import scenarios

        try:
            return scenarios.load(self.scenario, **self.scenario_arguments())
        except scenarios.ScenarioError as e:
            field = "scenario_overrides" if self.scenario_overrides else "scenario"
            raise TrainConfigError(f"{field}: {' '.join(str(e).split())}") from None

    def feature_switches(self) -> dict[str, Any]:
        """The optional blocks of :class:`~apf_marl.training.features.PolicyFeatures` this run's
        policy reads (and the collision-course block's distance, when set), as its keyword arguments."""
        switches: dict[str, Any] = {"bounds": self.bounds_features, "surface": self.surface_features,
                                    "course": self.course_features}
        if self.course_distance is not None:
            switches["course_distance"] = self.course_distance
        return switches

    @classmethod
    def parse(cls, data: dict[str, Any], source: str = "config") -> "TrainConfig":
        try:
            return cls.model_validate(data)
        except ValidationError as e:
            first = e.errors()[0]
            field = ".".join(str(p) for p in first["loc"]) or "(top level)"
            allowed = ""
            if first["type"] == "extra_forbidden":
                allowed = f"; allowed fields: {', '.join(cls.model_fields)}"
            raise TrainConfigError(f"{source}: {field}: {first['msg']}{allowed}") from None

    @field_validator("lstm_hidden_size")
    @classmethod
    def _lstm_only_when_recurrent(cls, size: int | None, info: ValidationInfo) -> int | None:
        algo = info.data.get("algo", "ppo")
        if size is not None and not is_recurrent(algo):
            raise ValueError(f"applies to algo recurrent_ppo only, not {algo!r}")
        return size

    @field_validator("sde_sample_freq")
    @classmethod
    def _sample_freq_of_sde(cls, freq: int, info: ValidationInfo) -> int:
        if freq != -1 and not info.data.get("use_sde", False):
            raise ValueError("applies with use_sde: true only")
        if freq == 0:
            raise ValueError("must be a positive number of steps or -1 (once per rollout), got 0")
        return freq

    @field_validator("scenario_overrides")
    @classmethod
    def _limit_has_its_own_field(cls, patch: dict[str, Any]) -> dict[str, Any]:
        if "max_steps" in patch:
            raise ValueError("max_steps has its own setting (max_steps), not a scenario override")
        return patch

    @field_validator("residual_channels", "residual_gate", "residual_charge", "residual_speed")
    @classmethod
    def _of_a_residual(cls, value: Any, info: ValidationInfo) -> Any:
        if value is None or (info.field_name == "residual_charge" and value == 0.0) or value == "additive":
            return value
        if info.data.get("residual") is None:
            raise ValueError("applies to residual RL only (set residual to a base controller)")
        if info.field_name == "residual_gate" and (len(value) != 2 or not value[0] < value[1]):
            raise ValueError(f"must be [inner, outer] metres with inner < outer, got {value}")
        if info.field_name == "residual_channels" and (not value or len(set(value)) != len(value)):
            raise ValueError(f"must name each of speed, turn, climb at most once and at least one, got {value}")
        return value

    @field_validator("critic_warmup", "mask_padding", "critic", "bound_loss")
    @classmethod
    def _ppo_only(cls, value: Any, info: ValidationInfo) -> Any:
        """Options that reach into SB3's PPO (its policy's parameters, its rollout buffer, its
        critic): refused with RecurrentPPO, whose LSTM and buffer are others."""
        algo = info.data.get("algo", "ppo")
        on = value == "centralised" if info.field_name == "critic" else bool(value)
        if on and algo != "ppo":
            shown = "centralised " if info.field_name == "critic" else ""
            raise ValueError(f"{shown}applies to algo ppo only, not {algo!r}")
        return value

    @field_validator("critic")
    @classmethod
    def _one_policy_class(cls, critic: str, info: ValidationInfo) -> str:
        """The bound loss and the centralised critic each bring their own SB3 policy class."""
        if critic == "centralised" and info.data.get("bound_loss", 0.0) > 0:
            raise ValueError("centralised is not available with bound_loss > 0 (allowed with it: local)")
        return critic

    @field_validator("geodesic_margin")
    @classmethod
    def _margin_of_a_geodesic(cls, margin: float | None, info: ValidationInfo) -> float | None:
        progress = info.data.get("progress_reward", "euclidean")
        if margin is not None and progress == "euclidean":
            raise ValueError("applies to a geodesic progress_reward only (geodesic or geodesic_climb), "
                             "not 'euclidean'")
        return margin

    @field_validator("course_distance")
    @classmethod
    def _of_a_course_block(cls, distance: float | None, info: ValidationInfo) -> float | None:
        if distance is not None and not info.data.get("course_features", False):
            raise ValueError("applies with course_features: true only")
        return distance

    @field_validator("closing_horizon", "closing_distance")
    @classmethod
    def _of_a_closing_charge(cls, value: float | None, info: ValidationInfo) -> float | None:
        default = cls.model_fields[info.field_name].default
        if value != default and info.data.get("closing_reward", 0.0) == 0.0:
            raise ValueError("applies with a closing_reward below 0 only")
        return value

    @property
    def gate(self) -> tuple[float, float] | None:
        """``residual_gate`` as (inner, outer), or None."""
        return None if self.residual_gate is None else (self.residual_gate[0], self.residual_gate[1])

    @property
    def lstm_size(self) -> int:
        """The LSTM width a recurrent run uses."""
        return 128 if self.lstm_hidden_size is None else self.lstm_hidden_size

    @field_validator("residual")
    @classmethod
    def _scripted_base(cls, name: str | None) -> str | None:
        from apf_marl import controllers

        if name is not None and name.partition("[")[0] not in controllers.names():
            raise ValueError(f"must be a scripted controller ({', '.join(controllers.names())}), got {name!r}; "
                             "a config file cannot name a model to load")
        return name

    @classmethod
    def from_file(cls, path: str | Path, **overrides: Any) -> "TrainConfig":
        path = Path(path)
        try:
            data = yaml.safe_load(path.read_text()) or {}
        except (OSError, yaml.YAMLError) as e:
            raise TrainConfigError(f"{path}: cannot read: {e}") from None
        if not isinstance(data, dict):
            raise TrainConfigError(f"{path}: expected a mapping of settings, got {type(data).__name__}")
        data.update({k: v for k, v in overrides.items() if v is not None})
        return cls.parse(data, str(path))

    def dump(self, path: str | Path) -> None:
        Path(path).write_text(yaml.safe_dump(self.model_dump(), sort_keys=False))
