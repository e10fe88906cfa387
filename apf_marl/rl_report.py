"""``baselines/rl/README.md``: learned policies beside the APFs on the held-out test fields.

    python -m apf_marl.rl_report baselines/rl

Reads ``<base>/<run>_test/episodes.csv`` (one ``ppo:`` controller per training seed, scored on
the ``monte_carlo_5km`` test split) and the APF rows of the same fields in
``baselines/monte_carlo_5km_test``; writes per-seed tables, the interquartile mean across seeds
with a 95 % stratified-bootstrap interval (rliable, the ``rl`` extra), paired tests against the
APFs on the same fields, the targets, and the learning curves of every seed; then the swarm
methods (``<base>/<run>_test_n<N>/``, the ``monte_carlo_5km_swarm`` test split at N = 8, 4, 16)
beside the APF rows of ``baselines/swarm_<N>``, with the swarm columns.
"""

from __future__ import annotations

import argparse
import csv
import json
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from apf_marl import plots
from apf_marl.controllers import split_options
from apf_marl.evaluation import read_episodes, summarize
from apf_marl.training.config import init_from_record
from apf_marl.report import display_name, markdown_table, paired_table, rate_cell, results_table, swarm_table
from apf_marl.statistics import bootstrap_interval, mcnemar, paired_rows

__all__ = ["across_seeds", "base_controller", "fresh_fields_section", "main", "run_of", "seed_of",
           "swarm_method_section", "write_readme"]

METHODS = ("ppo_mc5km_rays_geodesic_stage9_more", "ppo_mc5km_rays_geodesic_stage8_fields5km",
           "ppo_mc5km_rays_geodesic_stage7_more",
           "ppo_mc5km_rays_geodesic_stage6_buffer15_more",
           "ppo_mc5km_rays_geodesic_stage5_buffer15",
           "ppo_mc5km_rays_geodesic_stage4_clearance30_devsel",
           "ppo_mc5km_rays_geodesic_stage3_clearance10_devsel",
           "ppo_mc5km_rays_geodesic_then_clearance3_lrdecay_devsel", "ppo_mc5km_rays_geodesic_4m_devsel",
           "ppo_mc5km_rays_geodesic_devsel", "ppo_mc5km_rays_geodesic_overspeed_sampled",
           "ppo_mc5km_rays_geodesic_overspeed", "ppo_mc5km_rays_geodesic_bound",
           "ppo_mc5km_rays_geodesic",
           "ppo_mc5km_rays_lstm", "ppo_mc5km_rays_devsel", "ppo_mc5km_rays", "ppo_mc5km", "ppo_mc5km_2m")
"""The learned methods of the page: ``<base>/<method>_seed*/`` (training runs) and
``<base>/<method>_test/`` (their test rows).  ``ppo_mc5km_rays`` reads the bounds and surface
blocks; ``ppo_mc5km``, on the raw slots, is its ablation; ``ppo_mc5km_rays_devsel`` is
``ppo_mc5km_rays`` at the checkpoint ``apf-marl select`` kept on development fields, and
``ppo_mc5km_rays`` (the last checkpoint) its ablation; ``ppo_mc5km_rays_lstm`` is
``ppo_mc5km_rays`` with an LSTM (RecurrentPPO), and ``ppo_mc5km_rays`` its ablation;
``ppo_mc5km_rays_geodesic`` is ``ppo_mc5km_rays`` paid geodesic progress, and ``ppo_mc5km_rays``
its ablation (``..._devsel`` the same at its dev-chosen checkpoint; ``..._4m_devsel`` the same
runs resumed to 4 M agent-steps, at the checkpoint from 2 M on kept on the development fields,
with the 2 M choice as its ablation; ``..._then_clearance3_lrdecay_devsel`` a second stage
started from the 2 M weights, with the 2 M final models as its ablation;
``..._stage3_clearance10_devsel`` a third stage started from the second stage's kept weights,
with those as its ablation, ``..._stage4_clearance30_devsel`` a fourth from the third's,
``..._stage5_buffer15`` a fifth charging a 15 m buffer, from the fourth's,
``..._stage6_buffer15_more`` a sixth at the same charges, from the fifth's, and
``..._stage7_more`` a seventh at the same charges, from the sixth's, and
``..._stage8_fields5km`` an eighth on ``monte_carlo_5km``'s own training fields, from the
seventh's, and ``..._stage9_more`` a ninth at the same settings, from the eighth's, for training
seeds 0-5: seeds 3-5 are the replication's, under
``<base>/replication/``; ``ppo_mc5km_rays_geodesic_bound`` is ``ppo_mc5km_rays_geodesic`` with the
bound loss from its first update, and ``ppo_mc5km_rays_geodesic_overspeed`` the same charged for
flying faster than its tightest turn fits in the clearance, for the same six seeds;
``ppo_mc5km_rays_geodesic_overspeed_sampled`` is that recipe's models flown with sampled actions,
:data:`RUNS_OF`).  A method with no ``_test`` folder (not flown on the test fields) is left out."""

