"""BenchMARL: apf-marl's scenarios as a BenchMARL task, without editing BenchMARL.

    >>> from apf_marl.integrations.benchmarl import ApfMarlTask
    >>> from benchmarl.algorithms import MappoConfig
    >>> from benchmarl.experiment import Experiment, ExperimentConfig
    >>> from benchmarl.models.mlp import MlpConfig
    >>> task = ApfMarlTask.SCENARIO.get_task({"scenario": "crossing_3uav", "max_steps": 600})
    >>> Experiment(task=task, algorithm_config=MappoConfig.get_from_yaml(), model_config=MlpConfig.get_from_yaml(),
    ...            critic_model_config=MlpConfig.get_from_yaml(), seed=0, config=ExperimentConfig.get_from_yaml()).run()

BenchMARL 1.5.2 pins ``torchrl < 0.12`` while the rest of the project uses TorchRL 0.14, so it
lives in its own virtualenv (``make test-benchmarl``; docs/integrations.md).  The env is the
TorchRL wrapper of :mod:`apf_marl.integrations.torchrl` (one group ``uav``, each UAV's episode
ending at its own step, the global state for MAPPO's critic, numeric infos); the task's config is
``scenario`` (a bundled name, a path or a dict), ``max_steps`` and any scenario ``overrides``.
"""

from __future__ import annotations

import copy
from typing import Any, Callable

try:
    from benchmarl.environments.common import Task, TaskClass
    from torchrl.data import Composite
    from torchrl.envs import EnvBase
except ImportError as e:  # pragma: no cover
    raise ImportError("apf_marl.integrations.benchmarl needs BenchMARL (its own venv: make test-benchmarl)") from e

from apf_marl.integrations.torchrl import torchrl_env

__all__ = ["ApfMarlTask", "ApfMarlTaskClass"]


def _only(spec: Composite, groups: list[str], key: str) -> Composite:
    """``spec`` keeping, in each group, only ``key`` (and dropping the global state)."""
    out = spec.clone()
    for group in groups:
        for k in list(out[group].keys()):
            if k != key:
                del out[group][k]
        if out[group].is_empty():
            del out[group]
    if "state" in out.keys():
        del out["state"]
    return out


class ApfMarlTaskClass(TaskClass):
    """An apf-marl scenario as a BenchMARL task (continuous actions, a global state)."""

    def get_env_fun(self, num_envs: int, continuous_actions: bool, seed: int | None,
                    device: Any) -> Callable[[], EnvBase]:
        config = copy.deepcopy(self.config)
        scenario = config.pop("scenario", "crossing_3uav")
        overrides = dict(config.pop("overrides", None) or {})
        if "max_steps" in config:
            overrides["max_steps"] = int(config.pop("max_steps"))
        if config:
            raise ValueError(f"apf_marl task config: unknown keys {sorted(config)}; allowed: scenario, max_steps, "
                             "overrides")
        return lambda: torchrl_env(scenario, device=device, seed=seed, **overrides)

    def supports_continuous_actions(self) -> bool:
        return True

    def supports_discrete_actions(self) -> bool:
        return False

    def has_state(self) -> bool:
        return True

    def has_render(self, env: EnvBase) -> bool:
        return False

    def max_steps(self, env: EnvBase) -> int:
        return int(env._env.scenario.max_steps)  # the wrapped ParallelEnv's (max_steps override included)

    def group_map(self, env: EnvBase) -> dict[str, list[str]]:
        return env.group_map

    def state_spec(self, env: EnvBase) -> Composite | None:
        return Composite({"state": env.observation_spec["state"].clone()}) if "state" in env.observation_spec else None

    def action_mask_spec(self, env: EnvBase) -> Composite | None:
        return None

    def observation_spec(self, env: EnvBase) -> Composite:
        return _only(env.observation_spec, list(self.group_map(env)), "observation")

    def info_spec(self, env: EnvBase) -> Composite | None:
        spec = _only(env.observation_spec, list(self.group_map(env)), "info")
        return None if spec.is_empty() else spec

    def action_spec(self, env: EnvBase) -> Composite:
        return env.full_action_spec

    @staticmethod
    def env_name() -> str:
        return "apf_marl"


class ApfMarlTask(Task):
    """apf-marl's task: ``ApfMarlTask.SCENARIO.get_task({"scenario": NAME, ...})``."""

    SCENARIO = None

    @staticmethod
    def associated_class() -> type[TaskClass]:
        return ApfMarlTaskClass
