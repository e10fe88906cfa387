"""Choosing a training run's checkpoint on development fields (early stopping on held-out data).

PPO's training success can peak well before its last update (``baselines/rl``: the surface-block
policies near 0.6 M agent-steps of 2 M), so the last checkpoint need not be the best policy. The
rule here: fly every saved checkpoint of a run (``checkpoints/model_<steps>_steps.zip`` and the
final ``model.zip`` if the folder still has it) on the same development fields with
``apf-marl eval --split development``, then keep the one with the most safe successes, the later
one on a tie. The test fields never enter: :func:`select_checkpoint` refuses an ``episodes.csv``
with a row from any other master seed than the development one, so a selected policy is scored
on fields nobody chose it on.
"""

from __future__ import annotations

import json
import re
import shutil
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from apf_marl.controllers import split_options
from apf_marl.evaluation import SPLITS, read_episodes
from apf_marl.training.config import INIT_FROM, POLICY_INPUTS
from apf_marl.training.policy import LEARNED_KINDS

__all__ = ["Selection", "candidates", "select_checkpoint", "write_selection"]

_STEPS = re.compile(r"model_(\d+)_steps\.zip$")


@dataclass(frozen=True)
class Selection:
    """The chosen checkpoint of one run and what every candidate scored."""

    run: Path
    chosen: Path
    chosen_steps: int
    safe_successes: dict[int, int]
    """Safe successes per candidate (agent-steps → count) on the same development fields."""
    fields: int
    scenario: str


def candidates(run: Path, checkpoints_only: bool = False) -> dict[int, Path]:
    """Agent-steps → model file: every ``checkpoints/model_<steps>_steps.zip`` and, unless
    ``checkpoints_only``, the final ``model.zip`` where the run still has it (at the ``timesteps``
    of its ``train_config.yaml``)."""
    run = Path(run)
    config = run / "train_config.yaml"
    if not config.is_file():
        raise FileNotFoundError(f"{run}: a training run folder has train_config.yaml and model.zip or "
                                "checkpoints/ (written by `apf-marl train`)")
    found = {int(m.group(1)): p for p in sorted((run / "checkpoints").glob("model_*_steps.zip"))
             if (m := _STEPS.search(p.name))}
    if not checkpoints_only and (run / "model.zip").is_file():
        found[int(yaml.safe_load(config.read_text())["timesteps"])] = run / "model.zip"
    if not found:
        raise FileNotFoundError(f"{run}: no model.zip and no checkpoints/model_<steps>_steps.zip to choose from")
    return dict(sorted(found.items()))


def _rows(tables: list[Path]) -> Iterator[dict[str, Any]]:
    """The typed rows of every table (``evaluation.read_episodes``: a row a kill cut short is dropped)."""
    for table in tables:
        if not table.is_file():
            raise FileNotFoundError(f"{table}: no such file; run `apf-marl eval --split development --out "
                                    f"{table.parent}` on the run's checkpoints first")
        yield from read_episodes(table)


def _spec_path(controller: str) -> Path | None:
    """The model file a row flew as trained (None for a scripted controller, or a trained one
    flown with ``[...]`` options, which is not the candidate itself)."""
    kind, sep, path = controller.partition(":")
    path, options = split_options(path)
    return Path(path).resolve() if sep and kind in LEARNED_KINDS and not options else None


def select_checkpoint(run: Path, development: Path | Sequence[Path], checkpoints_only: bool = False) -> Selection:
    """The candidate of ``run`` with the most safe successes in ``development/episodes.csv``
    (an ``apf-marl eval --split development`` of every candidate; several folders are read as
    one), the later one on a tie; ``checkpoints_only`` leaves the final ``model.zip`` out.

    Raises ValueError if a row is not on the development fields, if a candidate is missing from
    the file, or if the candidates were not flown on the same fields.
    """
    found = candidates(run, checkpoints_only)
    by_path = {p.resolve(): steps for steps, p in found.items()}
    folders = [Path(development)] if isinstance(development, (str, Path)) else [Path(d) for d in development]
    tables = [folder / "episodes.csv" for folder in folders]
    table = ", ".join(map(str, tables))
    fields: dict[int, set[int]] = {steps: set() for steps in found}
    safe: dict[int, int] = dict.fromkeys(found, 0)
    scenarios: set[str] = set()
    for row in _rows(tables):
        if row["seed"] != SPLITS["development"]:
            raise ValueError(f"{table}: episode {row['episode']} of {row['controller']} has master seed "
                             f"{row['seed']}; a checkpoint is chosen on the development fields only "
                             f"(seed {SPLITS['development']}, `apf-marl eval --split development`)")
        path = _spec_path(row["controller"])
        steps = by_path.get(path) if path is not None else None
        if steps is None:
            continue
        fields[steps].add(row["episode"])
        scenarios.add(row["scenario"])
        safe[steps] += bool(row["safe_success"])
    missing = [str(found[s]) for s, eps in fields.items() if not eps]
    if missing:
        raise ValueError(f"{table}: no episodes of {', '.join(missing)}; fly every candidate of {run} "
                         "on the same development fields")
    if len(scenarios) > 1:
        raise ValueError(f"{table}: the candidates of {run} were flown on {len(scenarios)} scenarios "
                         f"({', '.join(sorted(scenarios))}); choose on one")
    first = next(iter(fields.values()))
    if any(eps != first for eps in fields.values()):
        counts = ", ".join(f"{s}: {len(e)}" for s, e in fields.items())
        raise ValueError(f"{table}: the candidates of {run} were flown on different fields ({counts} episodes)")
    best = max(found, key=lambda s: (safe[s], s))
    return Selection(run=Path(run), chosen=found[best], chosen_steps=best, safe_successes=safe, fields=len(first),
                     scenario=scenarios.pop())


def write_selection(selection: Selection, out: Path, command: str = "") -> Path:
    """A run folder ``out`` holding the chosen policy: ``model.zip``, the run's
    ``train_config.yaml`` and ``logs/`` (the whole training curve and budget) and
    ``selection.json`` (every candidate's count and the rule)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(selection.chosen, out / "model.zip")
    shutil.copyfile(selection.run / "train_config.yaml", out / "train_config.yaml")
    if (selection.run / "logs").is_dir():
        shutil.copytree(selection.run / "logs", out / "logs", dirs_exist_ok=True)
    for record_file in (INIT_FROM, POLICY_INPUTS):  # where a later stage started; what the policy reads
        if (selection.run / record_file).is_file():
            shutil.copyfile(selection.run / record_file, out / record_file)
    record = {
        "run": str(selection.run),
        "chosen": str(selection.chosen),
        "chosen_steps": selection.chosen_steps,
        "scenario": selection.scenario,
        "development_fields": selection.fields,
        "safe_successes": {str(k): v for k, v in selection.safe_successes.items()},
        "rule": "most safe successes on the development fields, the later checkpoint on a tie",
        "command": command,
    }
    (out / "selection.json").write_text(json.dumps(record, indent=1) + "\n")
    return out / "model.zip"