RUNS_OF = {"ppo_mc5km_rays_geodesic_overspeed_sampled": ("ppo_mc5km_rays_geodesic_overspeed", "[deterministic=false]")}
"""A method that flies another method's runs another way: the method whose ``_seed*`` run folders
it flies, and the flight options of its specs (``ppo:PATH[deterministic=false]``); its own rows
are in its ``_test`` folder, and a folder of several methods' rows tells it by those options."""

ABLATION_OF = {"ppo_mc5km_rays_geodesic_stage9_more": "ppo_mc5km_rays_geodesic_stage8_fields5km",
               "ppo_mc5km_rays_geodesic_stage8_fields5km": "ppo_mc5km_rays_geodesic_stage7_more",
               "ppo_mc5km_rays_geodesic_stage7_more": "ppo_mc5km_rays_geodesic_stage6_buffer15_more",
               "ppo_mc5km_rays_geodesic_stage6_buffer15_more": "ppo_mc5km_rays_geodesic_stage5_buffer15",
               "ppo_mc5km_rays_geodesic_stage5_buffer15": "ppo_mc5km_rays_geodesic_stage4_clearance30_devsel",
               "ppo_mc5km_rays_geodesic_stage4_clearance30_devsel": "ppo_mc5km_rays_geodesic_stage3_clearance10_devsel",
               "ppo_mc5km_rays_geodesic_stage3_clearance10_devsel":
               "ppo_mc5km_rays_geodesic_then_clearance3_lrdecay_devsel",
               "ppo_mc5km_rays_geodesic_then_clearance3_lrdecay_devsel": "ppo_mc5km_rays_geodesic",
               "ppo_mc5km_rays_geodesic_4m_devsel": "ppo_mc5km_rays_geodesic_devsel",
               "ppo_mc5km_rays_geodesic_devsel": "ppo_mc5km_rays_geodesic",
               "ppo_mc5km_rays_geodesic_bound": "ppo_mc5km_rays_geodesic",
               "ppo_mc5km_rays_geodesic_overspeed": "ppo_mc5km_rays_geodesic",
               "ppo_mc5km_rays_geodesic_overspeed_sampled": "ppo_mc5km_rays_geodesic_overspeed",
               "ppo_mc5km_rays_geodesic": "ppo_mc5km_rays", "ppo_mc5km_rays_lstm": "ppo_mc5km_rays",
               "ppo_mc5km_rays_devsel": "ppo_mc5km_rays",
               "ppo_mc5km_rays": "ppo_mc5km_2m"}
"""Each method's ablation row (same training seeds, one change undone), paired seed by seed on
the test fields: the last checkpoint for the dev-chosen one, the raw slots at the same 2 M
agent-steps for the surface block, the MLP policy for the LSTM one, the straight-line progress
reward for the geodesic one (and its last checkpoint for its dev-chosen one; for the 4 M budget,
the choice among the 2 M run's checkpoints; for a second stage, the weights it started from).
The ablation's rows are its ``_test`` folder's and, when there is one, its
``_replication_test`` folder's (the same recipe's other training seeds)."""

CURVES_OF = ("ppo_mc5km_rays_geodesic", "ppo_mc5km_rays_lstm", "ppo_mc5km_rays", "ppo_mc5km")
"""The methods whose learning curves are drawn (the 2 M-step runs are the first part of the
5 M-step ones)."""

APFS = ("t_apf", "negotiated_apf", "im_apf")
"""The scripted rows shown beside the learned ones (their test rows, same fields)."""

FRESH_FIELDS = ("ppo_mc5km_rays_geodesic_stage7_more_fresh3000",
                "ppo_mc5km_rays_geodesic_stage8_fields5km_fresh4000",
                "ppo_mc5km_rays_geodesic_stage9_more_fresh5000", "ppo_mc5km_rays_geodesic_overspeed_fresh6000")
"""Evaluation folders of ``monte_carlo_5km`` fields of a master seed that is neither split's,
which no rule, selection or diagnosis read: methods whose recipes were chosen after earlier test
rows, re-scored there beside T-APF and the negotiated APF (``apf-marl eval --seed S``)."""

SWARM_RESIDUAL_RECIPES = ("residual_swarm_mc5km_buffer15_dev", "residual_swarm_mc5km_buffer15_warmup_dev",
                          "residual_swarm_mc5km_buffer15_masked_dev", "residual_swarm_mc5km_buffer15_speed_turn_dev",
                          "residual_swarm_mc5km_buffer15_flown_speed_turn_dev",
                          "residual_swarm_mc5km_buffer15_charge_dev", "residual_swarm_mc5km_buffer15_raw_dev",
                          "residual_swarm_mc5km_buffer15_quiet_raw_more_dev",
                          "residual_swarm_mc5km_buffer15_collision2000_dev")
