"""``baselines/seed003/`` and ``baselines/seed002/``: the papers' scenario tables, rebuilt.

    python -m apf_marl.paper_tables seed003 baselines/seed003
    python -m apf_marl.paper_tables seed002 baselines/seed002
    python -m apf_marl.paper_tables seed001 baselines/seed001
    python -m apf_marl.paper_tables seed004 baselines/seed004

Each runs one episode (reset seed 0; the scenarios are fixed) of every controller on every
scenario of the paper in one pool of workers, writes ``episodes.csv``, a top view of the flights
(``paths.png``) and ``README.md``: the tables, the paper's numbers beside ours and, claim by
claim, whether they reproduce.  Every number in the README is computed from ``episodes.csv``.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path
from typing import Any

from apf_marl import evaluation
from apf_marl.controllers import display_name

__all__ = ["SEED001", "SEED002", "SEED003", "SEED004", "main", "seed001_tables", "seed004_tables"]

T_APF_PAPER = "t_apf[heading_time_constant=0,speed_time_constant=0]"
"""T-APF with the dead-beat command law, the form the papers fly."""

SEED003_GROUPS = {
    "local_min": ("§4.1 local minima", {"path": 0.97, "energy": -33.64, "iterations": -44.01, "angle": -63.32}),
    "unreachable": ("§4.2 unreachable goal", {"path": 0.7988, "energy": -34.78, "iterations": -43.52,
                                              "angle": -49.17}),
    "complex": ("§4.3 complex environments", {"path": -3.39, "energy": -36.45, "iterations": -62.82,
                                              "angle": -68.02}),
}
"""Seed 003's IM-APF − B-APF differences per scenario group, %, as its text states them (its
tables were lost in conversion); ``angle``: the reduction of the largest angle change."""

SEED003_MAX_ANGLE = {"local_min": (36.30, 96.34), "unreachable": (44.89, 88.32), "complex": (34.0, 106.32)}
"""Seed 003's largest angle change in each group, degrees: (IM-APF, B-APF)."""

SEED003 = {
    "scenarios": [f"seed003_{g}_{k}" for g in SEED003_GROUPS for k in (1, 2, 3)],
    "controllers": [T_APF_PAPER, "t_apf", "b_apf", "im_apf", "negotiated_apf"],
    "ablations": ["im_apf[tangent_sub_target=0]", "im_apf[clear_way_check=0]",
                  "im_apf[heading_time_constant=0,speed_time_constant=0]"],
    "plotted": [T_APF_PAPER, "b_apf", "im_apf"],
}
SEED003_T_APF_FAILS = {"seed003_local_min_1", "seed003_local_min_2", "seed003_local_min_3",
                       "seed003_unreachable_1", "seed003_unreachable_2", "seed003_unreachable_3",
                       "seed003_complex_2"}
"""Where seed 003 says T-APF does not reach the goal (§4.1, §4.2; complex 2 "unable to move at position A")."""

SEED002_RMSE = {"seed002_obstacles_0": 0.05921, "seed002_obstacles_1": 0.06330, "seed002_obstacles_2": 0.05874,
                "seed002_obstacles_3": 0.06349, "seed002_extreme_goal_0": 0.06351, "seed002_extreme_goal_3": 0.06338,
                "seed002_wind_0": 0.08666, "seed002_wind_3": 0.08670}
"""Seed 002's Tables 1–3: RMSE in its map units."""
SEED002_UNIT = 1000.0
"""m per seed 002 map unit in our scenarios (docs/scenarios.md)."""

SEED002 = {
    "scenarios": list(SEED002_RMSE),
    "controllers": [T_APF_PAPER, "t_apf", "negotiated_apf", "a_apf", "b_apf", "im_apf"],
    "ablations": [],
    "plotted": [T_APF_PAPER, "t_apf", "im_apf"],
}


