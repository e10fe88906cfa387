"""Scenarios as data: the named files of ``envs/``, loading, validation and overrides.

    >>> from apf_marl import scenarios
    >>> scenarios.names()                       # the bundled scenarios
    >>> s = scenarios.load("crossing_3uav", link={"delay": 0.5})
"""

from __future__ import annotations

import copy
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from apf_marl.scenarios.build import (
    build_obstacles, check_missions, check_obstacles, goal_steering, obstacle_steering, wind_model,
)
from apf_marl.scenarios.errors import ScenarioError, format_validation_error, read_unions
from apf_marl.scenarios.generators import GENERATOR_SPECS, generate_field
from apf_marl.scenarios.spec import Scenario, bind_generators

bind_generators(GENERATOR_SPECS)  # Scenario.generator: the union of every generator module's spec
read_unions(Scenario)  # the obstacle and generator tags, for the error messages

__all__ = [
    "Scenario",
    "ScenarioError",
    "build_obstacles",
    "wind_model",
    "goal_steering",
    "obstacle_steering",
    "dump",
    "generate_field",
    "load",
    "merge",
    "names",
    "validate",
]


def _bundled() -> Any:
    return resources.files("apf_marl.envs")


def names() -> list[str]:
    """Names of the scenarios bundled with the package (the files of ``envs/``)."""
    return sorted(p.name[: -len(".yaml")] for p in _bundled().iterdir() if p.name.endswith(".yaml"))


def _read_yaml(text: str, source: str) -> dict[str, Any]:
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise ScenarioError(f"invalid scenario {source}: not valid YAML: {e}") from None
    if data is None:
        raise ScenarioError(f"invalid scenario {source}: the file is empty")
    if not isinstance(data, dict):
        raise ScenarioError(
            f"invalid scenario {source}: the top level must be a mapping of keys, got {type(data).__name__}"
        )
    return data


def merge(base: dict[str, Any], patch: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``patch`` applied, nested dicts merged key by key (neither is changed)."""
    out = copy.deepcopy(base)
    for key, value in patch.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def validate(data: dict[str, Any], source: str = "<dict>") -> Scenario:
    """Validate a scenario dict into a :class:`Scenario`, or raise :class:`ScenarioError`."""
    if not isinstance(data, dict):
        raise ScenarioError(f"invalid scenario {source}: expected a mapping, got {type(data).__name__}")
    try:
        scenario = Scenario.model_validate(data)
    except ValidationError as e:
        raise ScenarioError(format_validation_error(e, Scenario, source)) from None
    try:
        check_obstacles(scenario, scenario.obstacles)
        if scenario.agents is not None:
            check_missions(scenario, scenario.agents, build_obstacles(scenario.obstacles))
    except ScenarioError as e:
        raise ScenarioError(f"invalid scenario {source}: {e}") from None
    return scenario


def load(scenario: str | Path | dict[str, Any] | Scenario = "crossing_3uav", **overrides: Any) -> Scenario:
    """Load a scenario by bundled name, file path, dict or Scenario, then apply ``overrides``.

    Overrides patch the scenario dict before validation; nested dicts merge key by key, so
    ``link={"delay": 0.5}`` changes the delay and keeps the rest of the link section.
    """
    if isinstance(scenario, Scenario):
        data, source = scenario.model_dump(), f"'{scenario.name}'"
    elif isinstance(scenario, dict):
        data, source = scenario, "<dict>"
    elif isinstance(scenario, (str, Path)):
        name = str(scenario)
        bundled = _bundled() / f"{name}.yaml"
        if "/" not in name and not name.endswith((".yaml", ".yml")) and bundled.is_file():
            data, source = _read_yaml(bundled.read_text(), f"'{name}'"), f"'{name}'"
        elif Path(name).is_file():
            data, source = _read_yaml(Path(name).read_text(), f"'{name}'"), f"'{name}'"
        else:
            raise ScenarioError(
                f"unknown scenario '{name}': not a file, and not one of the bundled scenarios "
                f"{names()}"
            )
    else:
        raise ScenarioError(f"scenario must be a name, path, dict or Scenario, got {type(scenario).__name__}")
    if overrides:
        data = merge(data, overrides)
    return validate(data, source)


def dump(scenario: Scenario) -> dict[str, Any]:
    """The scenario as a plain dict; ``validate(dump(s)) == s``."""
    return scenario.model_dump()