"""Development folders of the swarm residual recipes declared with the buffer15 rule: the same
first 60 fields of ``monte_carlo_5km_swarm`` at N = 8, each beside the negotiated APF."""
SWARM_RESIDUAL_BAR = 56
"""The safe successes of 60 every seed of a recipe had to reach (the buffer15 rule)."""

SWARM_METHODS = ("ppo_swarm_mc5km_rays_course20_stage4_buffer15", "ppo_swarm_mc5km_rays_course20_stage3_separation10",
                 "ppo_swarm_mc5km_rays_stage3_separation10",
                 "ppo_swarm_mc5km_rays_stage2_clearance3",
                 "ppo_swarm_mc5km_rays", "ppo_swarm_mc5km", "residual_swarm_mc5km", "ppo_swarm_2km")
"""The learned swarm methods: ``<base>/<method>_seed*/`` and ``<base>/<method>_test_n<N>/`` (the
``monte_carlo_5km_swarm`` test split at N UAVs), scored beside ``baselines/swarm_<N>``."""

SWARM_ABLATION_OF = {"ppo_swarm_mc5km_rays_course20_stage4_buffer15":
                     "ppo_swarm_mc5km_rays_course20_stage3_separation10",
                     "ppo_swarm_mc5km_rays_course20_stage3_separation10": "ppo_swarm_mc5km_rays_stage3_separation10",
                     "ppo_swarm_mc5km_rays_stage3_separation10": "ppo_swarm_mc5km_rays_stage2_clearance3",
                     "ppo_swarm_mc5km_rays_stage2_clearance3": "ppo_swarm_mc5km_rays",
                     "ppo_swarm_mc5km_rays": "ppo_swarm_mc5km"}
"""A swarm method's ablation row: seed k of the method against seed k of the run it adds one
change to (a stage against the weights it started from), on the same test fields."""

SWARM_SIZES = (8, 4, 16)
"""The swarm sizes scored: the one trained at first, then the generalisation to fewer and more."""

SWARM_APFS = ("t_apf", "negotiated_apf", "a_apf", "b_apf", "im_apf")


def across_seeds(rates: list[float], reps: int = 5000, seed: int = 0) -> tuple[float, float, float]:
    """Interquartile mean of per-seed rates and its 95 % stratified-bootstrap interval (rliable;
    one task, the runs resampled).  Returns ``(iqm, low, high)`` in the rates' unit; the same
    rates give the same interval in every process.

    rliable's ``StratifiedBootstrap.update_indices`` draws its resamples from NumPy's global
    generator, not from the ``random_state`` it is handed, so the global generator is seeded with
    ``seed`` for the call and put back as it was afterwards."""
    from rliable import library as rly
    from rliable import metrics

    scores = {"runs": np.asarray(rates, dtype=float)[:, None]}
    outer = np.random.get_state()  # noqa: NPY002 (the legacy global generator rliable draws from)
    np.random.seed(seed)  # noqa: NPY002
    try:
        with warnings.catch_warnings():  # rliable hands arch the RandomState below, a keyword arch now deprecates
            warnings.filterwarnings("ignore", message="random_state is deprecated", category=FutureWarning)
            point, ci = rly.get_interval_estimates(scores, lambda x: np.array([metrics.aggregate_iqm(x)]), reps=reps,
                                                   random_state=np.random.RandomState(seed))  # rliable takes this type
    finally:
        np.random.set_state(outer)  # noqa: NPY002
    return float(point["runs"][0]), float(ci["runs"][0, 0]), float(ci["runs"][1, 0])


def beats_verdict(iqm: float, low: float, high: float, bar: float) -> str:
    """Whether an IQM across seeds beats ``bar``: met only when its whole 95 % interval lies above
    it; an IQM above ``bar`` whose interval reaches down past it is not met, and says so."""
    ci = f"95 % CI [{100 * low:.1f}, {100 * high:.1f}]"
    if low > bar:
        return f"**met** ({100 * iqm:.1f} %, {ci})"
    if iqm > bar:
        return f"**not met**: the IQM, {100 * iqm:.1f} %, is above it but its {ci} reaches below"
    return f"**not met** ({100 * iqm:.1f} %, {ci})"


def _started_from(run: Path) -> tuple[Path, int] | None:
    """The run folder whose weights ``run`` started from (``apf-marl train --init-from``, its
    ``init_from.json``) and the agent-steps they had been trained for; None for a run from scratch."""
    record = init_from_record(run)
    if record is None:
        return None
    model = Path(record["init_from"])
    return (model.parent.parent if model.parent.name == "checkpoints" else model.parent), int(record["its_agent_steps"])