def _run(config: dict[str, Any], workers: int) -> list[dict[str, Any]]:
    from tqdm import tqdm

    names = config["controllers"] + config["ablations"]
    jobs = [evaluation.Job(c, s, 0, 0) for s in config["scenarios"] for c in names]
    with tqdm(total=len(jobs), unit="episode", desc="episodes", file=sys.stderr) as bar:
        def progress(done: int, total: int) -> None:
            bar.n = done
            bar.refresh()

        return evaluation.run_jobs(jobs, workers=workers, progress=progress)


def _cell(r: dict[str, Any], value: Any, fmt: str) -> str:
    """A success's value, a dash for a failure (its path, energy and time mean nothing)."""
    return fmt.format(value) if r["success"] else "–"


def _outcome(r: dict[str, Any]) -> str:
    if r["success"]:
        return "**safe**" if r["safe_success"] else "success (inside L_safe)"
    return r["failure_mode"].replace("_", " ")


def _rates_and_failures(m: dict[str, Any]) -> tuple[str, str]:
    """A summary's "safe success % [CI] | success %" cells and its failure modes, as the scene
    tables show them."""
    rates = (f"{m['safe_success_rate'] * 100:.0f} % [{m['safe_success_ci_low'] * 100:.0f}, "
             f"{m['safe_success_ci_high'] * 100:.0f}] | {m['success_rate'] * 100:.0f} %")
    modes = ", ".join(f"{k.removeprefix('failures_').replace('_', ' ')} {v}" for k, v in m.items()
                      if k.startswith("failures_") and k != "failures_none" and v)
    return rates, modes or "–"


def _pct(a: float, b: float) -> float:
    return 100.0 * (a / b - 1.0)


def _row(rows: list[dict[str, Any]], controller: str, scenario: str) -> dict[str, Any]:
    return next(r for r in rows if r["controller"] == controller and r["scenario"] == scenario)


