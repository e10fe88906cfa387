"""Write ``baselines/README.md`` from the evaluation folders that ``make baselines`` fills.

    python -m apf_marl.baselines_report baselines

Every number in the README is computed here from the ``episodes.csv`` files, and every table
names the command that produced its rows (the folder's ``run.json``), so the README can be
regenerated at any time and says nothing the CSVs do not.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from apf_marl import evaluation, report, statistics
from apf_marl.controllers import BASELINES, display_name

__all__ = ["main", "write_readme"]

SEED_000 = {  # seed 000 §3.5's Monte Carlo table: mean path [m], run time [s], success [%]
    "t_apf": (6884.4, 1.46, 93.3),
    "a_apf": (6430.0, 1.71, 95.0),
    "b_apf": (6410.5, 2.09, 93.7),
    "negotiated_apf": (6394.1, 1.79, 99.3),
}
NEG, TAP = "negotiated_apf", "t_apf"
APFS = BASELINES


def _load(folder: Path) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    rows = evaluation.read_episodes(folder / "episodes.csv") if (folder / "episodes.csv").exists() else []
    run = json.loads((folder / "run.json").read_text()) if (folder / "run.json").exists() else {}
    return rows, run


def _command(run: dict[str, Any], fallback: str) -> str:
    cmd = run.get("command", fallback) or "(running, or run without run.json: see the Makefile's baselines target)"
    wall = run.get("wall_time_s")
    timing = f"  # {wall / 60:.1f} min on {run.get('workers', 2)} workers" if wall else ""
    return f"```bash\n{cmd}{timing}\n```"


def _order(rows: list[dict[str, Any]], names: tuple[str, ...] = ()) -> list[dict[str, Any]]:
    seen = list(dict.fromkeys(r["controller"] for r in rows))
    first = [n for n in names if n in seen]
    rank = {n: i for i, n in enumerate(first + [n for n in seen if n not in first])}
    return sorted(rows, key=lambda r: (rank[r["controller"]], r["episode"]))


def _both_solve(rows: list[dict[str, Any]], names: list[str]) -> set[int]:
    by = {n: {r["episode"] for r in rows if r["controller"] == n and r["success"]} for n in names}
    return set.intersection(*by.values()) if by else set()


def _mean(rows: list[dict[str, Any]], name: str, key: str, episodes: set[int]) -> float:
    vals = [r[key] for r in rows if r["controller"] == name and r["episode"] in episodes]
    return float(np.mean(vals)) if vals else float("nan")


def _pct(x: float) -> str:
    return f"{100 * x:.1f} %"


def monte_carlo_section(folder: Path) -> str:
    rows, run = _load(folder)
    if not rows:
        return "## `monte_carlo_5km`, test fields\n\nNot run yet: `make baselines`.\n"
    rows = _order(rows, APFS)
    summary = {s["controller"]: s for s in evaluation.summarize(rows)}
    names = list(summary)
    out = ["## `monte_carlo_5km`: the 300 test fields (seed 000 §3.5)", "",
           _command(run, "apf-marl eval --controllers t_apf,negotiated_apf,a_apf,b_apf --scenario monte_carlo_5km "
                         "--episodes 300 --split test --workers 2 --out baselines/monte_carlo_5km_test"), "",
           "One UAV flies corner to corner through 20–40 cylinders and one large U-shape per field "
           "(docs/scenarios.md), 100 ms link latency, 600 s limit. The test fields (master seed 1000) "
           "were never used to develop or tune any controller. **Safe success** = success with L_safe "
           "= 10 m kept from every obstacle surface throughout; success alone is seed 000's loose "
           "criterion.", "", report.results_table(list(summary.values())), "",
           *([f"![safe success and success]({folder.name}/success_rate.png)", ""]
             if (folder / "success_rate.png").exists() else []),
           "\\* our re-implementations (seed 000 does not describe A-APF and B-APF; "
           "docs/controllers/escape_apf.md).", "",
           "### Beside seed 000's table", ""]
    head = ("| method | safe success | success | seed 000's success | path of its successes [m] | seed 000's path [m] "
            "| median mission wall [s] | seed 000's run time [s] |")
    out += [head, "|---|---|---|---|---|---|---|---|"]
    for n in names:
        s = summary[n]
        paper = SEED_000.get(n)
        out.append(f"| {display_name(n)} | {_pct(s['safe_success_rate'])} | {_pct(s['success_rate'])} | "
                   f"{paper[2] if paper else '–'} % | {s['path_length_mean']:.1f} | {paper[0] if paper else '–'} | "
                   f"{s['wall_time_median']:.2f} | {paper[1] if paper else '–'} |")
    out += ["", "### Failure modes (docs/metrics.md)", "", report.failure_table(list(summary.values())), "",
            "### Paired comparisons against T-APF", "",
            f"Exact McNemar tests on all {len({r['episode'] for r in rows})} fields; differences (method − T-APF) "
            "with 95 % bootstrap "
            "intervals over the fields both solve.", "",
            report.paired_table(rows, TAP, [n for n in names if n != TAP]), ""]
    out += claims(rows, summary)
    return "\n".join(out)


def claims(rows: list[dict[str, Any]], summary: dict[str, dict[str, Any]]) -> list[str]:
    """Seed 000's claims against the test fields, each stated as reproduced or not."""
    out = ["### Seed 000's claims on these fields", ""]
    names = [n for n in APFS if n in summary and n in SEED_000]  # the controllers seed 000 compares
    if NEG not in summary or TAP not in summary:
        return out
    neg = summary[NEG]
    ranked = sorted(names, key=lambda n: -summary[n]["success_rate"])
    order_paper = sorted(SEED_000, key=lambda n: -SEED_000[n][2])
    out.append(f"- **Success ordering** (paper: {' > '.join(display_name(n) for n in order_paper)}): here "
               f"{' > '.join(display_name(n) for n in ranked)} — "
               + ("the negotiated APF is first, as in seed 000." if ranked[0] == NEG else "**does not reproduce**."))
    lo = neg["success_ci_low"]
    out.append(f"- **Negotiated APF success ≈ 99.3 %**: {_pct(neg['success_rate'])} "
               f"[{_pct(lo)}, {_pct(neg['success_ci_high'])}]; safe success {_pct(neg['safe_success_rate'])} "
               f"[{_pct(neg['safe_success_ci_low'])}, {_pct(neg['safe_success_ci_high'])}] — "
               + ("reproduces (99.3 % lies in the interval)."
                  if neg["success_ci_low"] <= 0.993 <= neg["success_ci_high"]
                  else "**does not reproduce** (99.3 % lies outside the interval)."))
    comparators = [n for n in ("t_apf", "a_apf", "b_apf") if n in summary]
    gaps = ", ".join(f"{display_name(n)} {_pct(summary[n]['success_rate'])} (paper {SEED_000[n][2]} %)"
                     for n in comparators)
    out.append(f"- **Comparators at 93–95 %**: {gaps} — **does not reproduce**: seed 000 does not describe its "
               "field generator, and in these fields most straight lines meet an obstacle (docs/scenarios.md)."
               if any(summary[n]["success_rate"] < 0.9 for n in comparators)
               else f"- **Comparators at 93–95 %**: {gaps}.")
    both = _both_solve(rows, names)
    if both:
        paths = {n: _mean(rows, n, "path_length", both) for n in names}
        shortest = min(paths, key=paths.get)
        d = statistics.paired_difference(rows, TAP, NEG, "path_length")
        out.append(f"- **Shortest paths, ≈ 7 % below T-APF's** (6394.1 vs 6884.4 m): on the {len(both)} fields all "
                   f"four solve, {', '.join(f'{display_name(n)} {paths[n]:.1f} m' for n in names)}; shortest: "
                   f"{display_name(shortest)}. Negotiated − T-APF on the {d.fields} fields both solve: "
                   f"{d.difference:+.1f} m [{d.ci_low:+.1f}, {d.ci_high:+.1f}] ({100 * (d.ratio - 1):+.1f} %) — "
                   + ("the ordering reproduces, " if shortest == NEG else "**the ordering does not reproduce**, ")
                   + ("the margin is significant." if d.significant else "**the difference is not significant**."))
    e = statistics.paired_difference(rows, TAP, NEG, "energy")
    h = statistics.paired_difference(rows, TAP, NEG, "heading_change")
    out.append(f"- **Smooth flight (this project's targets: heading change and energy ≤ 1.2× T-APF's on the fields "
               f"both solve)**: heading change {h.mean_b:.2f} vs {h.mean_a:.2f} rad ({h.ratio:.2f}×), energy "
               f"{e.mean_b / 1000:.1f} vs {e.mean_a / 1000:.1f} kJ ({e.ratio:.2f}×) over {h.fields} fields — "
               + ("both met." if h.ratio <= 1.2 and e.ratio <= 1.2 else "**not met**."))
    out.append(f"- **Safe success ≥ 99 % (this project's target)**: {_pct(neg['safe_success_rate'])} — "
               + ("met." if neg["safe_success_rate"] >= 0.99 else "**not met**."))
    return out + [""]