def _log_rows(run: Path, key: str, up_to: int | None = None) -> list[dict[str, str]]:
    with (run / "logs" / "progress.csv").open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get(key)]
    if up_to is not None:
        rows = [r for r in rows if float(r.get("time/total_timesteps") or 0) <= up_to]
    return rows


def _wall_time(run: Path, up_to: int | None = None) -> float:
    """Seconds the training took (SB3's time/time_elapsed at the last log line, up to ``up_to``
    agent-steps), the stage it started from included."""
    rows = _log_rows(run, "time/time_elapsed", up_to)
    own = float(rows[-1]["time/time_elapsed"]) if rows else float("nan")
    earlier = _started_from(run)
    return own if earlier is None else own + _wall_time(*earlier)


def _seed_of_run(run: Path) -> str:
    """``1`` of a ``<method>_seed1`` run folder."""
    return run.name.rsplit("_seed", 1)[-1]


def run_of(controller: str) -> Path:
    """The run folder ``…/<method>_seed1`` of ``ppo:…/<method>_seed1/model.zip`` (its ``[...]``
    flight options dropped)."""
    return Path(split_options(controller.split(":", 1)[-1])[0]).parent


def seed_of(controller: str) -> str:
    """``1`` of ``ppo:…/<method>_seed1/model.zip``."""
    return _seed_of_run(run_of(controller))


def _steps(run: Path) -> int:
    """Agent-steps the policy trained for, every stage it started from included."""
    rows = _log_rows(run, "time/total_timesteps")
    return (int(float(rows[-1]["time/total_timesteps"])) if rows else 0) + _steps_before(run)


def _steps_before(run: Path) -> int:
    """Agent-steps of the stages ``run`` started from (0 for a run from scratch): the weights'
    own agent-steps, and those of the stage they in turn started from."""
    earlier = _started_from(run)
    return 0 if earlier is None else earlier[1] + _steps_before(earlier[0])


def _iqm_cell(summary: dict[str, dict[str, Any]], learned: list[str], key: str) -> str:
    """``IQM **x %** [lo, hi]`` of the rate ``key`` across the seeds ``learned``."""
    iqm, lo, hi = across_seeds([summary[c][f"{key}_rate"] for c in learned])
    return f"IQM **{100 * iqm:.1f} %** [{100 * lo:.1f}, {100 * hi:.1f}]"


def _mcnemar_rows(rows: list[dict[str, Any]], pairs: list[tuple[str, str]],
                  lead: tuple[str, ...] = ()) -> list[list[str]]:
    """One table row per (learned, other) pair: ``lead`` cells, the two names, the fields, the fields
    only the learned policy / only the other passes safely, and the exact McNemar p-value."""
    out = []
    for c, a in pairs:
        m = mcnemar(rows, a, c, key="safe_success")
        out.append([*lead, display_name(c), display_name(a), str(m.fields), str(m.only_b), str(m.only_a),
                    f"{m.p_value:.2g}"])
    return out


def _rows_of(base: Path, *folders: str) -> list[dict[str, Any]]:
    """The ``episodes.csv`` rows of those evaluation folders under ``base`` that exist, in order."""
    return [r for folder in folders if (base / folder / "episodes.csv").exists()
            for r in read_episodes(base / folder / "episodes.csv")]


def _same_seed_pairs(learned: list[str], other: list[dict[str, Any]]) -> list[tuple[str, str]]:
    """Each learned controller with the controller of ``other``'s rows that has its training seed."""
    by_seed = {seed_of(r["controller"]): r["controller"] for r in other}
    return [(c, by_seed[seed_of(c)]) for c in learned if seed_of(c) in by_seed]


def _agents_at_goal_rows(rows: list[dict[str, Any]], pairs: list[tuple[str, str]],
                         lead: tuple[str, ...] = ()) -> list[list[str]]:
    """One table row per (method, ablation) pair of swarm rows: ``lead`` cells, the two names, the
    fields, the mean per-mission difference in UAVs at their goal (method − ablation) with its 95 %
    bootstrap interval, the missions where the method brings more home / fewer, and each one's
    UAV–UAV collisions."""
    out = []
    for c, a in pairs:
        both = paired_rows(rows, a, c)
        d = np.array([float(y["agents_succeeded"]) - float(x["agents_succeeded"]) for x, y in both])
        lo, hi = bootstrap_interval(d)
        mean = float(d.mean()) if d.size else float("nan")
        collisions = [sum(int(pair[k]["collisions_uav"]) for pair in both) for k in (1, 0)]
        out.append([*lead, display_name(c), display_name(a), str(len(both)), f"{mean:+.2f} [{lo:+.2f}, {hi:+.2f}]",
                    f"{int((d > 0).sum())} / {int((d < 0).sum())}", f"{collisions[0]} / {collisions[1]}"])
    return out


