"""A trained Stable-Baselines3 policy as a controller, scored by the same harness as the APFs.

``policies.make("ppo:runs/NAME/model.zip", env)`` flies a plain PPO policy;
``policies.make("residual:runs/NAME/model.zip", env)`` flies its base controller plus the
learned residual (apf_marl.training.residual), and ``residual:runs/NAME/model.zip[channels=speed+turn]``
flies it with the residual on those command slots only (a probe of a run trained on more of them),
and ``[ensemble=runs/B/model.zip+runs/C/model.zip]`` flies the mean action of those runs and this one
(seeds of one recipe or snapshots of one run; the members must agree on everything that decides the flight),
and ``[deterministic=false]`` flies actions sampled from the policy instead of its mean (seeded by the episode).
The run's ``train_config.yaml``, written beside the model by ``apf-marl train``, says which
algorithm, base controller and α produced it; a RecurrentPPO policy (``algo: recurrent_ppo``) is
flown with one LSTM state per UAV.
"""

from __future__ import annotations

import functools
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from apf_marl import controllers
from apf_marl.controllers.base import Controller
from apf_marl.controllers.params import ControllerError
from apf_marl.training.config import POLICY_INPUTS, TrainConfig, algorithm_class, is_recurrent
from apf_marl.training.features import PolicyFeatures
from apf_marl.training.residual import RESIDUAL_CHANNELS, ResidualGate, channel_mask, residual_command

__all__ = ["LearnedPolicy", "LEARNED_KINDS", "run_config_path"]

LEARNED_KINDS = ("ppo", "residual")
"""The ``KIND:PATH`` prefixes of trained policies (``apf_marl.policies.make``)."""


def _flight_settings(config: TrainConfig) -> dict[str, Any]:
    """What decides a run's inputs and how its outputs become a command: an ensemble's members agree on it."""
    return {"algo": config.algo, "residual": config.residual, "alpha": config.alpha,
            "residual_channels": config.residual_channels, "residual_speed": config.residual_speed,
            "residual_gate": config.gate, **config.feature_switches()}


def run_config_path(model_path: Path) -> Path | None:
    """``train_config.yaml`` beside the model, or one folder up (for checkpoints/)."""
    for folder in (model_path.parent, model_path.parent.parent):
        candidate = folder / "train_config.yaml"
        if candidate.is_file():
            return candidate
    return None


@functools.lru_cache(maxsize=8)
def _load(path: str, mtime: float) -> tuple[Any, Any]:
    model_path = Path(path)
    cfg_path = run_config_path(model_path)
    if cfg_path is None:
        raise ControllerError(f"{path}: no train_config.yaml beside the model (written by `apf-marl train`)")
    config = TrainConfig.from_file(cfg_path)
    model = algorithm_class(config.algo).load(str(model_path), device="cpu")
    return model, config