def seed003_readme(rows: list[dict[str, Any]], command: str, wall: float) -> str:
    out = ["# Seed 003: IM-APF, T-APF and B-APF on the paper's nine scenarios", "",
           f"```bash\n{command}  # {wall / 60:.1f} min on 2 workers\n```", "",
           "One episode per controller and scenario (the scenarios are fixed: docs/scenarios.md; their layouts are "
           "ours, rebuilt from the paper's descriptions). `t_apf[heading…=0,speed…=0]` is T-APF with the dead-beat "
           "command law the paper flies; `t_apf` has the project's heading and speed loops, like every other row. "
           "Energy is seed 003's (`energy_seed003`: horizontal speed and acceleration, docs/metrics.md); "
           "iterations N are steps of 0.1 s to the goal (a longer step, here a higher speed, means fewer); "
           "heading changes count the steps that turn by more than 1°. b_apf is our re-implementation "
           "(docs/controllers/escape_apf.md).", "",
           "![paths](paths.png)", ""]
    scenarios = SEED003["scenarios"]
    names = SEED003["controllers"]
    for group, (title, paper) in SEED003_GROUPS.items():
        out += [f"## {title}", "",
                "| scenario | controller | outcome | path [m] | energy (eq. 20) [kJ] | iterations N | "
                "heading change, total [°] | largest per step [°] | heading changes |",
                "|---|---|---|---|---|---|---|---|---|"]
        for scen in (s for s in scenarios if s.startswith(f"seed003_{group}_")):
            for name in names:
                r = _row(rows, name, scen)
                out.append(f"| {scen.removeprefix('seed003_')} | {display_name(name)} | {_outcome(r)} | "
                           f"{_cell(r, r['path_length'], '{:.0f}')} | "
                           f"{_cell(r, r['energy_seed003'] / 1000, '{:.1f}')} | {_cell(r, r['steps'], '{:d}')} | "
                           f"{_cell(r, math.degrees(r['heading_change']), '{:.0f}')} | "
                           f"{math.degrees(r['heading_change_max']):.2f} | {r['heading_changes']} |")
        out.append("")
        both = [s for s in scenarios if s.startswith(f"seed003_{group}_")
                and _row(rows, "im_apf", s)["success"] and _row(rows, "b_apf", s)["success"]]
        if both:
            def diff(key: str) -> float:
                a = sum(_row(rows, "im_apf", s)[key] for s in both)
                b = sum(_row(rows, "b_apf", s)[key] for s in both)
                return _pct(a, b)

            ours = {"path": diff("path_length"), "energy": diff("energy_seed003"), "iterations": diff("steps"),
                    "heading": diff("heading_change")}
            def verdict_of(k: str) -> str:
                if (ours[k] < 0) != (paper[k] < 0):
                    return "**does not reproduce**"
                close = abs(ours[k] - paper[k]) <= max(5.0, 0.25 * abs(paper[k]))
                return "reproduces" if close else "the direction reproduces, **the size does not**"

            verdict = {k: verdict_of(k) for k in ("path", "energy", "iterations")}
            out += [f"IM-APF against B-APF on the {len(both)} of 3 scenarios both solve (sums over them), and the "
                    "paper's figures:", "",
                    "| | ours | seed 003 | |", "|---|---|---|---|",
                    f"| path length | {ours['path']:+.1f} % | {paper['path']:+.2f} % | {verdict['path']} |",
                    f"| energy | {ours['energy']:+.1f} % | {paper['energy']:+.2f} % | {verdict['energy']} |",
                    f"| iterations | {ours['iterations']:+.1f} % | {paper['iterations']:+.2f} % | "
                    f"{verdict['iterations']} |",
                    f"| heading change, total (ours) / largest angle change (paper) | {ours['heading']:+.1f} % | "
                    f"{paper['angle']:+.2f} % | see below |", ""]
        else:
            out += ["IM-APF and B-APF solve no scenario of this group together: no paired comparison.", ""]
        im_max, b_max = SEED003_MAX_ANGLE[group]
        out += [f"The paper's largest angle changes here: IM-APF {im_max}°, B-APF {b_max}°, one planner iteration to "
                "the next. Ours are per 0.1 s step and bounded by the turn rate (0.5 rad/s · 0.1 s = 2.9°), so they "
                "are not comparable; the total heading change is.", ""]
    fails = []
    for scen in scenarios:
        r = _row(rows, T_APF_PAPER, scen)
        says = scen in SEED003_T_APF_FAILS
        fails.append(f"| {scen.removeprefix('seed003_')} | {'fails' if says else 'reaches, with abrupt turns'} | "
                     f"{_outcome(r)} | {'reproduces' if (not r['success']) == says else '**does not reproduce**'} |")
    out += ["## T-APF where the paper says it fails", "",
            "| scenario | seed 003 | T-APF, dead-beat command law | |", "|---|---|---|---|", *fails, ""]
    reached = [s for s in scenarios if _row(rows, "im_apf", s)["safe_success"]]
    b_reached = [s for s in scenarios if _row(rows, "b_apf", s)["success"]]
    out += ["## IM-APF and B-APF reach every goal (seed 003)", "",
            f"- IM-APF: safe success on {len(reached)} of 9"
            + ("" if len(reached) == 9 else f"; not on {', '.join(sorted(set(scenarios) - set(reached)))}") + ".",
            f"- B-APF (ours): reaches {len(b_reached)} of 9"
            + ("" if len(b_reached) == 9 else f"; not {', '.join(sorted(set(scenarios) - set(b_reached)))} — "
               "**does not reproduce** for our re-implementation: its goal-weighted repulsion (Ge & Cui, n = 1) "
               "balances the attraction tens of metres from a goal 40 m from an obstacle, and its hexagon escape "
               "leads back into that balance") + ".", ""]
    out += ["## Ablations of IM-APF's additions (docs/controllers/im_apf.md)", "",
            "| variant | safe success | success | mean path [m], successes | mean energy [kJ], successes |",
            "|---|---|---|---|---|"]
    for name in ["im_apf"] + SEED003["ablations"]:
        mine = [_row(rows, name, s) for s in scenarios]
        good = [r for r in mine if r["success"]]

        def mean(key: str, good: list[dict[str, Any]] = good) -> float:
            return sum(r[key] for r in good) / len(good) if good else float("nan")

        out.append(f"| {display_name(name)} | {sum(r['safe_success'] for r in mine)}/9 | {len(good)}/9 | "
                   f"{mean('path_length'):.0f} | {mean('energy_seed003') / 1000:.1f} |")
    out.append("")
    return "\n".join(out)