def base_controller(controller: str) -> str | None:
    """The base controller of a ``residual:PATH`` row, read from the ``train_config.yaml`` saved
    beside its model (None for any other row, or when the file is missing)."""
    if not controller.startswith("residual:"):
        return None
    config = run_of(controller) / "train_config.yaml"
    if not config.exists():
        return None
    import yaml

    return (yaml.safe_load(config.read_text()) or {}).get("residual")


def _against_base(rows: list[dict[str, Any]], learned: list[str], summary: dict[str, Any],
                  lead: str = "Each") -> list[str]:
    """For residual rows: each seed against its own base controller on the same fields (McNemar,
    and bootstrap CIs of the path, energy and heading-change differences), a table per base,
    each headed by ``lead`` + " residual seed against its base controller ..."."""
    by_base: dict[str, list[str]] = {}
    for c in learned:
        if (b := base_controller(c)) is not None and b in summary:
            by_base.setdefault(b, []).append(c)
    out = []
    for b, residuals in by_base.items():
        out += [f"{lead} residual seed against its base controller ({display_name(b)}) on the same fields "
                "(bootstrap CIs over the fields both solve):", "", paired_table(rows, b, residuals), ""]
    return out


def method_section(base: Path, method: str, runs: list[Path], apf_rows: list[dict[str, Any]]) -> str:
    """One learned method: its seeds on the test fields beside the APFs, across-seed IQM, pairs."""
    rows = read_episodes(base / f"{method}_test" / "episodes.csv")
    learned = list(dict.fromkeys(r["controller"] for r in rows))
    fields = {r["episode"] for r in rows}
    apfs = [r for r in apf_rows if r["controller"] in APFS and r["episode"] in fields]
    summary = {s["controller"]: s for s in summarize(rows + apfs)}
    order = learned + [a for a in APFS if a in summary]
    out = [f"### `{method}`: {len(learned)} training seeds on the {len(fields)} test fields",
           "", results_table([summary[c] for c in order]), ""]
    for key in ("safe_success", "success"):
        out.append(f"- {key.replace('_', ' ')} across seeds: {_iqm_cell(summary, learned, key)} (rliable, "
                   f"stratified bootstrap over the {len(learned)} seeds); per seed "
                   + ", ".join(f"{100 * summary[c][f'{key}_rate']:.1f} %" for c in learned) + ".")
    flown = {seed_of(c) for c in learned}
    runs = [r for r in runs if _seed_of_run(r) in flown]
    walls = [_wall_time(r) for r in runs]
    out.append(f"- Budget: {', '.join(f'{_steps(r):,}' for r in runs)} agent-steps, "
               f"{', '.join(f'{w / 60:.0f}' for w in walls)} min of wall-clock per seed on 2 cores "
               "(the seeds trained side by side).")
    kept = [(r, json.loads((r / "selection.json").read_text())) for r in runs if (r / "selection.json").is_file()]
    if kept:
        out.append("- Checkpoint kept per seed (`apf-marl select`: most safe successes on "
                   f"{kept[0][1]['development_fields']} development fields; candidates at k agent-steps: "
                   "safe successes): "
                   + "; ".join(f"seed {_seed_of_run(r)} {k['chosen_steps']:,} ("
                               + ", ".join(f"{int(s) // 1000:,} k: {v}" for s, v in k['safe_successes'].items()) + ")"
                               for r, k in kept) + ".")
    out += ["", "Paired on the same fields (exact McNemar on safe success: fields only the learned policy "
            "passes / only the APF passes):", ""]
    lines = _mcnemar_rows(rows + apfs, [(c, a) for c in learned for a in ("t_apf", "negotiated_apf") if a in summary])
    out += [markdown_table(["learned", "APF", "fields", "only learned", "only APF", "p"], lines), ""]
    out += _against_base(rows + apfs, learned, summary)
    ablation = ABLATION_OF.get(method)
    if ablation is not None and (base / f"{ablation}_test" / "episodes.csv").exists():
        other = _rows_of(base, f"{ablation}_test", f"{ablation}_replication_test")
        pairs = _same_seed_pairs(learned, other)
        if pairs:
            out += [f"Against its ablation `{ablation}`, seed by seed on the same fields (exact McNemar on "
                    "safe success):", ""]
            out += [markdown_table(["method", "ablation", "fields", f"only {method}", "only the ablation", "p"],
                                   _mcnemar_rows(rows + other, pairs)), ""]
    best = max(learned, key=lambda c: (summary[c]["safe_success_rate"], c))
    t, neg = summary.get("t_apf"), summary.get("negotiated_apf")
    if t is not None and neg is not None:
        iqm, lo, hi = across_seeds([summary[c]["safe_success_rate"] for c in learned])
        close = iqm >= neg["safe_success_rate"] - 0.05
        out.append(f"Targets (safe success, IQM across seeds): beat T-APF's {100 * t['safe_success_rate']:.1f} % — "
                   f"{beats_verdict(iqm, lo, hi, t['safe_success_rate'])}; within 5 points of the negotiated "
                   f"APF's {100 * neg['safe_success_rate']:.1f} % — **{'met' if close else 'not met'}** "
                   f"({100 * iqm:.1f} %). Best seed: "
                   f"{display_name(best)} ({rate_cell(summary[best], 'safe_success')}).")
    return "\n".join(out)