class LearnedPolicy(Controller):
    """``kind`` ``"ppo"`` or ``"residual"``; ``path`` a model.zip saved by ``apf-marl train``."""

    name = "learned"

    def __init__(self, env: Any = None, *, path: str, kind: str = "ppo", scenario: Any = None,
                 layout: Any = None, channels: Sequence[str] | None = None,
                 ensemble: Sequence[str] | None = None, deterministic: bool = True) -> None:
        if kind not in LEARNED_KINDS:
            raise ControllerError(f"unknown learned-policy kind {kind!r}; allowed: {', '.join(LEARNED_KINDS)}")
        model_path = Path(path)
        if not model_path.is_file():
            raise ControllerError(f"{kind}:{path}: no such model file")
        try:
            import torch

            torch.set_num_threads(1)  # a small MLP per step: threads cost more than they give
        except ImportError as e:  # pragma: no cover
            raise ControllerError(f"{kind}:{path}: needs the rl extra (pip install 'apf-marl[rl]')") from e
        self.base: Controller | None = None
        super().__init__(env, scenario=scenario, layout=layout)
        self.model, self.config = _load(str(model_path.resolve()), model_path.stat().st_mtime)
        self.model.policy.set_training_mode(False)  # once here, rather than in every predict()
        self.deterministic = deterministic
        """Fly the policy's mean action (the default of ``apf-marl eval``); False (``[deterministic=false]``):
        actions sampled from the policy's Gaussian with the generator :meth:`reset` seeds (:meth:`_sampled_action`)."""
        if (self.config.residual is not None) != (kind == "residual"):
            trained = f"residual on {self.config.residual}" if self.config.residual else "plain ppo"
            raise ControllerError(f"{kind}:{path}: the model was trained as {trained}; use "
                                  f"{'residual' if self.config.residual else 'ppo'}:{path}")
        if not deterministic:
            self._check_sampling(f"{kind}:{path}", ensemble)
        self.sigma = self.model.policy.log_std.detach().exp().numpy() if not deterministic else None
        """The policy's σ per action channel, read once, when it flies sampled actions."""
        options = ([f"channels={'+'.join(channels)}"] if channels is not None else []) + \
            ([f"ensemble={'+'.join(ensemble)}"] if ensemble else []) + \
            ([] if deterministic else ["deterministic=false"])
        self.name = f"{kind}:{path}" + (f"[{','.join(options)}]" if options else "")
        self.members = [self.model, *self._ensemble(ensemble or ())]
        """The models whose mean action is flown: this run's, then the ``ensemble`` members'."""
        self.gate: ResidualGate | None = None
        self.mask = channel_mask(self._flown_channels(channels))
        """The residual's command slots (``residual_channels``, or the spec's ``channels``), or None: all three."""
        if self.config.residual is not None:
            self.base = controllers.make(self.config.residual, scenario=self.scenario, layout=self.layout)
            self.gate = ResidualGate.of(self.layout, self.scenario, self.config.gate)
        extra = 3 if self.base is not None else 0
        switches = self.config.feature_switches()
        self.features = PolicyFeatures(self.layout, self.scenario, extra=extra, **switches)
        inputs = self.model.observation_space.shape
        # a centralised critic's block follows the actor's inputs; the actor never reads it (zeros here)
        expected = (getattr(self.model.policy, "actor_inputs", inputs[0]),) if len(inputs) == 1 else inputs
        self.critic_padding = inputs[0] - expected[0] if len(inputs) == 1 else 0
        neighbor_slots = self._trained_neighbor_slots(model_path, expected)
        if neighbor_slots is not None:  # trained with more neighbor slots: those are empty here
            self.features = PolicyFeatures(self.layout, self.scenario, extra=extra, **switches,
                                           n_neighbors=neighbor_slots)
        if expected != self.features.space.shape:
            raise ControllerError(f"{self.name}: the model expects observations of shape {expected}, this "
                                  f"scenario gives {self.features.space.shape} (neighbor/obstacle slot counts "
                                  "differ; a scenario may have fewer neighbor slots than the model, not more)")

    def _trained_neighbor_slots(self, model_path: Path, expected: tuple[int, ...]) -> int | None:
        """The neighbor slots the policy trained with, when they differ from this scenario's: read
        from the run's ``policy_inputs.json`` (which also names its obstacle slots, checked here),
        or, for a run trained before that file, inferred from how much longer its input is."""
        config_path = run_config_path(model_path)
        record = config_path.parent / POLICY_INPUTS if config_path is not None else None
        if record is not None and record.is_file():
            trained = json.loads(record.read_text())
            if trained["obstacle_slots"] != self.layout.n_obstacles:
                raise ControllerError(f"{self.name}: the policy trained with {trained['obstacle_slots']} obstacle "
                                      f"slots, this scenario observes {self.layout.n_obstacles} (scenario "
                                      "observation.obstacles must match the training scenario's)")
            if trained["neighbor_slots"] < self.layout.n_neighbors:
                raise ControllerError(f"{self.name}: the policy trained with {trained['neighbor_slots']} neighbor "
                                      f"slots, this scenario observes {self.layout.n_neighbors}; a scenario may "
                                      "have fewer neighbor slots than the model, not more")
            return trained["neighbor_slots"] if trained["neighbor_slots"] != self.layout.n_neighbors else None
        more = (expected[0] - self.features.size) / self.features.per_neighbor if len(expected) == 1 else -1
        return self.layout.n_neighbors + int(more) if more > 0 and more == int(more) else None

    def _ensemble(self, paths: Sequence[str]) -> list[Any]:
        """The models of ``paths``, each checked to fly as this run does (:func:`_flight_settings`)."""
        if paths and is_recurrent(self.config.algo):
            raise ControllerError(f"{self.name}: ensemble= applies to feed-forward policies, not {self.config.algo}")
        ours, members = _flight_settings(self.config), []
        for member in paths:
            member_path = Path(member)
            if not member_path.is_file():
                raise ControllerError(f"{self.name}: no ensemble model file {member!r}")
            model, config = _load(str(member_path.resolve()), member_path.stat().st_mtime)
            theirs = _flight_settings(config)
            differ = [k for k in ours if ours[k] != theirs[k]]
            if model.observation_space.shape != self.model.observation_space.shape:
                differ.append("observation shape")
            if differ:
                raise ControllerError(f"{self.name}: ensemble member {member} differs in {', '.join(differ)}; "
                                      "an ensemble's members may differ in seed and training, not in how they fly")
            model.policy.set_training_mode(False)
            members.append(model)
        return members

    def _check_sampling(self, name: str, ensemble: Sequence[str] | None) -> None:
        """Sampled flight draws from one plain diagonal Gaussian: not from an ensemble (it flies the mean
        of its members' actions), a recurrent policy or a gSDE policy (whose noise lives in SB3's own state)."""
        reason = ("an ensemble flies its members' mean action" if ensemble else
                  "a recurrent policy" if is_recurrent(self.config.algo) else
                  "a gSDE policy (use_sde)" if self.config.use_sde else None)
        if reason is not None:
            raise ControllerError(f"{name}: deterministic=false is not available for {reason}; allowed: "
                                  "a plain ppo or residual run trained without use_sde")

    def _flown_channels(self, channels: Sequence[str] | None) -> Sequence[str] | None:
        """The slots the residual corrects in flight: those it trained on, or the subset of them a
        ``residual:PATH[channels=speed+turn]`` spec names (a probe: the others fly as the base's)."""
        if channels is None:
            return self.config.residual_channels
        if self.config.residual is None:
            raise ControllerError(f"{self.name}: channels= applies to a residual policy only")
        trained = tuple(self.config.residual_channels or RESIDUAL_CHANNELS)
        untrained = [c for c in channels if c in RESIDUAL_CHANNELS and c not in trained]
        if untrained:
            raise ControllerError(f"{self.name}: the run never trained a residual on {', '.join(untrained)}; "
                                  f"allowed: a subset of {', '.join(trained)}")
        try:
            channel_mask(channels)
        except ValueError as e:
            raise ControllerError(f"{self.name}: {e}") from None
        return tuple(channels)

    def reset(self, seed: int | None = None) -> None:
        super().reset(seed)
        if self.base is not None:
            self.base.reset(seed)

    def _predict_recurrent(self, x: np.ndarray, agents: list[str]) -> np.ndarray:
        """RecurrentPPO's action for each agent, fed its own LSTM state: zero at its first step
        after :meth:`reset` (``episode_start``), then the state its last step returned."""
        shape = self.model.policy.lstm_hidden_state_shape  # (layers, 1, hidden)
        zero = np.zeros(shape, dtype=np.float32)
        starts = np.array([a not in self.memory for a in agents])
        states = [self.memory.get(a, {}).get("lstm", (zero, zero)) for a in agents]
        h = np.concatenate([s[0] for s in states], axis=1)
        c = np.concatenate([s[1] for s in states], axis=1)
        action, (h, c) = self.model.predict(x, state=(h, c), episode_start=starts, deterministic=True)
        for i, a in enumerate(agents):
            self.memory[a] = {"lstm": (h[:, i:i + 1], c[:, i:i + 1])}
        return action

    def _deterministic_action(self, inputs: np.ndarray) -> np.ndarray:
        """The policy's mean action for a batch of inputs, clipped to [−1, 1]: what SB3's
        ``predict(deterministic=True)`` returns (the mode of its Gaussian, with or without gSDE, is
        the action net's output), computed by the same layers without building the distribution,
        checking the input and switching to evaluation mode at every call
        (``benchmarks/learned_policy_step.py``). An ensemble's is the mean of its members' clipped actions."""
        actions = [np.clip(a, -1, 1) for a in self.mean_actions(inputs)]
        return actions[0] if len(actions) == 1 else np.mean(actions, axis=0, dtype=np.float32)

    def _sampled_action(self, inputs: np.ndarray) -> np.ndarray:
        """An action drawn from the policy's Gaussian, μ + σ·ε with ε ~ N(0, I) from the generator
        :meth:`reset` seeded, clipped to [−1, 1]: SB3's ``predict(deterministic=False)`` for a
        diagonal Gaussian, with this controller's own generator rather than torch's global one, so
        an episode's draws depend on its seed alone (the same field flies the same way in any worker)."""
        mean = self.mean_actions(inputs)[0]
        return np.clip(mean + self.sigma * self.rng.standard_normal(mean.shape), -1, 1).astype(np.float32)

    def mean_actions(self, inputs: np.ndarray) -> list[np.ndarray]:
        """Each member's mean action (its action net's output, not clipped) for a batch of
        policy inputs (``self.features`` of the observations): what the Gaussian is centred on,
        which may lie beyond the ±1 the flown command is clipped to (``examples/speed_channel.py``)."""
        import torch

        x = torch.as_tensor(inputs)
        with torch.no_grad():
            out = []
            for model in self.members:
                policy = model.policy
                features = policy.extract_features(x, policy.pi_features_extractor)
                out.append(policy.action_net(policy.mlp_extractor.forward_actor(features)).numpy())
        return out

    def outputs(self, observations: np.ndarray, agents: list[str]) -> tuple[np.ndarray | None, np.ndarray]:
        """The base controller's actions (None for plain PPO) and the policy's ``(n, 3)`` outputs
        for a batch of raw observations, before :meth:`combine` makes them the command (a
        diagnostic, ``examples/residual_outputs.py``; :meth:`act_batch` flies them). A call is a step:
        it moves a recurrent policy's memory and a stateful base controller's, as :meth:`act_batch` does."""
        base = None
        if self.base is not None:
            base = self.base.act_batch(observations, agents)
            x = np.concatenate([observations, base[:, :3]], axis=1)
        else:
            x = observations
        inputs = self.features(x)
        if self.critic_padding:
            inputs = np.concatenate([inputs, np.zeros((len(inputs), self.critic_padding), np.float32)], axis=1)
        if is_recurrent(self.config.algo):
            action = self._predict_recurrent(inputs, agents)
        elif self.deterministic:
            action = self._deterministic_action(inputs)
        else:
            action = self._sampled_action(inputs)
        return base, np.asarray(action, dtype=np.float32).reshape(len(agents), -1)

    def combine(self, observations: np.ndarray, base: np.ndarray | None, action: np.ndarray) -> np.ndarray:
        """The actions flown from :meth:`outputs`' ``base`` and ``action`` for ``observations``: the
        residual command of the run's α, gate, channels and speed rule (:func:`residual_command`),
        or the policy's action clipped to [−1, 1] for plain PPO.  No state moves."""
        if base is not None:
            gate = self.gate(observations) if self.gate is not None else None
            return residual_command(base, action, self.config.alpha, gate, self.mask, self.config.residual_speed)
        out = np.zeros((len(action), self.action_size), dtype=np.float32)
        out[:, :3] = np.clip(action, -1.0, 1.0)
        return out

    def act_batch(self, observations: np.ndarray, agents: list[str]) -> np.ndarray:
        base, action = self.outputs(observations, agents)
        return self.combine(observations, base, action)