def seed002_readme(rows: list[dict[str, Any]], command: str, wall: float) -> str:
    unit = SEED002_UNIT
    out = ["# Seed 002: the classic APF with obstacles, an extreme goal and wind — RMSE", "",
           f"```bash\n{command}  # {wall / 60:.1f} min on 2 workers\n```", "",
           f"Seed 002's map is unitless; here 1 unit = {unit / 1000:g} km (docs/scenarios.md), so RMSE in units is "
           f"RMSE in metres / {unit:g}. RMSE follows seed 002 eq. 11, √(Σ((x_i − x_gt)² + (y_i − y_gt)²) / n) over "
           "the recorded positions, with **x_gt the nearest point of the straight start–goal segment** — the "
           "path the UAV flies with no obstacle and no wind. Seed 002 does not say what its x_gt is; its "
           "obstacle-free RMSE of 0.059 cannot be a distance to that line (a calm, obstacle-free flight is "
           "straight), so the paper's absolute values are not comparable with ours, only the directions it "
           "reports. The wind blows from south to north at 5 m/s (the paper gives no speed; ours). One episode "
           "per controller and scenario.", "", "![paths](paths.png)", "",
           "| scenario | controller | outcome | RMSE [m] | RMSE [units] | seed 002 RMSE | path [m] |",
           "|---|---|---|---|---|---|---|"]
    names = SEED002["controllers"]
    for scen in SEED002["scenarios"]:
        for name in names:
            r = _row(rows, name, scen)
            out.append(f"| {scen.removeprefix('seed002_')} | {display_name(name)} | {_outcome(r)} | "
                       f"{r['rmse']:.1f} | {r['rmse'] / unit:.4f} | {SEED002_RMSE[scen]} | {r['path_length']:.0f} |")
    out += ["", "## The paper's directions", ""]
    for name in names:
        def get(scen: str, name: str = name) -> dict[str, Any]:
            return _row(rows, name, scen)

        obst = [get(f"seed002_obstacles_{k}") for k in range(4)]
        rm = [r["rmse"] for r in obst]
        rises = all(b >= a for a, b in zip(rm, rm[1:]))
        line = (f"- **{display_name(name)}**: RMSE with 0–3 obstacles "
                + ", ".join(f"{v / unit:.4f}" for v in rm)
                + (" — rises with every obstacle" if rises else
                   (" — higher with 3 than with none" if rm[3] > rm[0] else " — not higher with 3 than with none")))
        calm, windy = get("seed002_obstacles_3"), get("seed002_wind_3")
        calm0, windy0 = get("seed002_obstacles_0"), get("seed002_wind_0")
        parts = []
        for c, w, label in ((calm0, windy0, "no obstacle"), (calm, windy, "3 obstacles")):
            if not w["success"]:
                parts.append(f"{label}: in the wind {_outcome(w)}")
            elif c["rmse"] > 1.0:  # m: a straight flight's RMSE is rounding noise
                parts.append(f"{label}: {_pct(w['rmse'], c['rmse']):+.0f} %")
            else:
                parts.append(f"{label}: {c['rmse'] / unit:.4f} → {w['rmse'] / unit:.4f}")
        out.append(line + "; wind (paper: +36.5 %): " + "; ".join(parts) + ".")
    out += ["", "Seed 002's own ordering is not monotonic either (0.05921, 0.06330, 0.05874, 0.06349); with the "
            "straight line as reference the obstacle-free RMSE is 0 and every obstacle that bends the path adds to "
            "it. In the wind the UAV flies crabbed and is carried downwind where its commanded speed is low: "
            "near the goal the classic APF's attraction, and with it the commanded airspeed, falls with the "
            "distance, so T-APF, whose paper reaches the goal in the wind, hovers short of it once its commanded "
            "airspeed no longer beats 5 m/s (stall near goal above) — a finding, not tuned away. IM-APF, which "
            "has no repulsion, is carried by the crosswind into a box in `wind_3`: its sub-targets assume the "
            "UAV goes where it heads.", ""]
    return "\n".join(out)


