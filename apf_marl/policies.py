"""Every policy the harness can fly, by spec: the one factory of the evaluation, the CLI and the warm-up.

    >>> from apf_marl import policies
    >>> policies.make("negotiated_apf[safety_margin=0]", env)   # a scripted controller (apf_marl.controllers)
    >>> policies.make("ppo:runs/ppo_open/model.zip", env)        # a trained policy (apf_marl.training.policy)
    >>> policies.make("residual:runs/res/model.zip", env)        # its base controller plus the learned residual

A spec is a registered controller name, optionally with parameter overrides in brackets, or
``KIND:PATH`` with KIND in :data:`LEARNED_KINDS` and PATH a ``model.zip`` from ``apf-marl train``.
The layering runs one way: controllers know nothing of training, training flies controllers,
and this module sits above both.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from apf_marl import controllers
from apf_marl.controllers import Controller, ControllerError
from apf_marl.training.policy import LEARNED_KINDS, LearnedPolicy

__all__ = ["LEARNED_KINDS", "is_learned", "make", "validate"]


def is_learned(spec: str) -> bool:
    """``True`` for a ``KIND:PATH`` spec (a trained policy)."""
    return ":" in spec


def _allowed() -> str:
    kinds = " / ".join(f"{k}:PATH" for k in LEARNED_KINDS)
    return f"{', '.join(controllers.names())}, or {kinds} to a model.zip from `apf-marl train`"


def validate(spec: str) -> None:
    """Raise :class:`ControllerError` (a ValueError) unless ``spec`` names something to fly:
    a registered controller whose parameters are valid, or a trained policy whose model file exists."""
    kind, sep, path = spec.partition(":")
    if not sep:
        if controllers.parse_spec(spec)[0] not in controllers.names():
            raise ControllerError(f"unknown controller {spec!r}; allowed: {_allowed()}")
        controllers.validate(spec)
        return
    if kind not in LEARNED_KINDS:
        raise ControllerError(f"unknown controller {spec!r}; allowed: {_allowed()}")
    if not Path(path).is_file():
        raise ControllerError(f"controller {spec!r}: no model file {path!r}")


def make(spec: str, env: Any = None, **params: Any) -> Controller:
    """The policy ``spec`` for ``env`` (or ``scenario=`` and ``layout=``); ``params`` override a
    scripted controller's parameters (configs/apf_seed000.yaml)."""
    validate(spec)
    if not is_learned(spec):
        return controllers.make(spec, env, **params)
    kind, _, path = spec.partition(":")
    return LearnedPolicy(env, path=path, kind=kind, **params)