def _method_of(controller: str) -> str:
    """``<method>`` of ``ppo:…/<method>_seed1/model.zip``, or the :data:`RUNS_OF` method that flies
    those runs with the spec's flight options."""
    runs = run_of(controller).name.rsplit("_seed", 1)[0]
    flown = (runs, split_options(controller)[1])
    return next((m for m, how in RUNS_OF.items() if how == flown), runs)


def fresh_fields_section(base: Path, folder: str) -> str:
    """Learned methods re-scored on fields nobody looked at (:data:`FRESH_FIELDS`): their seeds
    beside the APFs of the same run, the IQM there against the IQM on the test fields, McNemar
    against the negotiated APF and, seed by seed, against the ablation row when it was flown too."""
    rows = read_episodes(base / folder / "episodes.csv")
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    learned = [c for c in controllers if ":" in c]
    methods = list(dict.fromkeys(_method_of(c) for c in learned))
    summary = {s["controller"]: s for s in summarize(rows)}
    fields = {r["episode"] for r in rows}
    seed = rows[0]["seed"]
    out = [f"### `{folder}`: {len(fields)} fields of master seed {seed}, which no rule, selection or diagnosis "
           "read", "", results_table([summary[c] for c in learned + [a for a in APFS if a in summary]]), ""]
    neg = summary.get("negotiated_apf")
    for method in methods:
        seeds = [c for c in learned if _method_of(c) == method]
        iqm, lo, hi = across_seeds([summary[c]["safe_success_rate"] for c in seeds])
        line = (f"- `{method}`: safe success IQM **{100 * iqm:.1f} %** [{100 * lo:.1f}, {100 * hi:.1f}] here, per "
                "seed " + ", ".join(f"{100 * summary[c]['safe_success_rate']:.1f} %" for c in seeds))
        test = base / f"{method}_test" / "episodes.csv"
        if test.exists():
            test_summary = {s["controller"]: s for s in summarize(read_episodes(test))}
            if all(c in test_summary for c in seeds):
                t_iqm, t_lo, t_hi = across_seeds([test_summary[c]["safe_success_rate"] for c in seeds])
                line += (f"; on the test fields {100 * t_iqm:.1f} % [{100 * t_lo:.1f}, {100 * t_hi:.1f}], per seed "
                         + ", ".join(f"{100 * test_summary[c]['safe_success_rate']:.1f} %" for c in seeds))
        if neg is not None:
            close = iqm >= neg["safe_success_rate"] - 0.05
            line += (f". The target's bar, 5 points below the negotiated APF's {100 * neg['safe_success_rate']:.1f} %, "
                     f"read on these fields (the target itself is read on the test fields): "
                     f"**{'inside' if close else 'outside'}**")
        out.append(line + ".")
    if neg is not None:
        out += ["", "Paired with the negotiated APF on the same fields (exact McNemar on safe success):", "",
                markdown_table(["learned", "APF", "fields", "only learned", "only APF", "p"],
                               _mcnemar_rows(rows, [(c, "negotiated_apf") for c in learned]))]
    pairs = []
    for method in methods:
        ablation = ABLATION_OF.get(method)
        if ablation in methods:
            its_rows = [r for r in rows if ":" in r["controller"] and _method_of(r["controller"]) == ablation]
            pairs += _same_seed_pairs([c for c in learned if _method_of(c) == method], its_rows)
    if pairs:
        out += ["", "Each stage against the stage it started from, seed by seed on the same fields (exact McNemar "
                "on safe success):", "",
                markdown_table(["method", "ablation", "fields", "only the method", "only the ablation", "p"],
                               _mcnemar_rows(rows, pairs))]
    return "\n".join(out)