SEED001 = {
    "scenario": "seed001_moving_target",
    "controllers": ["dynamic_apf", "dynamic_apf[floor_never_pushes_down=0]", "negotiated_apf",
                    "negotiated_apf[predict_obstacle_motion=0]", "im_apf", "t_apf", "b_apf"],
    "variants": {"obstacles_3": [3, 3], "obstacles_10": [10, 10]},
    "episodes": 50,
    "formation": {"scenario": "seed001_formation",
                  "controllers": ["dynamic_apf", "dynamic_apf[consensus_formation=0]",
                                  "dynamic_apf[formation_leader_speed=1]", "negotiated_apf"]},
}
"""Seed 001's dynamic scene on 50 test fields, with 3 (the paper's) and 10 moving obstacles."""


def seed001_tables(out: Path, workers: int) -> str:
    """Run :data:`SEED001` (resumable, one folder per variant) and return its README."""
    from apf_marl import report, scenarios

    names = SEED001["controllers"]
    command = "python -m apf_marl.paper_tables seed001 " + str(out)
    text = ["# Seed 001: capturing a moving target among moving obstacles", "",
            f"```bash\n{command}\n```", "",
            f"`{SEED001['scenario']}` (docs/scenarios.md): 4 UAVs from the west edge of a 10 km field chase one target "
            "that moves at 2 m/s on a random waypoint path, among cylinders that random-walk at 1 m/s; a field per "
            f"reset seed, the {SEED001['episodes']} **test** fields (master seed 1000). Success: every UAV captured "
            "the target (came within `goal_radius` of it) with no collision; **safe success** also kept L_safe = "
            "10 m from obstacles and UAVs. Capture time: when the last UAV captured it. `dynamic_apf` is seed 001's "
            "controller as reconstructed here (docs/controllers/dynamic_apf.md; without its formation option, not "
            "built yet); `negotiated_apf[predict_obstacle_motion=0]` is the negotiated APF predicting conflicts as "
            "if the obstacles stood still. Seed 001's claim — the cluster avoids the moving obstacles and reaches "
            "the moving target — is checked by the safe-success column.", ""]
    for variant, count in SEED001["variants"].items():
        scen = scenarios.load(SEED001["scenario"], generator={"type": "seed001_moving_target_v1", "n_obstacles": count})
        rows = evaluation.evaluate(names, scen, SEED001["episodes"], seed=evaluation.SPLITS["test"], workers=workers,
                                   out=out / variant, resume=True)
        summary = {s["controller"]: s for s in evaluation.summarize(rows)}
        text += [f"## {count[0]} moving obstacles", "",
                 "| controller | safe success (95 % CI) | success | capture time, successes [s] | "
                 "min separation [m] | min clearance [m] | failure modes |", "|---|---|---|---|---|---|---|"]
        for name in names:
            m = summary[name]
            rates, modes = _rates_and_failures(m)
            text.append(f"| {display_name(name)} | {rates} | {m['time_to_goal_mean']:.0f} | "
                        f"{m['min_separation_min']:.1f} | {m['min_clearance_min']:.1f} | {modes} |")
        text += ["", "Predicting the obstacles' motion, paired (exact McNemar; differences on the fields both "
                 "solve):", "",
                 report.paired_table(rows, "negotiated_apf[predict_obstacle_motion=0]", ["negotiated_apf"]), ""]
    text += _seed001_formation(out, workers)
    return "\n".join(text)


