"""``make demo``: the four APF baselines on a 20-field Monte Carlo and on seed 000's scenarios.

Runs ``apf_marl.evaluation`` on two worker processes: 20 ``monte_carlo_5km`` fields (seed 0)
per controller, then one episode of each seed 000 scenario (§3.1–3.5) per controller, and
prints both tables.  Results land in ``results/demo/``.  A/B-APF are our re-implementations.
"""

from __future__ import annotations

import time
from pathlib import Path

from apf_marl import evaluation
from apf_marl.cli import _markdown, _table

CONTROLLERS = ["t_apf", "negotiated_apf", "a_apf", "b_apf"]
SCENARIOS = ["crossing_3uav", "target_near_obstacle", "collinear", "local_min_single",
             "local_min_multi", "u_trap", "complex_u_clutter"]


def main(episodes: int = 20, workers: int = 2, out: str = "results/demo") -> None:
    t0 = time.perf_counter()
    root = Path(out)
    print(f"monte_carlo_5km: {episodes} fields x {len(CONTROLLERS)} controllers on {workers} workers ...", flush=True)
    rows = evaluation.evaluate(CONTROLLERS, "monte_carlo_5km", episodes, seed=0, workers=workers, out=root / "monte_carlo_5km")
    summary = evaluation.summarize(rows)
    (root / "monte_carlo_5km" / "summary.md").write_text(_markdown(summary, "monte_carlo_5km", episodes, 0))
    print(_table(summary))
    print()
    print(f"seed 000 scenarios (one episode each, 100 ms latency):")
    print(f"{'scenario':<22}" + "".join(f"{c + ('*' if c in ('a_apf', 'b_apf') else ''):>16}" for c in CONTROLLERS))
    for scen in SCENARIOS:
        res = evaluation.evaluate(CONTROLLERS, scen, 1, seed=0, workers=workers, out=root / scen)
        cells = []
        for r in res:
            outcome = "success" if r["success"] else ("collision" if r["collisions"] else "stuck")
            cells.append(f"{outcome} {r['steps'] * 0.1:.0f}s")
        print(f"{scen:<22}" + "".join(f"{c:>16}" for c in cells), flush=True)
    print("* our re-implementations (seed 000 does not describe A-APF and B-APF; see docs/controllers)")
    print(f"demo wall time {time.perf_counter() - t0:.0f} s; episodes.csv and summaries in {root}/")


if __name__ == "__main__":
    main()