def swarm_method_section(base: Path, method: str, runs: list[Path], apf_base: Path) -> str:
    """One learned swarm method at every N of :data:`SWARM_SIZES`: its seeds beside the APFs on the
    same test fields (the swarm columns), across-seed IQMs, UAV–UAV collisions, paired tests."""
    out = [f"### `{method}`: {len(runs)} training seeds on `monte_carlo_5km_swarm`'s test fields", ""]
    table: list[dict[str, Any]] = []
    notes: list[str] = []
    pairs: list[list[str]] = []
    differences: list[str] = []
    ablations: list[list[str]] = []
    for n in SWARM_SIZES:
        path = base / f"{method}_test_n{n}" / "episodes.csv"
        if not path.exists():
            notes.append(f"- N = {n}: not scored.")
            continue
        rows = read_episodes(path)
        learned = list(dict.fromkeys(r["controller"] for r in rows))
        fields = {r["episode"] for r in rows}
        apf_path = apf_base / f"swarm_{n}" / "episodes.csv"
        apfs = [r for r in read_episodes(apf_path) if r["controller"] in SWARM_APFS and r["episode"] in fields] \
            if apf_path.exists() else []
        summary = {s["controller"]: {**s, "n_uavs": n} for s in summarize(rows + apfs)}
        table += [summary[c] for c in learned + [a for a in SWARM_APFS if a in summary]]
        rates = (("safe_success", "safe success"), ("agent_success", "agents at their goal"))
        if len(learned) > 1:
            parts = [f"{what} {_iqm_cell(summary, learned, key)}" for key, what in rates]
            which = "across the seeds"
        else:  # one seed scored: its rates, no IQM
            parts = [f"{what} {100 * summary[learned[0]][f'{key}_rate']:.1f} %" for key, what in rates]
            which = f"{display_name(learned[0])} only"
        uav = [summary[c]["collisions_uav"] for c in learned]
        notes.append(f"- N = {n}, {len(fields)} fields: " + "; ".join(parts) + f" ({which}); UAV–UAV "
                     f"collisions per seed {', '.join(map(str, uav))}.")
        if "negotiated_apf" in summary:
            paired = _mcnemar_rows(rows + apfs, [(c, "negotiated_apf") for c in learned], (str(n),))
            pairs += [[row[0], row[1], *row[3:]] for row in paired]  # one APF: its name column dropped
        differences += _against_base(rows + apfs, learned, summary, lead=f"N = {n}, each")
        ablation = SWARM_ABLATION_OF.get(method)
        other_path = base / f"{ablation}_test_n{n}" / "episodes.csv"
        if ablation is not None and other_path.exists():
            other = read_episodes(other_path)
            ablations += _agents_at_goal_rows(rows + other, _same_seed_pairs(learned, other), (str(n),))
    out += [swarm_table(table), ""] if table else []
    out += notes + [""]
    if pairs:
        out += ["Paired with the negotiated APF on the same fields (exact McNemar on safe success):", "",
                markdown_table(["N", "learned", "fields", "only learned", "only negotiated APF", "p"], pairs), ""]
    if ablations:
        out += [f"Against its ablation `{SWARM_ABLATION_OF[method]}`, seed by seed on the same fields (UAVs at "
                "their goal per mission, method − ablation, 95 % bootstrap CI):", "",
                markdown_table(["N", "method", "ablation", "fields", "Δ UAVs at their goal", "missions more / fewer",
                                "UAV–UAV collisions, method / ablation"], ablations), ""]
    out += differences
    eight = [s for s in table if s["n_uavs"] == 8 and s["controller"] not in SWARM_APFS]
    if eight:
        zero = all(s["collisions_uav"] == 0 for s in eight)
        reached = ", ".join(f"{100 * s['agent_success_rate']:.1f} %" for s in eight)
        out.append(f"Target (no UAV–UAV collision on the 100 N = 8 test fields, every seed): "
                   f"**{'met' if zero else 'not met'}** — read it with the UAVs that got anywhere: agents at "
                   f"their goal {reached} per seed; a UAV that hits an obstacle or leaves the field early "
                   "meets few others.")
    if runs:
        walls = [_wall_time(r) for r in runs]
        out.append(f"Budget: {', '.join(f'{_steps(r):,}' for r in runs)} agent-steps, "
                   f"{', '.join(f'{w / 60:.0f}' for w in walls)} min of wall-clock per seed on 2 cores "
                   "(the seeds trained side by side).")
    return "\n".join(out)


def swarm_residual_recipes(base: Path, folders: tuple[str, ...] = SWARM_RESIDUAL_RECIPES
                           ) -> tuple[dict[str, list[int]], int, int]:
    """Per recipe (its display name, flight options kept), each seed's safe successes in the
    folders that exist; the base controller's count on the same fields; the number of fields.
    Raises ValueError when the folders were not flown on the same fields."""
    recipes: dict[str, list[int]] = {}
    reference, fields = None, None
    for folder in folders:
        path = base / folder / "episodes.csv"
        if not path.exists():
            continue
        rows = read_episodes(path)
        flown = sorted({(r["seed"], r["episode"]) for r in rows})
        if fields is not None and flown != fields:
            raise ValueError(f"{path}: {len(flown)} fields, not the {len(fields)} fields of the other recipe folders")
        fields = flown
        for controller in dict.fromkeys(r["controller"] for r in rows):
            safe = sum(bool(r["safe_success"]) for r in rows if r["controller"] == controller)
            if ":" not in controller:
                if reference is not None and safe != reference:
                    raise ValueError(f"{path}: {controller} has {safe} safe successes here, {reference} elsewhere")
                reference = safe
                continue
            recipe = _method_of(controller) + split_options(controller)[1]
            recipes.setdefault(recipe, []).append(safe)
    return recipes, reference or 0, len(fields or ())