def _seed001_formation(out: Path, workers: int) -> list[str]:
    """Seed 001 §4's formation: dynamic_apf's consensus option and its ablations."""
    from apf_marl import report, scenarios

    spec = SEED001["formation"]
    names = spec["controllers"]
    rows = evaluation.evaluate(names, scenarios.load(spec["scenario"]), SEED001["episodes"],
                               seed=evaluation.SPLITS["test"], workers=workers, out=out / "formation", resume=True)
    summary = {s["controller"]: s for s in evaluation.summarize(rows)}
    text = ["## In formation", "",
            f"`{spec['scenario']}`: the same chase with the 4 UAVs starting within 600 m of each other; the leader's "
            "goal is the target, each follower's its slot of a V that keeps pointing east (50 m between slots). "
            "`dynamic_apf` flies seed 001's consensus formation (eqs 8–13, reconstructed; "
            "docs/controllers/dynamic_apf.md); `[consensus_formation=0]` is the same controller without it (each UAV "
            "to its own goal, UAVs repelling within ρ1 = 400 m), `[formation_leader_speed=1]` without our cap of "
            "the leader's speed at 0.8 v_max. Formation error: RMS distance of the followers from their slots over "
            "the flight (assembly from the scattered starts included) and when the leader captures the target; "
            "formation time: from when every follower stays within 10 m of its slot.", "",
            "| controller | safe success (95 % CI) | success | capture time [s] | formation error, flight / at "
            "capture [m] | formation time [s] (formed) | min separation [m] | failure modes |",
            "|---|---|---|---|---|---|---|---|"]
    for name in names:
        m = summary[name]
        rates, modes = _rates_and_failures(m)
        times = [float(r["formation_time"]) for r in rows if r["controller"] == name]
        formed = [t for t in times if t == t]
        median_time = f"{statistics.median(formed):.0f}" if formed else "–"
        text.append(f"| {display_name(name)} | {rates} | {m['time_to_goal_mean']:.0f} | "
                    f"{m['formation_error_mean']:.1f} / {m['formation_error_final_mean']:.1f} | "
                    f"{median_time} ({len(formed)}/{len(times)}) | {m['min_separation_min']:.1f} | {modes} |")
    text += ["", "The consensus formation against flying without it, paired:", "",
             report.paired_table(rows, "dynamic_apf[consensus_formation=0]", ["dynamic_apf"]), ""]
    return text


SEED004 = {
    "variants": {"v_formation": "seed004_v_formation", "moving_obstacles": "seed004_moving_obstacles"},
    "controllers": ["v_formation", "v_formation[orbit_rule=0]", "v_formation[pass_behind=0]",
                    "v_formation[slow_final_approach=0]", "v_formation[cruise_speed=32]", "negotiated_apf",
                    "dynamic_apf", "dynamic_apf[consensus_formation=0]"],
    "episodes": 50,
}
"""Seed 004's V formation of three fixed-wing UAVs, past a static and past three moving obstacles."""