def ablation_section(folder: Path, title: str, reference: str, note: str,
                     keep: Any = lambda base: base != "im_apf") -> str:
    """The ablation rows whose controller's base name ``keep`` accepts, paired against ``reference``."""
    rows, run = _load(folder)
    rows = [r for r in rows if keep(r["controller"].partition("[")[0])]
    if not rows:
        return f"## {title}\n\nNot run yet: `make baselines`.\n"
    rows = _order(rows, (reference,))
    summary = evaluation.summarize(rows)
    others = [s["controller"] for s in summary if s["controller"] != reference]
    return "\n".join([f"## {title}", "", _command(run, ""), "", note, "", report.results_table(summary), "",
                      report.failure_table(summary), "", f"Paired against `{reference}`:", "",
                      report.paired_table(rows, reference, others), ""])


def fairness_section(base: Path) -> str:
    """Each comparator with the project's command loops against the dead-beat law, and with the
    waypoint bounds check against without it (paired, exact McNemar on success)."""
    rows = _load(base / "monte_carlo_5km_test")[0] + _load(base / "ablations")[0]
    lines = []
    for name in APFS:
        for variant, what in ((f"{name}[heading_time_constant=0,speed_time_constant=0]", "without the command loops"),
                              (f"{name}[waypoint_bounds_check=0]", "without the waypoint bounds check")):
            if not any(r["controller"] == variant for r in rows) or not any(r["controller"] == name for r in rows):
                continue
            m = statistics.mcnemar(rows, name, variant, "success")
            rate = {c: np.mean([r["success"] for r in rows if r["controller"] == c]) for c in (name, variant)}
            exits = {c: sum(r["out_of_bounds"] for r in rows if r["controller"] == c) for c in (name, variant)}
            verdict = "significant" if m.p_value < 0.05 else "not significant"
            lines.append(f"- {display_name(name)} {what}: success {_pct(rate[variant])} vs {_pct(rate[name])} with it; "
                         f"fields only it solves {m.only_b}, only the default {m.only_a}, "
                         f"p = {m.p_value:.2g} ({verdict}); "
                         f"field exits {exits[variant]} vs {exits[name]}.")
    if not lines:
        return ""
    return "\n".join(["### The same engineering for every controller: what it does to each", "",
                      "The generic additions (docs/controllers/README.md) are given to every controller they apply "
                      "to. Their effect on each comparator, on the 300 test fields:", ""] + lines + [""])


