"""``make demo``: the APF baselines on a 20-field Monte Carlo and on seed 000's scenarios.

All episodes — 20 ``monte_carlo_5km`` fields (seed 0) per controller and one episode of each
seed 000 scenario (§3.1–3.5) per controller — run in one pool of two worker processes
(``evaluation.run_jobs``), the scenarios first (several of their episodes fly to the time
limit), so that the pool ends on the shorter Monte Carlo episodes.
Prints the Monte Carlo table and the scenario outcomes; ``episodes.csv`` and ``summary.md`` land
in ``results/demo/``.  A/B-APF are our re-implementations.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from tqdm import tqdm

from apf_marl import evaluation, report
from apf_marl.cli import terminal_table
from apf_marl.controllers import BASELINES, RE_IMPLEMENTED

CONTROLLERS = list(BASELINES)
SCENARIOS = ["crossing_3uav", "target_near_obstacle", "collinear", "local_min_single",
             "local_min_multi", "u_trap", "complex_u_clutter"]
MONTE_CARLO = "monte_carlo_5km"


def main(episodes: int = 20, workers: int = 2, out: str = "results/demo") -> None:
    t0 = time.perf_counter()
    root = Path(out)
    # the seed 000 scenarios first: several of their episodes fly to the time limit
    jobs = [evaluation.Job(c, s, 0, 0) for s in SCENARIOS for c in CONTROLLERS]
    jobs += [evaluation.Job(c, MONTE_CARLO, k, 0) for k in range(episodes) for c in CONTROLLERS]
    print(f"{len(SCENARIOS)} seed 000 scenarios + {MONTE_CARLO} {episodes} fields, x {len(CONTROLLERS)} "
          f"controllers, on {workers} workers ...", flush=True)
    with tqdm(total=len(jobs), unit="episode", desc="demo", file=sys.stderr) as bar:
        def progress(done: int, total: int) -> None:
            bar.n = done
            bar.refresh()

        rows = evaluation.run_jobs(jobs, workers=workers, progress=progress)

    by_scenario: dict[str, list[dict]] = {}
    for row in rows:
        by_scenario.setdefault(row["scenario"], []).append(row)
    for name, scen_rows in by_scenario.items():
        (root / name).mkdir(parents=True, exist_ok=True)
        evaluation.write_episodes(root / name / "episodes.csv", scen_rows)

    mc = by_scenario[MONTE_CARLO]
    summary = evaluation.summarize(mc)
    (root / MONTE_CARLO / "summary.md").write_text(report.summary_markdown(summary, MONTE_CARLO, episodes, 0))
    print(f"{MONTE_CARLO}, the first {episodes} development fields (seed 0; baselines/README.md has the test fields):")
    print(terminal_table(summary))
    print()
    print("seed 000 scenarios (one episode each, 100 ms latency):")
    print(f"{'scenario':<22}" + "".join(f"{c + ('*' if c in RE_IMPLEMENTED else ''):>22}" for c in CONTROLLERS))
    for scen in SCENARIOS:
        cells = []
        for r in by_scenario[scen]:  # run_jobs keeps job order: CONTROLLERS within a scenario
            outcome = ("safe" if r["safe_success"] else "success") if r["success"] else r["failure_mode"]
            cells.append(f"{outcome} {r['steps'] * 0.1:.0f}s")
        print(f"{scen:<22}" + "".join(f"{c:>22}" for c in cells), flush=True)
    print("safe: success keeping L_safe = 10 m throughout; success: reached the goal, came closer than L_safe;")
    print("otherwise the failure mode (docs/metrics.md)")
    print("* our re-implementations (seed 000 does not describe A-APF and B-APF; see docs/controllers)")
    print(f"demo wall time {time.perf_counter() - t0:.0f} s; episodes.csv and summaries in {root}/")


if __name__ == "__main__":
    main()
