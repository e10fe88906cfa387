"""The one error type for bad scenarios and overrides, and pydantic error formatting."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ValidationError

__all__ = ["ScenarioError", "format_validation_error"]


class ScenarioError(ValueError):
    """A scenario file, dict or override is invalid.  The message names the field."""


def _loc_to_path(loc: tuple[Any, ...]) -> str:
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif item in ("cylinder", "box", "u_shape") and parts and parts[-1].endswith("]"):
            continue  # discriminated-union tag pydantic inserts into the location
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "<scenario>"


def _allowed_keys(model: type[BaseModel], loc: tuple[Any, ...]) -> list[str] | None:
    """Field names of the model that owns ``loc[:-1]`` (to list them for an unknown key)."""
    current: Any = model
    for item in loc[:-1]:
        if isinstance(item, int):
            continue
        if item in ("cylinder", "box", "u_shape"):
            from apf_marl.scenarios import spec

            current = {"cylinder": spec.CylinderSpec, "box": spec.BoxSpec, "u_shape": spec.UShapeSpec}[
                item
            ]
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
        elif e["type"] == "union_tag_invalid":
            msg = "unknown obstacle type; allowed: 'cylinder', 'box', 'u_shape'"
        got = e.get("input")
        shown = "" if e["type"] in ("missing",) or isinstance(got, dict) else f" (got {got!r})"
        lines.append(f"{path}: {msg}{shown}")
    head = f"invalid scenario {source}: " if len(lines) == 1 else f"invalid scenario {source}:\n  "
    return head + "\n  ".join(lines)