def swarm_section(base: Path) -> str:
    out = ["## `monte_carlo_5km_swarm`: N UAVs whose paths cross (test fields)", "",
           "Each field: N UAVs whose straight paths cross near one point of a 5 km field of cylinders and "
           "one U (docs/scenarios.md), 100 ms latency. Episode success needs every UAV at its goal; "
           "`maneuvering agents` counts UAVs that left their straight line by more than L_safe "
           "(seed 000 §3.1's measure of redundant manoeuvres).", ""]
    summary: list[dict[str, Any]] = []
    commands = []
    for n in (4, 8, 16):
        rows, run = _load(base / f"swarm_{n}")
        if not rows:
            commands.append(f"N = {n}: not run yet (`make baselines`).")
            continue
        commands.append(_command(run, ""))
        for s in evaluation.summarize(_order(rows, APFS)):
            summary.append({**s, "n_uavs": n})
    out += commands + [""]
    if summary:
        try:
            from apf_marl import plots

            plots.swarm_plot(summary, base / "swarm_success.png")
            out += ["![safe success and agent success against N](swarm_success.png)", ""]
        except ImportError:  # pragma: no cover - matplotlib is the viz extra
            pass
        out += [report.swarm_table(summary), ""]
        by_size = [{**s, "controller": f"{s['controller']} (N = {s['n_uavs']})"} for s in summary]
        out += [report.failure_table(by_size), "",
                "T-APF, A-APF and B-APF leave the field mostly through the ground: their UAV–UAV repulsion "
                "is Khatib's in 3D within ρ1 = 400 m, and where the paths converge it pushes UAVs below "
                "z = 0 (traced on a development field; none of the methods models the ground as an "
                "obstacle).", ""]
        by_n: dict[int, dict[str, dict[str, Any]]] = {}
        for s in summary:
            by_n.setdefault(s["n_uavs"], {})[s["controller"]] = s
        lines = []
        for n, group in sorted(by_n.items()):
            if NEG in group and TAP in group:
                neg, tap = group[NEG]["maneuvering_agents_mean"], group[TAP]["maneuvering_agents_mean"]
                lines.append(f"N = {n}: {neg:.1f} vs {tap:.1f}")
        if lines:
            out += ["- **Fewer redundant manoeuvres** (seed 000 §3.1; maneuvering agents per episode, "
                    "negotiated APF vs "
                    "T-APF): " + "; ".join(lines) + ".", ""]
    return "\n".join(out)


