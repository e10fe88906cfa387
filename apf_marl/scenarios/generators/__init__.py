"""Random-field generators: missions and obstacles drawn from the env's seeded generator.

A generator is one module of this package: its spec (a pydantic model whose ``type`` literal
names it) and its function ``(scenario, spec, rng) -> GeneratedField``, listed in the module's
``GENERATORS`` dict.  Every module here is found at import; the scenario's ``generator`` key is
the union of their specs (``apf_marl.scenarios`` builds it).  A generator is frozen once
published: a changed algorithm or changed defaults get a new ``type`` name
(``monte_carlo_5km_v2``, ...) so that benchmark numbers stay comparable.
"""

from __future__ import annotations

import importlib
import pkgutil
import typing
from typing import Any, Callable

import numpy as np

from apf_marl.scenarios.generators._common import GeneratedField

__all__ = ["GENERATORS", "GENERATOR_SPECS", "GeneratedField", "generate_field", "type_name"]


def type_name(spec_class: type) -> str:
    """The ``type`` literal of a generator spec class."""
    return typing.get_args(spec_class.model_fields["type"].annotation)[0]


def _discover() -> dict[type, Callable[..., GeneratedField]]:
    found: dict[type, Callable[..., GeneratedField]] = {}
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{info.name}")
        found.update(getattr(module, "GENERATORS", {}))
    return found


_BY_SPEC = _discover()
GENERATOR_SPECS: tuple[type, ...] = tuple(_BY_SPEC)
"""Every generator's spec class (the members of the scenario's ``generator`` union)."""
GENERATORS: dict[str, Callable[..., GeneratedField]] = {type_name(c): f for c, f in _BY_SPEC.items()}
"""Generator type name → its function."""


def generate_field(scenario: Any, rng: np.random.Generator) -> GeneratedField:
    """Draw the agents, obstacles and category of one field of a generated scenario."""
    assert scenario.generator is not None
    return GENERATORS[scenario.generator.type](scenario, scenario.generator, rng)
