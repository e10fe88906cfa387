"""Scripted controllers: a registry over the APF family.

    >>> from apf_marl import controllers
    >>> ctrl = controllers.make("negotiated_apf", env, tau=15.0)
    >>> actions = ctrl.act(observations)
    >>> ppo = controllers.make("ppo:runs/ppo_open/model.zip", env)          # a trained policy
    >>> res = controllers.make("residual:runs/res/model.zip", env)          # base APF + residual
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from apf_marl.controllers.base import Controller
from apf_marl.controllers.escape_apf import AApf, BApf
from apf_marl.controllers.negotiated_apf import NegotiatedApf
from apf_marl.controllers.params import ControllerError
from apf_marl.controllers.t_apf import TraditionalApf

__all__ = ["Controller", "ControllerError", "display_name", "make", "names", "validate"]

RE_IMPLEMENTED = ("a_apf", "b_apf")
"""Comparators re-implemented from APF_NOTES.md (seed 000 does not describe them): starred in tables."""

_REGISTRY: dict[str, type[Controller]] = {
    "t_apf": TraditionalApf,
    "negotiated_apf": NegotiatedApf,
    "a_apf": AApf,
    "b_apf": BApf,
}


def names() -> list[str]:
    """Registered controller names."""
    return sorted(_REGISTRY)


def display_name(name: str) -> str:
    """Short table label: ``a_apf*`` for our re-implementations, ``residual:RUN`` for
    ``residual:runs/RUN/model.zip``."""
    kind, sep, path = name.partition(":")
    if sep:
        model = Path(path)
        run = model.parent.parent.name if model.parent.name == "checkpoints" else model.parent.name
        return f"{kind}:{run or model.stem}"
    return f"{name}*" if name in RE_IMPLEMENTED else name


def _allowed() -> str:
    return f"{', '.join(names())}, or ppo:PATH / residual:PATH to a model.zip from `apf-marl train`"


def validate(name: str) -> None:
    """Raise :class:`ControllerError` unless ``name`` is a registered controller or a learned
    policy spec (``ppo:PATH`` / ``residual:PATH``) whose model file exists."""
    kind, sep, path = name.partition(":")
    if sep:
        from apf_marl.controllers.learned import LEARNED_KINDS

        if kind not in LEARNED_KINDS:
            raise ControllerError(f"unknown controller {name!r}; allowed: {_allowed()}")
        if not Path(path).is_file():
            raise ControllerError(f"controller {name!r}: no model file {path!r}")
    elif name not in _REGISTRY:
        raise ControllerError(f"unknown controller {name!r}; allowed: {_allowed()}")


def make(name: str, env: Any = None, **params: Any) -> Controller:
    """Controller ``name`` for ``env`` (or ``scenario=`` and ``layout=``), parameters from
    ``configs/apf_seed000.yaml`` overridden by ``params``; ``ppo:PATH`` and ``residual:PATH``
    load a trained policy (apf_marl.controllers.learned)."""
    validate(name)
    kind, sep, path = name.partition(":")
    if sep:
        from apf_marl.controllers.learned import LearnedPolicy

        return LearnedPolicy(env, path=path, kind=kind, **params)
    return _REGISTRY[name](env, **params)