def seed004_tables(out: Path, workers: int) -> str:
    """Run :data:`SEED004` (resumable, one folder per scenario) and return its README."""
    from apf_marl import report

    names = SEED004["controllers"]
    command = "python -m apf_marl.paper_tables seed004 " + str(out)
    text = ["# Seed 004: a V formation of fixed-wing UAVs past static and moving obstacles", "",
            f"```bash\n{command}\n```", "",
            "Three fixed-wing UAVs (Aerosonde-like: 18–32 m/s, bank ≤ 35°, so R_min = 47 m at 18 m/s; values "
            "ours) from random starts in a 300 m square form a V (formation distance 50 m, critical distance "
            "10 m = L_safe) and fly 2.5 km east; a field per reset seed, the "
            f"{SEED004['episodes']} **test** fields (master seed 1000; docs/scenarios.md). Formation error: the RMS "
            "distance of the followers from their V slots (over the flight, and when the leader arrives); "
            "formation time: from when every follower stays within 10 m of its slot. Curvature is checked "
            "against 1/R_min at v_min. `v_formation` is seed 004's method as reconstructed here "
            "(docs/controllers/v_formation.md), its rows with `[...=0]` and `[cruise_speed=32]` the ablations of "
            "our additions to it; `dynamic_apf` flies seed 001's consensus formation toward the same V "
            "(docs/controllers/dynamic_apf.md; rotary-wing gains on a fixed wing), `[consensus_formation=0]` "
            "without it; the negotiated APF holds no formation — its rows show what flying to the same goals "
            "without one gives.", "",
            "![the V from above, and every pair's distance over time](formation.png)", ""]
    for variant, scen in SEED004["variants"].items():
        rows = evaluation.evaluate(names, scen, SEED004["episodes"], seed=evaluation.SPLITS["test"], workers=workers,
                                   out=out / variant, resume=True)
        summary = {x["controller"]: x for x in evaluation.summarize(rows)}
        r_min = 18.0**2 / (9.81 * math.tan(math.radians(35.0)))
        text += [f"## `{scen}`", "",
                 "| controller | safe success (95 % CI) | success | formation error, mean [m] | at arrival [m] | "
                 "min separation [m] | max curvature × R_min | failure modes |", "|---|---|---|---|---|---|---|---|"]
        for name in names:
            m = summary[name]
            kappa = max(r["max_curvature"] for r in rows if r["controller"] == name) * r_min
            rates, modes = _rates_and_failures(m)
            text.append(f"| {display_name(name)} | {rates} | {m['formation_error_mean']:.1f} | "
                        f"{m['formation_error_final_mean']:.1f} | {m['min_separation_min']:.1f} | {kappa:.2f} | "
                        f"{modes} |")
        text += ["", "Our additions to v_formation, paired against it (exact McNemar; differences on the fields "
                 "both solve):", "", report.paired_table(rows, "v_formation", [n for n in names if
                                                                               n.startswith("v_formation[")]), ""]
    text += ["Seed 004's claims — the V forms from random starts, no two UAVs come within the critical distance, and "
             "the UAVs turn round static and moving obstacles within their minimum turn radius — are the "
             "`v_formation` rows: safe success (which includes the 10 m separation), the formation error at "
             "arrival, and a curvature × R_min of at most 1.", ""]
    return "\n".join(text)


