"""The one error type for bad scenarios and overrides, and pydantic error formatting."""

from __future__ import annotations

import typing
from typing import Any

from pydantic import BaseModel, ValidationError

__all__ = ["ScenarioError", "format_validation_error"]


class ScenarioError(ValueError):
    """A scenario file, dict or override is invalid.  The message names the field."""


_UNIONS: dict[str, dict[str, type[BaseModel]]] = {}


def _tagged() -> dict[str, dict[str, type[BaseModel]]]:
    """The discriminated unions of the scenario model: field name → tag → model (pydantic puts the
    tag in ``loc``), read off the model (:func:`read_unions`)."""
    return _UNIONS


def read_unions(model: type[BaseModel]) -> None:
    """Record the fields of ``model`` whose annotation holds several models told apart by a
    ``type`` literal (the obstacles and the generators), for the error messages."""
    for name, field in model.model_fields.items():
        members = [m for m in _models_in(field.annotation) if "type" in m.model_fields]
        tags = {typing.get_args(m.model_fields["type"].annotation)[0]: m for m in members}
        if len(tags) > 1:
            _UNIONS[name] = tags


def _is_tag(loc: tuple[Any, ...], k: int) -> bool:
    """Whether ``loc[k]`` is a union tag pydantic inserted (after ``obstacles[i]`` or ``generator``)."""
    owner = loc[k - 2] if k >= 2 and isinstance(loc[k - 1], int) else (loc[k - 1] if k >= 1 else None)
    return isinstance(owner, str) and loc[k] in _tagged().get(owner, {})


def _loc_to_path(loc: tuple[Any, ...]) -> str:
    parts: list[str] = []
    for k, item in enumerate(loc):
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif _is_tag(loc, k):
            continue  # discriminated-union tag pydantic inserts into the location
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "<scenario>"


def _allowed_keys(model: type[BaseModel], loc: tuple[Any, ...]) -> list[str] | None:
    """Field names of the model that owns ``loc[:-1]`` (to list them for an unknown key)."""
    current: Any = model
    for k, item in enumerate(loc[:-1]):
        if isinstance(item, int):
            continue
        if _is_tag(loc, k):
            owner = loc[k - 2] if isinstance(loc[k - 1], int) else loc[k - 1]
            current = _tagged()[owner][item]
            continue
        if not (isinstance(current, type) and issubclass(current, BaseModel)):
            return None
        field = current.model_fields.get(item)
        if field is None:
            return None
        current = _model_in(field.annotation)
        if current is None:
            return None
    if isinstance(current, type) and issubclass(current, BaseModel):
        return list(current.model_fields)
    return None


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for arg in getattr(annotation, "__args__", ()) or () for m in _models_in(arg)]


def _model_in(annotation: Any) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()) or ():
        found = _model_in(arg)
        if found is not None:
            return found
    return None


def format_validation_error(err: ValidationError, model: type[BaseModel], source: str) -> str:
    """One line per problem: ``<source>: <field path>: <message> (got <value>)``."""
    lines = []
    for e in err.errors():
        path = _loc_to_path(e["loc"])
        msg = e["msg"].removeprefix("Value error, ")
        if e["type"] == "extra_forbidden":
            allowed = _allowed_keys(model, e["loc"])
            msg = "unknown key" + (f"; allowed keys: {', '.join(allowed)}" if allowed else "")
        elif e["type"] == "missing":
            msg = "required key is missing"
        elif e["type"] in ("union_tag_invalid", "union_tag_not_found"):
            union = next((str(x) for x in reversed(e["loc"]) if str(x) in _tagged()), "obstacles")
            kind = "generator" if union == "generator" else "obstacle"
            msg = f"unknown {kind} type; allowed: " + ", ".join(repr(t) for t in _tagged()[union])
        got = e.get("input")
        shown = "" if e["type"] in ("missing",) or isinstance(got, dict) else f" (got {got!r})"
        lines.append(f"{path}: {msg}{shown}")
    head = f"invalid scenario {source}: " if len(lines) == 1 else f"invalid scenario {source}:\n  "
    return head + "\n  ".join(lines)
