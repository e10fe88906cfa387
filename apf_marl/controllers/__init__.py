"""Scripted controllers: a registry over the APF family.

    >>> from apf_marl import controllers
    >>> ctrl = controllers.make("negotiated_apf", env, tau=15.0)
    >>> actions = ctrl.act(observations)
    >>> off = controllers.make("negotiated_apf[safety_margin=0,turn_memory=0]", env)  # an ablation

Trained policies (``ppo:PATH``, ``residual:PATH``) are not controllers of this package: they
load through :func:`apf_marl.policies.make`, which takes every spec the harness can fly.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from apf_marl.controllers.base import Controller
from apf_marl.controllers.dynamic_apf import DynamicApf
from apf_marl.controllers.escape_apf import AApf, BApf
from apf_marl.controllers.im_apf import ImApf
from apf_marl.controllers.negotiated_apf import NegotiatedApf
from apf_marl.controllers.params import ControllerError, load_params
from apf_marl.controllers.t_apf import TraditionalApf
from apf_marl.controllers.v_formation import VFormation

__all__ = ["BASELINES", "FORMATION_ONLY", "Controller", "ControllerError", "display_name", "make", "make_vector",
           "names", "parse_spec", "split_list", "split_options", "validate"]

RE_IMPLEMENTED = ("a_apf", "b_apf")
"""Comparators re-implemented to docs/controllers/escape_apf.md (seed 000 does not describe them): starred in tables."""

_REGISTRY: dict[str, type[Controller]] = {
    "t_apf": TraditionalApf,
    "negotiated_apf": NegotiatedApf,
    "a_apf": AApf,
    "b_apf": BApf,
    "im_apf": ImApf,
    "dynamic_apf": DynamicApf,
    "v_formation": VFormation,
}

FORMATION_ONLY = ("v_formation",)
"""Controllers that fly a scenario's ``formation`` and refuse scenarios without one."""

BASELINES: tuple[str, ...] = tuple(n for n in _REGISTRY if n not in FORMATION_ONLY)
"""The scripted baselines that fly any scenario, in table order (the demo and baselines/README.md
show them in it); ``v_formation`` needs a formation scenario (``FORMATION_ONLY``)."""


def names() -> list[str]:
    """Registered controller names."""
    return sorted(_REGISTRY)


def split_options(spec: str) -> tuple[str, str]:
    """A spec and its trailing ``[...]`` options: ``"residual:runs/r/model.zip[channels=speed+turn]"``
    → ``("residual:runs/r/model.zip", "[channels=speed+turn]")``; ``(spec, "")`` without them."""
    if spec.endswith("]") and "[" in spec:
        head, _, rest = spec.rpartition("[")
        return head, "[" + rest
    return spec, ""


def display_name(name: str) -> str:
    """Short table label: ``a_apf*`` for our re-implementations, ``residual:RUN`` for
    ``residual:runs/RUN/model.zip`` (its ``[...]`` options kept)."""
    kind, sep, path = name.partition(":")
    if sep:
        path, options = split_options(path)
        model = Path(path)
        run = model.parent.parent.name if model.parent.name == "checkpoints" else model.parent.name
        return f"{kind}:{run or model.stem}{options}"
    base, bracket, rest = name.partition("[")
    return f"{base}*{bracket}{rest}" if base in RE_IMPLEMENTED else name


def parse_spec(name: str) -> tuple[str, dict[str, float]]:
    """``"negotiated_apf[safety_margin=0,tau=15]"`` → ``("negotiated_apf", {"safety_margin": 0.0, "tau": 15.0})``:
    a registered controller with parameter overrides (an ablation or sensitivity variant)."""
    base, bracket, rest = name.partition("[")
    if not bracket:
        return name, {}
    if not rest.endswith("]"):
        raise ControllerError(f"controller {name!r}: expected NAME[key=value,...] with a closing ']'")
    params: dict[str, float] = {}
    for item in filter(None, (x.strip() for x in rest[:-1].split(","))):
        key, eq, value = item.partition("=")
        try:
            if not eq:
                raise ValueError
            params[key.strip()] = float(value)
        except ValueError:
            raise ControllerError(f"controller {name!r}: {item!r} is not key=number") from None
    return base, params


def split_list(text: str) -> list[str]:
    """A comma-separated list of controller specs; commas inside ``[...]`` belong to the spec."""
    out, depth, current = [], 0, ""
    for ch in text:
        depth += (ch == "[") - (ch == "]")
        if ch == "," and depth == 0:
            out.append(current.strip())
            current = ""
        else:
            current += ch
    out.append(current.strip())
    return [c for c in out if c]


def _allowed() -> str:
    return ", ".join(names())


def validate(name: str) -> None:
    """Raise :class:`ControllerError` unless ``name`` is a registered controller, optionally with
    parameter overrides (``negotiated_apf[safety_margin=0]``) that its Params accept."""
    if ":" in name:
        raise ControllerError(f"controller {name!r} is a trained policy: load it with apf_marl.policies.make")
    base, params = parse_spec(name)
    if base not in _REGISTRY:
        raise ControllerError(f"unknown controller {name!r}; allowed: {_allowed()}")
    if params:
        cls = _REGISTRY[base]
        load_params(cls.Params, cls.name, params)  # unknown or out-of-range parameters raise here


def make(name: str, env: Any = None, **params: Any) -> Controller:
    """Controller ``name`` (a registered name, optionally ``NAME[key=value,...]``) for ``env`` (or
    ``scenario=`` and ``layout=``), parameters from ``configs/apf_seed000.yaml`` overridden by the
    spec's and then by ``params``."""
    validate(name)
    base, overrides = parse_spec(name)
    return _REGISTRY[base](env, **{**overrides, **params})


def make_vector(name: str, vec: Any, **params: Any) -> Any:
    """Controller ``name`` over a vector env (:func:`apf_marl.vector_env`): ``act(obs (B, N, D),
    alive (B, N))`` gives every env's actions in one call, bit for bit those of one controller per
    env (:class:`apf_marl.controllers.vector.VectorController`)."""
    from apf_marl.controllers.vector import VectorController

    validate(name)
    return VectorController(lambda env: make(name, env, **params), vec, name)