def formation_plot(out: Path, seed: int) -> Path:
    """Seed 004's figures for one field of each scene: the flights from above, and every pair's
    distance over time beside the critical distance (the viz extra)."""
    import numpy as np

    import apf_marl
    from apf_marl import policies
    from apf_marl.plots import _draw_obstacles_top, _plt
    from apf_marl.rollout import run_episode

    plt = _plt()
    scenes = list(SEED004["variants"].values())
    fig, axes = plt.subplots(2, len(scenes), figsize=(7 * len(scenes), 8), squeeze=False)
    for c, scen in enumerate(scenes):
        env = apf_marl.parallel_env(scen)
        ep = run_episode(env, policies.make("v_formation", env), seed=seed)
        top, dist = axes[0, c], axes[1, c]
        if ep.obstacle_track is not None:
            for k in range(ep.obstacle_track.shape[1]):
                top.plot(*ep.obstacle_track[:, k, :2].T, color="0.6", lw=1, ls=":")
        _draw_obstacles_top(top, env.field_obstacles)
        for i, a in enumerate(ep.agents):
            top.plot(*ep.positions[:, i, :2].T, lw=1.2, label=a + (" (leader)" if i == env.scenario.formation.leader
                                                                 else ""))
        for t in range(0, ep.positions.shape[0], 150):  # the formation every 15 s
            p = ep.positions[t, :, :2]
            if not np.isnan(p).any():
                top.plot(*np.vstack([p[1], p[0], p[2]]).T, color="k", lw=0.6, alpha=0.5)
        top.set_aspect("equal", adjustable="datalim")
        top.set_title(f"{scen}, test field seed {seed}: from above (the V every 15 s)", fontsize=9)
        top.legend(fontsize=7)
        time_axis = np.arange(ep.positions.shape[0]) * ep.dt
        for i in range(len(ep.agents)):
            for j in range(i + 1, len(ep.agents)):
                d = np.linalg.norm(ep.positions[:, i] - ep.positions[:, j], axis=1)
                dist.plot(time_axis, d, lw=1.2, label=f"{ep.agents[i]}–{ep.agents[j]}")
        dist.axhline(env.scenario.uav.safe_distance, color="r", ls="--", lw=1, label="critical distance")
        dist.axhline(env.scenario.formation.spacing, color="0.5", ls=":", lw=1, label="formation distance")
        dist.set_xlabel("t [s]")
        dist.set_ylabel("distance [m]")
        dist.set_ylim(0, 200)
        dist.legend(fontsize=7)
    fig.tight_layout()
    path = out / "formation.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def paths_plot(config: dict[str, Any], out: Path, columns: int = 3) -> Path:
    """Top views of every scenario with the plotted controllers' flights (the viz extra)."""
    import numpy as np

    import apf_marl
    from apf_marl import policies
    from apf_marl.plots import _draw_obstacles_top, _plt
    from apf_marl.rollout import run_episode

    plt = _plt()
    scenarios = config["scenarios"]
    rows_n = math.ceil(len(scenarios) / columns)
    fig, axes = plt.subplots(rows_n, columns, figsize=(5 * columns, 4 * rows_n), squeeze=False)
    colors = plt.cm.tab10(np.arange(len(config["plotted"])) % 10)
    for k, scen in enumerate(scenarios):
        ax = axes[k // columns, k % columns]
        for c, name in enumerate(config["plotted"]):
            env = apf_marl.parallel_env(scen)
            ep = run_episode(env, policies.make(name, env), seed=0)
            if c == 0:
                _draw_obstacles_top(ax, env.field_obstacles)
                ax.plot(*ep.starts[:, :2].T, "ko", ms=4)
                ax.plot(*ep.goals[:, :2].T, "k*", ms=9)
            p = ep.positions[:, 0]
            ax.plot(p[:, 0], p[:, 1], color=colors[c], lw=1.3, label=display_name(name).replace(
                "[heading_time_constant=0,speed_time_constant=0]", " (dead-beat)"))
        ax.set_aspect("equal")
        ax.set_title(scen, fontsize=10)
        if k == 0:
            ax.legend(fontsize=8)
    for k in range(len(scenarios), rows_n * columns):
        axes[k // columns, k % columns].axis("off")
    fig.tight_layout()
    path = out / "paths.png"
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m apf_marl.paper_tables", description=__doc__.split("\n")[0])
    parser.add_argument("paper", choices=["seed001", "seed002", "seed003", "seed004"])
    parser.add_argument("out")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    if args.paper in ("seed001", "seed004"):
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        build = seed001_tables if args.paper == "seed001" else seed004_tables
        (out / "README.md").write_text(build(out, args.workers))
        if args.paper == "seed004":
            formation_plot(out, evaluation.episode_seed(evaluation.SPLITS["test"], 0))
        print(out / "README.md")
        return 0
    config, readme = (SEED003, seed003_readme) if args.paper == "seed003" else (SEED002, seed002_readme)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    rows = _run(config, args.workers)
    wall = time.perf_counter() - t0
    evaluation.write_episodes(out / "episodes.csv", rows)
    paths_plot(config, out)
    command = f"python -m apf_marl.paper_tables {args.paper} {args.out}"
    (out / "README.md").write_text(readme(rows, command, wall))
    print(f"{out / 'README.md'} ({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
