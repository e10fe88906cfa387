"""Scripted controllers: a registry over the APF family.

    >>> from apf_marl import controllers
    >>> ctrl = controllers.make("negotiated_apf", env, tau=15.0)
    >>> actions = ctrl.act(observations)
"""

from __future__ import annotations

from typing import Any

from apf_marl.controllers.base import Controller
from apf_marl.controllers.escape_apf import AApf, BApf
from apf_marl.controllers.negotiated_apf import NegotiatedApf
from apf_marl.controllers.params import ControllerError
from apf_marl.controllers.t_apf import TraditionalApf

__all__ = ["Controller", "ControllerError", "make", "names"]

_REGISTRY: dict[str, type[Controller]] = {
    "t_apf": TraditionalApf,
    "negotiated_apf": NegotiatedApf,
    "a_apf": AApf,
    "b_apf": BApf,
}


def names() -> list[str]:
    """Registered controller names."""
    return sorted(_REGISTRY)


def make(name: str, env: Any = None, **params: Any) -> Controller:
    """Controller ``name`` for ``env`` (or ``scenario=`` and ``layout=``), parameters from
    ``configs/apf_seed000.yaml`` overridden by ``params``."""
    if name not in _REGISTRY:
        raise ControllerError(f"unknown controller {name!r}; allowed: {', '.join(names())}")
    return _REGISTRY[name](env, **params)
