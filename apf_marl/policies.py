"""Every policy the harness can fly, by spec: the one factory of the evaluation, the CLI and the warm-up.

    >>> from apf_marl import policies
    >>> policies.make("negotiated_apf[safety_margin=0]", env)   # a scripted controller (apf_marl.controllers)
    >>> policies.make("ppo:runs/ppo_open/model.zip", env)        # a trained policy (apf_marl.training.policy)
    >>> policies.make("residual:runs/res/model.zip", env)        # its base controller plus the learned residual
    >>> policies.make("residual:runs/res/model.zip[channels=speed+turn]", env)  # the residual on v, ω only
    >>> policies.make("residual:runs/a/model.zip[ensemble=runs/b/model.zip+runs/c/model.zip]", env)  # mean of 3 seeds
    >>> policies.make("ppo:runs/ppo_open/model.zip[deterministic=false]", env)  # actions sampled from the policy

A spec is a registered controller name, optionally with parameter overrides in brackets, or
``KIND:PATH`` with KIND in :data:`LEARNED_KINDS` and PATH a ``model.zip`` from ``apf-marl train``;
a residual may end in ``[channels=NAME+NAME]``, a subset of the slots it trained on, and either kind
in ``[ensemble=PATH+PATH]``, more runs of the same recipe whose mean action it flies, and either kind in
``[deterministic=false]``, actions sampled from the policy's Gaussian, seeded by the episode (options joined by ',').
The layering runs one way: controllers know nothing of training, training flies controllers,
and this module sits above both.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from apf_marl import controllers
from apf_marl.controllers import Controller, ControllerError
from apf_marl.training.policy import LEARNED_KINDS, LearnedPolicy
from apf_marl.training.residual import RESIDUAL_CHANNELS, channel_mask

__all__ = ["LEARNED_KINDS", "LEARNED_OPTIONS", "is_learned", "make", "parse_learned", "validate"]

LEARNED_OPTIONS = ("channels", "ensemble", "deterministic")
"""The ``[key=...]`` options of a ``KIND:PATH`` spec."""


def is_learned(spec: str) -> bool:
    """``True`` for a ``KIND:PATH`` spec (a trained policy)."""
    return ":" in spec


def _allowed() -> str:
    kinds = " / ".join(f"{k}:PATH" for k in LEARNED_KINDS)
    return f"{', '.join(controllers.names())}, or {kinds} to a model.zip from `apf-marl train`"


def parse_learned(spec: str) -> tuple[str, str, dict[str, Any]]:
    """``"residual:runs/r/model.zip[channels=speed+turn]"`` → ``("residual", "runs/r/model.zip",
    {"channels": ("speed", "turn")})``: a trained policy's kind, model path and flight options
    (``channels``; ``ensemble``: the other members' model paths; ``deterministic``: a bool)."""
    kind, _, rest = spec.partition(":")
    path, options = controllers.split_options(rest)
    params: dict[str, Any] = {}
    for item in filter(None, (x.strip() for x in options[1:-1].split(","))):
        key, eq, value = (x.strip() for x in item.partition("="))
        if key not in LEARNED_OPTIONS or not eq:
            raise ControllerError(f"controller {spec!r}: {item!r}: a trained policy takes the options "
                                  f"channels=NAME+NAME with names of {', '.join(RESIDUAL_CHANNELS)}, "
                                  "ensemble=PATH+PATH of model.zip files, and deterministic=true|false")
        if key == "deterministic":
            if value.lower() not in ("true", "false"):
                raise ControllerError(f"controller {spec!r}: deterministic={value!r}; allowed: true (fly the "
                                      "policy's mean action, the default) or false (sample from the policy)")
            params["deterministic"] = value.lower() == "true"
            continue
        names = tuple(filter(None, (v.strip() for v in value.split("+"))))
        if key == "ensemble":
            if not names:
                raise ControllerError(f"controller {spec!r}: ensemble= needs model.zip paths joined by '+'")
            params["ensemble"] = names
            continue
        try:
            channel_mask(names)
        except ValueError as e:
            raise ControllerError(f"controller {spec!r}: {e}, joined by '+'") from None
        params["channels"] = names
    if "channels" in params and kind != "residual":
        raise ControllerError(f"controller {spec!r}: channels= applies to residual:PATH only")
    return kind, path, params


def validate(spec: str) -> None:
    """Raise :class:`ControllerError` (a ValueError) unless ``spec`` names something to fly:
    a registered controller whose parameters are valid, or a trained policy whose model file exists."""
    kind, sep, _ = spec.partition(":")
    if not sep:
        if controllers.parse_spec(spec)[0] not in controllers.names():
            raise ControllerError(f"unknown controller {spec!r}; allowed: {_allowed()}")
        controllers.validate(spec)
        return
    if kind not in LEARNED_KINDS:
        raise ControllerError(f"unknown controller {spec!r}; allowed: {_allowed()}")
    _, path, options = parse_learned(spec)
    for model in (path, *options.get("ensemble", ())):
        if not Path(model).is_file():
            raise ControllerError(f"controller {spec!r}: no model file {model!r}")


def make(spec: str, env: Any = None, **params: Any) -> Controller:
    """The policy ``spec`` for ``env`` (or ``scenario=`` and ``layout=``); ``params`` override a
    scripted controller's parameters (configs/apf_seed000.yaml)."""
    validate(spec)
    if not is_learned(spec):
        return controllers.make(spec, env, **params)
    kind, path, options = parse_learned(spec)
    return LearnedPolicy(env, path=path, kind=kind, **options, **params)
