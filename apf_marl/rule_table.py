"""The table a development-field rule is judged by: a recipe's seeds beside its ablation's.

    python -m apf_marl.rule_table baselines/rl/ppo_a_dev --candidate ppo_a --ablation ppo_b

A recipe is the method of its run folders (``ppo_a`` of ``…/ppo_a_seed3/model.zip``), with any
flight options of its specs (``ppo_a[deterministic=false]``); several evaluation folders may hold
its rows and its ablation's. The table gives each recipe's safe successes with a Wilson 95 % CI,
those of each seed, the fields each seed passes safely and its ablation's seed of the same
training seed does not (gained) and the reverse (lost), and the failures safe success forbids.
It is how baselines/rl/INTRO.md's development tables are made. The two recipes must have flown
the same fields; a rule compares their totals (the candidate passes if it has more).
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path
from typing import Any

from apf_marl.controllers import split_options
from apf_marl.evaluation import read_episodes
from apf_marl.rl_report import run_of
from apf_marl.rl_report import seed_of as training_seed_of
from apf_marl.statistics import mcnemar, wilson_interval

FAILURES = (("inside L_safe", None), ("obstacle collisions", "collision_obstacle"),
            ("bounds exits", "out_of_bounds"), ("stalls near the goal", "stall_near_goal"))
"""The failure columns: a success that came closer than L_safe, then three failure modes."""


def recipe_of(controller: str) -> str:
    """``ppo_a[deterministic=false]`` of ``ppo:…/ppo_a_seed3/model.zip[deterministic=false]``: the
    run folder's method (:func:`apf_marl.rl_report.run_of`) and the spec's flight options."""
    return run_of(controller).name.rsplit("_seed", 1)[0] + split_options(controller)[1]


def seed_of(controller: str) -> int:
    """``3`` of ``ppo:…/ppo_a_seed3/model.zip`` (:func:`apf_marl.rl_report.seed_of`)."""
    return int(training_seed_of(controller))


def _seeds(rows: list[dict[str, Any]], recipe: str) -> dict[int, str]:
    """Each training seed of ``recipe`` in ``rows`` and its controller spec."""
    found = {seed_of(r["controller"]): r["controller"] for r in rows
             if ":" in r["controller"] and recipe_of(r["controller"]) == recipe}
    if not found:
        known = sorted({recipe_of(r["controller"]) for r in rows if ":" in r["controller"]})
        raise ValueError(f"recipe {recipe!r}: no rows; the rows hold {', '.join(known) or 'no learned policy'}")
    return dict(sorted(found.items()))


def _fields(rows: list[dict[str, Any]], controller: str) -> set[tuple[str, int, int]]:
    """The fields ``controller`` flew: (scenario, run seed, episode), as the pairing keys them."""
    return {(r["scenario"], int(r["seed"]), int(r["episode"])) for r in rows if r["controller"] == controller}


def rule_table(rows: list[dict[str, Any]], candidate: str, ablation: str) -> str:
    """The markdown table of ``candidate`` and ``ablation`` over the same fields of ``rows``."""
    seeds = {name: _seeds(rows, name) for name in (candidate, ablation)}
    fields = {c: _fields(rows, c) for name in seeds for c in seeds[name].values()}
    if len({frozenset(f) for f in fields.values()}) != 1:
        raise ValueError("the two recipes' seeds did not all fly the same fields; a rule compares them field by field")
    n_fields = len(next(iter(fields.values())))
    head = ["recipe", f"safe successes of {n_fields * len(seeds[candidate])} (95 % CI, Wilson)",
            f"per seed {', '.join(map(str, seeds[candidate]))}", "gained / lost against the ablation, per seed",
            *[label for label, _ in FAILURES]]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name in (candidate, ablation):
        mine = [r for r in rows if r["controller"] in seeds[name].values()]
        per_seed = [sum(bool(r["safe_success"]) for r in mine if r["controller"] == c) for c in seeds[name].values()]
        total, n = sum(per_seed), len(mine)
        low, high = wilson_interval(total, n)
        pairs = ""
        if name == candidate:
            cells = []
            for seed, c in seeds[name].items():
                other = seeds[ablation].get(seed)
                m = mcnemar(rows, other, c, key="safe_success") if other is not None else None
                cells.append(f"+{m.only_b}/−{m.only_a}" if m is not None else "(no ablation seed)")
            pairs = ", ".join(cells)
        modes = Counter(r["failure_mode"] for r in mine)
        failures = [str(sum(bool(r["success"]) and not bool(r["safe_success"]) for r in mine)) if mode is None
                    else str(modes[mode]) for _, mode in FAILURES]
        label = name if name == candidate else f"(ablation: {name})"
        lines.append(f"| {label} | {total} ({100 * total / n:.1f} % [{100 * low:.1f}, {100 * high:.1f}]) | "
                     f"{', '.join(map(str, per_seed))} | {pairs} | " + " | ".join(failures) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="evaluation folders (each with an episodes.csv)")
    parser.add_argument("--candidate", required=True, help="the recipe the rule judges, e.g. ppo_a")
    parser.add_argument("--ablation", required=True, help="the recipe it must beat, e.g. ppo_b")
    args = parser.parse_args(argv)
    rows = []
    for folder in args.folders:
        path = Path(folder) / "episodes.csv"
        if not path.is_file():
            parser.error(f"{folder}: no episodes.csv")
        rows += read_episodes(path)
    try:
        print(rule_table(rows, args.candidate, args.ablation))
    except ValueError as e:
        parser.error(str(e))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