def category_section(folder: Path) -> str:
    rows, run = _load(folder)
    if not rows:
        return "## `monte_carlo_5km_v2`: field categories\n\nNot run yet: `make baselines`.\n"
    rows = _order(rows, APFS)
    out = ["## `monte_carlo_5km_v2`: where each method fails (test fields)", "", _command(run, ""), "",
           "Three category axes drawn per field (docs/scenarios.md): the goal near (20–60 m) or far (≥ 150 m) "
           "from obstacles, the U absent, random, or facing the start on the straight line, sparse or dense "
           "cylinders. Safe success per axis value (each row pools the other two axes):", ""]
    head = ["axis", "value", "fields"] + [display_name(n) for n in dict.fromkeys(r["controller"] for r in rows)]
    lines = []
    names = list(dict.fromkeys(r["controller"] for r in rows))
    for axis in ("goal", "u", "density"):
        values = sorted({dict(p.split("=") for p in r["category"].split(","))[axis] for r in rows})
        for value in values:
            sel = [r for r in rows if dict(p.split("=") for p in r["category"].split(","))[axis] == value]
            cells = []
            for n in names:
                rs = [r for r in sel if r["controller"] == n]
                safe = sum(r["safe_success"] for r in rs)
                lo, hi = evaluation.wilson_interval(safe, len(rs))
                cells.append(f"{100 * safe / len(rs):.0f} % [{100 * lo:.0f}, {100 * hi:.0f}]")
            lines.append([axis, value, str(len(sel) // max(len(names), 1))] + cells)
    out += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(c) + " |" for c in lines]
    out += ["", "Per category (12 cells, about 25 fields each):", "",
            report.category_table(evaluation.summarize(rows, by=("category", "controller"))), ""]
    return "\n".join(out)


def sensitivity_section(folder: Path) -> str:
    rows, run = _load(folder)
    if not rows:
        return "## Sensitivity\n\nNot run yet: `make baselines`.\n"
    summary = {s["controller"]: s for s in evaluation.summarize(rows)}
    out = ["## Sensitivity to `length_scale` and `force_saturation` (60 development fields)", "", _command(run, ""), "",
           "Both are this project's choices (docs/controllers/README.md); 0.5× and 2× of each, one at a time.", "",
           "| method | length_scale | force_saturation | safe success | success | path, successes [m] "
           "| heading change [rad] | energy [kJ] |",
           "|---|---|---|---|---|---|---|---|"]
    for base in (TAP, NEG):
        for spec, ls, fs in ((base, 100, 0.5), (f"{base}[length_scale=50]", 50, 0.5),
                             (f"{base}[length_scale=200]", 200, 0.5),
                             (f"{base}[force_saturation=0.25]", 100, 0.25), (f"{base}[force_saturation=1]", 100, 1.0)):
            s = summary.get(spec)
            if s is None:
                continue
            cells = f"{report.rate_cell(s, 'safe_success')} | {report.rate_cell(s, 'success')}"
            out.append(f"| {display_name(base)} | {ls} | {fs} | {cells} | {s['path_length_mean']:.1f} "
                       f"| {s['heading_change_mean']:.2f} | {s['energy_mean'] / 1000:.1f} |")
    out.append("")
    for base in (TAP, NEG):
        rates = {k: v["success_rate"] for k, v in summary.items() if k.partition("[")[0] == base}
        if len(rates) > 1:
            lo, hi = min(rates, key=rates.get), max(rates, key=rates.get)
            out.append(f"- {display_name(base)}: success from {_pct(rates[lo])} (`{lo}`) to {_pct(rates[hi])} (`{hi}`)"
                       + (" — its numbers depend on this project's choice of the parameter."
                          if rates[hi] - rates[lo] > 0.1
                          else "."))
    return "\n".join(out + [""])


LINK_DELAYS = (0.1, 0.5, 1.0, 2.0)
LINK_DROPS = (0.0, 0.3, 0.5, 0.8)


def _link_cells(folder: Path, n: int) -> dict[tuple[float, float], list[dict[str, Any]]]:
    cells = {}
    for delay in LINK_DELAYS:
        for drop in LINK_DROPS:
            rows, _ = _load(folder / f"n{n}_delay{delay}_drop{drop}")
            if rows:
                cells[(delay, drop)] = rows
    return cells


def link_section(folder: Path, n: int = 8) -> str:
    """The degraded-link sweep: UAV–UAV collisions, the smallest separation and safe success per
    (delay, loss) cell for every controller, and a heat map of the collisions."""
    cells = _link_cells(folder, n)
    title = f"## Degraded links: `monte_carlo_5km_swarm`, N = {n} (test fields)"
    if not cells:
        return f"{title}\n\nNot run yet: `make baselines-link`.\n"
    names = list(dict.fromkeys(r["controller"] for rows in cells.values() for r in _order(rows)))
    fields = max(len({r["episode"] for r in rows if r["controller"] == name}) for rows in cells.values()
                 for name in names if any(r["controller"] == name for r in rows))
    out = [title, "", f"{fields} fields per cell, `link.max_age` = max(5 s, 2 × delay); the command of one cell: "
           f"`apf-marl eval --controllers {','.join(names)} --scenario monte_carlo_5km_swarm "
           f"--set generator.n_uavs={n} --set link.delay=D --set link.drop=P --set link.max_age=A --episodes "
           f"{fields} --split test --out baselines/degraded_link/n{n}_delayD_dropP`.", "",
           "Each cell: safe success [95 % Wilson CI] / UAV–UAV collisions (over all fields) / smallest "
           "separation [m]; – not run.", ""]
    head = "| method | delay [s] | " + " | ".join(f"loss {int(100 * p)} %" for p in LINK_DROPS) + " |"
    out += [head, "|" + "---|" * (2 + len(LINK_DROPS))]
    for name in names:
        for delay in LINK_DELAYS:
            cols = []
            for drop in LINK_DROPS:
                rs = [r for r in cells.get((delay, drop), []) if r["controller"] == name]
                if not rs:
                    cols.append("–")
                    continue
                sep = min(r["min_separation"] for r in rs)
                safe = sum(bool(r["safe_success"]) for r in rs)
                lo, hi = evaluation.wilson_interval(safe, len(rs))
                cols.append(f"{_pct(safe / len(rs))} [{100 * lo:.0f}, {100 * hi:.0f}] / "
                            f"{sum(r['collisions_uav'] for r in rs)} / {sep:.1f}")
            out.append(f"| {display_name(name)} | {delay} | " + " | ".join(cols) + " |")
    if _link_heatmap(cells, names, folder / f"link_n{n}.png"):
        out += ["", f"![UAV–UAV collisions per cell](degraded_link/link_n{n}.png)"]
    return "\n".join(out + [""])


def _link_heatmap(cells: dict[tuple[float, float], list[dict[str, Any]]], names: list[str], path: Path) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover
        return False
    fig, axes = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.0), squeeze=False)
    for ax, name in zip(axes[0], names):
        grid = np.full((len(LINK_DELAYS), len(LINK_DROPS)), np.nan)
        for i, delay in enumerate(LINK_DELAYS):
            for j, drop in enumerate(LINK_DROPS):
                rs = [r for r in cells.get((delay, drop), []) if r["controller"] == name]
                if rs:
                    grid[i, j] = sum(r["collisions_uav"] for r in rs)
        im = ax.imshow(grid, cmap="Reds", origin="lower", vmin=0)
        for (i, j), v in np.ndenumerate(grid):
            if np.isfinite(v):
                ax.text(j, i, f"{v:.0f}", ha="center", va="center", fontsize=8)
        ax.set_xticks(range(len(LINK_DROPS)), [f"{int(100 * p)}" for p in LINK_DROPS])
        ax.set_yticks(range(len(LINK_DELAYS)), [str(d) for d in LINK_DELAYS])
        ax.set_xlabel("loss [%]")
        ax.set_ylabel("delay [s]")
        ax.set_title(display_name(name), fontsize=9)
        fig.colorbar(im, ax=ax, shrink=0.7)
    fig.suptitle("UAV–UAV collisions per (delay, loss) cell", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def write_readme(base: str | Path) -> Path:
    base = Path(base)
    parts = [
        "# Baselines",
        "",
        "Every table below is written by `python -m apf_marl.baselines_report baselines` from the "
        "`episodes.csv` of the folder it names; `make baselines` runs every command shown (each "
        "resumes an interrupted run) and then rewrites this file. Fields: the **test** split "
        "(master seed 1000, `--split test`) unless a table says **development** (master seed 0, "
        "the only fields any controller was tuned on; docs/scenarios.md).",
        "",
        monte_carlo_section(base / "monte_carlo_5km_test"),
        ablation_section(base / "ablations", "Ablations of the negotiated APF (test fields)", NEG,
                         "Each row switches one of the project's additions off (docs/controllers/negotiated_apf.md, "
                         "docs/controllers/README.md); the last rows are the comparators without the generic "
                         "additions."),
        ablation_section(base / "ablations", "Ablations of IM-APF (test fields)", "im_apf",
                         "Each row switches one of IM-APF's additions off (docs/controllers/im_apf.md): the tangent "
                         "sub-targets, the clear-way check, the generic command loops and waypoint bounds check, the "
                         "choice of the obstacle first on the way, the goal-circle shrink (added after seed 003's "
                         "`seed003_unreachable_2`) and γ scaled by the obstacle's size. "
                         "Seed 003 reports no Monte Carlo; its nine scenarios are in `seed003/README.md`.",
                         keep=lambda base: base == "im_apf"),
        fairness_section(base),
        swarm_section(base),
        ablation_section(base / "swarm_ablations", "Ablations of the negotiation (N = 8, test fields)", NEG,
                         "`announce_plans=0` sends the plan slots empty; `direct_in_uav_conflict=0` keeps the heading "
                         "and speed loops' lag in UAV conflicts."),
        category_section(base / "monte_carlo_5km_v2"),
        sensitivity_section(base / "sensitivity"),
        link_section(base / "degraded_link", 8),
        link_section(base / "degraded_link", 16),
        "## Seeds 001 to 004: their scenarios, paper beside ours",
        "",
        "`seed003/README.md` (IM-APF, T-APF and B-APF on seed 003's nine scenarios: path, seed 003's energy, "
        "iterations, heading changes, and each of the paper's percentages reproduced or not), "
        "`seed002/README.md` (the classic APF's RMSE with 0-3 obstacles, an extreme goal and wind) and "
        "`seed001/README.md` (capturing a moving target among moving obstacles, 50 test fields, with and without "
        "the negotiated APF's obstacle-motion prediction) and `seed004/README.md` (a V formation of fixed-wing UAVs "
        "past static and moving obstacles, 50 test fields each), all written by `make baselines-papers`.",
        "",
        "Learned policies: `rl/README.md` (computed before the controllers' command loops; "
        "its negotiated-APF rows are of the earlier controller).",
        "",
    ]
    path = base / "README.md"
    path.write_text("\n".join(parts))
    return path


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    print(write_readme(args[0] if args else "baselines"))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