def write_readme(base: str | Path, apf_folder: str | Path = "baselines/monte_carlo_5km_test",
                 methods: dict[str, list[Path]] | None = None, intro: str = "",
                 curves_of: tuple[str, ...] | None = None,
                 swarm_methods: dict[str, list[Path]] | None = None) -> Path:
    """Write ``<base>/README.md`` and ``<base>/learning_curves.png`` for ``methods`` (name → the
    training run folders of its seeds; the curves of the methods ``curves_of``, default all) and
    the swarm ``swarm_methods`` (scored beside the APFs of ``<apf_folder>/../swarm_<N>``; their
    curves in ``learning_curves_swarm.png``)."""
    base = Path(base)
    apf_rows = read_episodes(Path(apf_folder) / "episodes.csv")
    methods = methods or {}
    curves = {f"{m} seed {k}": r for m, runs in methods.items() if curves_of is None or m in curves_of
              for k, r in enumerate(runs)}
    parts = [intro.strip(), ""]
    for method, runs in methods.items():
        parts += [method_section(base, method, runs, apf_rows), ""]
    fresh = [f for f in FRESH_FIELDS if (base / f / "episodes.csv").exists()]
    if fresh:
        parts += ["## Re-scored on fields nobody looked at", ""]
    for folder in fresh:
        parts += [fresh_fields_section(base, folder), ""]
    if curves:
        plots.learning_curves(curves, base / "learning_curves.png")
        parts += ["![learning curves of every seed](learning_curves.png)", ""]
    swarm_methods = swarm_methods or {}
    if swarm_methods:
        parts += ["## Swarms: one policy for every UAV", ""]
    for method, runs in swarm_methods.items():
        parts += [swarm_method_section(base, method, runs, Path(apf_folder).parent), ""]
    swarm_curves = {f"{m} seed {k}": r for m, runs in swarm_methods.items() for k, r in enumerate(runs)}
    if swarm_curves:
        plots.learning_curves(swarm_curves, base / "learning_curves_swarm.png")
        parts += ["![learning curves of every swarm seed](learning_curves_swarm.png)", ""]
    recipes, reference, fields = swarm_residual_recipes(base) if swarm_methods else ({}, 0, 0)
    if recipes:
        plots.recipe_seeds_plot(recipes, reference, SWARM_RESIDUAL_BAR, fields, base / "swarm_residual_recipes.png",
                                "the negotiated APF")
        past = sum(all(k >= SWARM_RESIDUAL_BAR for k in seeds) for seeds in recipes.values())
        parts += [f"The swarm residual recipes declared with one bar, on the same first {fields} swarm development "
                  f"fields at N = 8: every seed's safe successes beside the negotiated APF's {reference}. "
                  f"{past} of {len(recipes)} recipes have every seed at or past the dashed line (the rule also "
                  "asks for 58 successes a seed and more than 170 safe successes together; the paragraphs "
                  "above give each recipe's change and failure modes):", "",
                  "![swarm residual recipes on their development fields](swarm_residual_recipes.png)", ""]
    spread = {m: runs for m, runs in {**methods, **swarm_methods}.items()
              if runs and (m in swarm_methods or curves_of is None or m in curves_of)}
    if spread:
        plots.learning_curves_across_seeds(spread, base / "learning_curves_spread.png")
        parts += ["Every method's mean across its seeds, with the range across seeds shaded (the training "
                  "success rate is per UAV, on the training fields):", "",
                  "![learning curves, mean and range across seeds](learning_curves_spread.png)", ""]
    path = base / "README.md"
    path.write_text("\n".join(parts).rstrip() + "\n")
    return path


def seed_runs(base: Path, method: str) -> list[Path]:
    """The training runs ``<base>/<method>_seed*`` and ``<base>/replication/<method>_seed*`` that
    logged progress, by training seed."""
    return sorted((p for folder in (base, base / "replication") for p in folder.glob(f"{method}_seed*")
                   if (p / "logs" / "progress.csv").exists()), key=_seed_of_run)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("base", nargs="?", default="baselines/rl")
    parser.add_argument("--intro", default=None, help="a markdown file to open the page with")
    args = parser.parse_args(argv)
    base = Path(args.base)
    methods = {m: seed_runs(base, RUNS_OF.get(m, (m,))[0]) for m in METHODS
               if (base / f"{m}_test" / "episodes.csv").exists()}
    swarm = {m: seed_runs(base, m) for m in SWARM_METHODS
             if any((base / f"{m}_test_n{n}").is_dir() for n in SWARM_SIZES)}
    intro = Path(args.intro).read_text() if args.intro else (base / "INTRO.md").read_text()
    print(write_readme(base, methods=methods, intro=intro, curves_of=CURVES_OF, swarm_methods=swarm))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
