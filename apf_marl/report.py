"""Markdown tables of evaluation results: the CLI's ``summary.md`` and ``baselines/README.md``.

Every results table leads with safe success (success with L_safe kept throughout) beside
success, each with its 95 % Wilson interval; failure modes, categories, swarm columns and the
paired comparisons have tables of their own.
"""

from __future__ import annotations

import math
from typing import Any, Iterable

from apf_marl.controllers import RE_IMPLEMENTED, display_name
from apf_marl.metrics import FAILURE_MODES

__all__ = ["category_table", "failure_table", "markdown_table", "paired_table", "rate_cell", "results_table",
           "summary_markdown", "swarm_table"]


def rate_cell(s: dict[str, Any], key: str) -> str:
    """``k/n = p % [lo, hi]`` of a summary's ``<key>_rate`` with its Wilson interval."""
    n = s["episodes"]
    k = round(s[f"{key}_rate"] * n)
    return f"{k}/{n} = {100 * s[f'{key}_rate']:.1f} % [{100 * s[f'{key}_ci_low']:.1f}, {100 * s[f'{key}_ci_high']:.1f}]"


def _num(x: float, digits: int = 1) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def markdown_table(head: list[str], lines: Iterable[list[str]]) -> str:
    """A markdown table of a header and rows of cells."""
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(cells) + " |" for cells in lines]
    return "\n".join(out)


def results_table(summary: list[dict[str, Any]]) -> str:
    """One row per controller: safe success and success (Wilson CIs), collisions, the closest
    approach, time inside L_safe, and path, energy and heading change of the successes."""
    head = ["method", "safe success (95 % CI)", "success (95 % CI)", "collisions", "min clearance [m]",
            "inside L_safe, mean [s]", "path, successes [m] (95 % CI)", "energy, successes [kJ]",
            "heading change, successes [rad]", "mission wall, median [s]"]
    return markdown_table(head, ([
        display_name(s["controller"]), rate_cell(s, "safe_success"), rate_cell(s, "success"), str(s["collisions"]),
        _num(s["min_clearance_min"]), _num(s["lsafe_violation_time_mean"]),
        f"{_num(s['path_length_mean'])} [{_num(s['path_length_ci_low'])}, {_num(s['path_length_ci_high'])}]",
        _num(s["energy_mean"] / 1000), _num(s["heading_change_mean"], 2), _num(s["wall_time_median"], 2),
    ] for s in summary))


def failure_table(summary: list[dict[str, Any]]) -> str:
    """Episodes per failure mode (docs/metrics.md), one row per controller."""
    head = ["method"] + [m.replace("_", " ") for m in FAILURE_MODES]

    def label(name: str) -> str:
        base, sep, rest = name.partition(" ")
        return display_name(base) + sep + rest

    return markdown_table(head, ([label(s["controller"])] + [str(s[f"failures_{m}"]) for m in FAILURE_MODES]
                         for s in summary))


def category_table(summary: list[dict[str, Any]]) -> str:
    """Safe success and success per (category, controller), from ``summarize(rows, by=("category", "controller"))``."""
    head = ["category", "method", "safe success (95 % CI)", "success (95 % CI)", "main failure"]
    lines = []
    for s in sorted(summary, key=lambda s: (s["category"], s["controller"])):
        fails = {m: s[f"failures_{m}"] for m in FAILURE_MODES[1:] if s[f"failures_{m}"]}
        main = max(fails, key=fails.get) if fails else "–"
        lines.append([s["category"], display_name(s["controller"]), rate_cell(s, "safe_success"),
                      rate_cell(s, "success"),
                      f"{main} ({fails[main]})" if fails else "–"])
    return markdown_table(head, lines)


def swarm_table(summary: list[dict[str, Any]]) -> str:
    """The swarm columns: episode and agent-level success, UAV–UAV collisions, the smallest
    separation, maneuvering agents (seed 000 §3.1), path and energy; one row per (N, controller)."""
    head = ["N", "method", "safe success (95 % CI)", "success (95 % CI)", "agents succeeded", "UAV–UAV collisions",
            "min separation [m]", "maneuvering agents, mean", "path [m]", "energy [kJ]"]
    lines = []
    for s in summary:
        lines.append([str(s.get("n_uavs", "")), display_name(s["controller"]), rate_cell(s, "safe_success"),
                      rate_cell(s, "success"), f"{100 * s['agent_success_rate']:.1f} %", str(s["collisions_uav"]),
                      _num(s["min_separation_min"]), _num(s["maneuvering_agents_mean"]), _num(s["path_length_mean"]),
                      _num(s["energy_mean"] / 1000)])
    return markdown_table(head, lines)


def paired_table(rows: list[dict[str, Any]], reference: str, others: list[str]) -> str:
    """Each controller against ``reference`` on the same fields: exact McNemar tests of success and
    safe success, and bootstrap CIs of the differences in path, energy and heading change over the
    fields both solve."""
    from apf_marl import statistics

    head = ["method vs " + display_name(reference), "success: only ref / only method, p",
            "safe success: only ref / only method, p",
            "fields both solve", "Δ path [m] (95 % CI)", "Δ energy [kJ] (95 % CI)", "Δ heading change [rad] (95 % CI)",
            "energy ratio", "heading-change ratio"]
    lines = []
    for name in others:
        m_s = statistics.mcnemar(rows, reference, name, "success")
        m_ss = statistics.mcnemar(rows, reference, name, "safe_success")
        d = {k: statistics.paired_difference(rows, reference, name, k)
             for k in ("path_length", "energy", "heading_change")}
        e, h = d["energy"], d["heading_change"]
        lines.append([
            display_name(name), f"{m_s.only_a} / {m_s.only_b}, p = {m_s.p_value:.2g}",
            f"{m_ss.only_a} / {m_ss.only_b}, p = {m_ss.p_value:.2g}", str(d["path_length"].fields),
            f"{_num(d['path_length'].difference)} [{_num(d['path_length'].ci_low)}, {_num(d['path_length'].ci_high)}]",
            f"{_num(e.difference / 1000)} [{_num(e.ci_low / 1000)}, {_num(e.ci_high / 1000)}]",
            f"{_num(h.difference, 2)} [{_num(h.ci_low, 2)}, {_num(h.ci_high, 2)}]",
            _num(e.ratio, 2), _num(h.ratio, 2),
        ])
    return markdown_table(head, lines)


def summary_markdown(summary: list[dict[str, Any]], scenario: str, episodes: int, seed: int,
                     first_episode: int = 0) -> str:
    """The ``summary.md`` of one evaluation: the results table and the failure modes."""
    fields = f" (fields {first_episode}–{first_episode + episodes - 1})" if first_episode else ""
    note = ("\n\\* our re-implementations (seed 000 does not describe A-APF and B-APF; "
            "docs/controllers/escape_apf.md)\n"
            if any(s["controller"].partition("[")[0] in RE_IMPLEMENTED for s in summary) else "\n")
    return (f"# {scenario}: {episodes} episodes{fields}, seed {seed}\n\n" + results_table(summary) + "\n" + note
            + "\n## Failure modes (docs/metrics.md)\n\n" + failure_table(summary) + "\n")
