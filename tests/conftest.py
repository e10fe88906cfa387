"""Shared helpers: a minimal valid scenario dict to patch, and action helpers."""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest


BASE: dict[str, Any] = {
    "name": "test",
    "dt": 0.1,
    "max_steps": 1000,
    "bounds": {"min": [-1000.0, -1000.0, 0.0], "max": [1000.0, 1000.0, 500.0]},
    "uav": {"speed": [0.0, 20.0], "turn_rate": [-0.5, 0.5], "climb_rate": [-0.5, 0.5]},
    "agents": [{"start": [0.0, 0.0, 100.0], "goal": [900.0, 0.0, 100.0]}],
    "obstacles": [],
    "link": {"delay": 0.0, "drop": 0.0},
}


def scenario(**patch: Any) -> dict[str, Any]:
    """A deep copy of BASE with top-level keys replaced (nested dicts merged one level)."""
    out = copy.deepcopy(BASE)
    for k, v in patch.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = {**out[k], **v}
        else:
            out[k] = v
    return out


def constant_action(env, agent: str, v: float = 1.0, w: float = 0.0, m: float = 0.0) -> np.ndarray:
    a = np.zeros(env.action_space(agent).shape, dtype=np.float32)
    a[:3] = (v, w, m)
    return a


@pytest.fixture
def make_scenario():
    return scenario
