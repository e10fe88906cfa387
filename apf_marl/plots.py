"""Plots of an evaluation: success rate and path length per controller, trajectories (``viz``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["learning_curves", "learning_curves_across_seeds", "recipe_seeds_plot", "summary_plots", "swarm_plot",
           "trajectory_plots"]


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def summary_plots(summary: list[dict[str, Any]], out: Path) -> None:
    """``success_rate.png`` (safe success beside success, 95 % Wilson CIs) and ``path_length.png``
    (95 % bootstrap CIs)."""
    plt = _plt()
    from apf_marl.controllers import display_name

    names = [display_name(s["controller"]) for s in summary]
    x = np.arange(len(summary))
    fig, ax = plt.subplots(figsize=(7, 4))
    for offset, key, label, color in ((-0.2, "safe_success", "safe success (L_safe kept)", "tab:green"),
                                      (0.2, "success", "success", "tab:blue")):
        mean = np.array([s[f"{key}_rate"] for s in summary]) * 100
        lo = np.array([s[f"{key}_ci_low"] for s in summary]) * 100
        hi = np.array([s[f"{key}_ci_high"] for s in summary]) * 100
        ax.bar(x + offset, mean, width=0.4, color=color, alpha=0.85, label=label)
        ax.errorbar(x + offset, mean, yerr=[np.maximum(mean - lo, 0), np.maximum(hi - mean, 0)], fmt="none",
                    ecolor="k", capsize=3)
    ax.set_xticks(x, names)
    ax.set_ylabel("episodes [%]")
    ax.set_ylim(0, 105)
    ax.set_title("safe success and success (95 % Wilson CI)")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "success_rate.png", dpi=100)
    plt.close(fig)
    for key, ylabel, fname, scale in (("path_length", "mean path length of successes [m]", "path_length.png", 1.0),):
        mean = np.array([s[f"{key}_mean"] for s in summary]) * scale
        lo = np.array([s[f"{key}_ci_low"] for s in summary]) * scale
        hi = np.array([s[f"{key}_ci_high"] for s in summary]) * scale
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.bar(x, mean, color="tab:blue", alpha=0.8)
        ax.errorbar(x, mean, yerr=[np.maximum(mean - lo, 0), np.maximum(hi - mean, 0)], fmt="none", ecolor="k",
                    capsize=4)
        ax.set_xticks(x, names)
        ax.set_ylabel(ylabel)
        ax.set_title(ylabel + " (95 % CI)")
        fig.tight_layout()
        fig.savefig(out / fname, dpi=100)
        plt.close(fig)


def swarm_plot(summary: list[dict[str, Any]], out: Path) -> Path:
    """``out`` (a PNG): safe success and agent-level success against the swarm size N, one line per
    controller (rows of ``summarize`` with an ``n_uavs`` key), with 95 % Wilson CIs."""
    plt = _plt()
    from apf_marl.controllers import display_name

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for name in dict.fromkeys(s["controller"] for s in summary):
        rows = sorted((s for s in summary if s["controller"] == name), key=lambda s: s["n_uavs"])
        n = np.array([s["n_uavs"] for s in rows])
        safe = np.array([s["safe_success_rate"] for s in rows]) * 100
        lo = np.array([s["safe_success_ci_low"] for s in rows]) * 100
        hi = np.array([s["safe_success_ci_high"] for s in rows]) * 100
        axes[0].errorbar(n, safe, yerr=[np.maximum(safe - lo, 0), np.maximum(hi - safe, 0)], marker="o", capsize=3,
                         label=display_name(name))
        axes[1].plot(n, [100 * s["agent_success_rate"] for s in rows], marker="o", label=display_name(name))
    axes[0].set_ylabel("episodes with every UAV safe at its goal [%]")
    axes[1].set_ylabel("UAVs that reached their goal [%]")
    sizes = sorted({s["n_uavs"] for s in summary})
    for ax in axes:
        ax.set_xlabel("UAVs per field (N)")
        ax.set_xscale("log", base=2)
        ax.set_xticks(sizes, [str(n) for n in sizes])
        ax.minorticks_off()
        ax.set_ylim(0, 105)
        ax.legend(fontsize=8)
    fig.suptitle("monte_carlo_5km_swarm, test fields")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return Path(out)


def learning_curves(runs: dict[str, Path], out: Path, window: int = 5) -> Path:
    """``out`` (a PNG): mean episode return and success rate per agent-step for each run.

    ``runs`` maps a label to a run folder of ``apf-marl train`` (its ``logs/progress.csv``, the
    rollout statistics SB3 logs over its last 100 episodes); curves are smoothed over ``window``
    logged points.
    """
    import csv

    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for label, folder in runs.items():
        with (Path(folder) / "logs" / "progress.csv").open(newline="") as f:
            rows = [r for r in csv.DictReader(f) if r.get("rollout/ep_rew_mean")]
        if not rows:
            continue
        steps = np.array([float(r["time/total_timesteps"]) for r in rows])
        for ax, key in zip(axes, ("rollout/ep_rew_mean", "rollout/success_rate")):
            y = np.array([float(r[key]) if r.get(key) else np.nan for r in rows])
            k = min(window, len(y))
            smooth = np.convolve(np.nan_to_num(y), np.ones(k) / k, mode="valid")
            ax.plot(steps[k - 1:], smooth * (100.0 if "success" in key else 1.0), label=label)
    axes[0].set_ylabel("mean episode return (last 100 episodes)")
    axes[1].set_ylabel("training success rate [%] (last 100 episodes)")
    for ax in axes:
        ax.set_xlabel("agent-steps")
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def recipe_seeds_plot(recipes: dict[str, list[int]], reference: int, bar: int, fields: int, out: Path,
                      reference_label: str = "base controller") -> Path:
    """``out`` (a PNG): one row per recipe, one dot per training seed at its safe successes of
    ``fields`` missions, beside the reference controller's count (a solid line) and the count a
    seed had to reach (a dashed line)."""
    plt = _plt()
    names = list(recipes)
    fig, ax = plt.subplots(figsize=(8, 0.38 * len(names) + 1.4))
    for row, name in enumerate(names):
        seeds = recipes[name]
        ax.scatter(seeds, [row] * len(seeds), color="tab:blue", zorder=3)
    ax.axvline(reference, color="black", lw=1.2, label=f"{reference_label} ({reference})")
    ax.axvline(bar, color="tab:red", lw=1.0, ls="--", label=f"a seed's bar ({bar})")
    ax.set_yticks(range(len(names)), names, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, fields)
    ax.set_xlabel(f"safe successes of {fields} missions, one dot per training seed")
    ax.grid(axis="x", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def _curve(folder: Path, key: str) -> tuple[np.ndarray, np.ndarray]:
    """Agent-steps and one logged column of a training run's ``logs/progress.csv``."""
    import csv

    with (Path(folder) / "logs" / "progress.csv").open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get(key)]
    return (np.array([float(r["time/total_timesteps"]) for r in rows]), np.array([float(r[key]) for r in rows]))


def learning_curves_across_seeds(methods: dict[str, list[Path]], out: Path, points: int = 200) -> Path:
    """``out`` (a PNG): per method, the mean over its seeds of the training success rate and the
    mean episode return (SB3's rollout statistics, last 100 episodes) against agent-steps, with the
    range across seeds shaded; each seed's curve is interpolated onto a common grid of ``points``
    steps up to the shortest seed's last logged step."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for name, runs in methods.items():
        for ax, key, scale in zip(axes, ("rollout/ep_rew_mean", "rollout/success_rate"), (1.0, 100.0)):
            curves = [_curve(r, key) for r in runs]
            curves = [(x, y) for x, y in curves if len(x) > 1]
            if not curves:
                continue
            grid = np.linspace(max(x[0] for x, _ in curves), min(x[-1] for x, _ in curves), points)
            ys = np.stack([np.interp(grid, x, y) for x, y in curves]) * scale
            line, = ax.plot(grid, ys.mean(axis=0), label=f"{name} ({len(curves)} seeds)")
            ax.fill_between(grid, ys.min(axis=0), ys.max(axis=0), color=line.get_color(), alpha=0.2)
    axes[0].set_ylabel("mean episode return (last 100 episodes)")
    axes[1].set_ylabel("training success rate [%] (last 100 episodes)")
    for ax in axes:
        ax.set_xlabel("agent-steps")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("mean across seeds, range shaded")
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def trajectory_plots(controllers: list[str], scenario: Any, seed: int, episodes: int, out: Path,
                     max_steps: int | None = None, first_episode: int = 0) -> None:
    """``trajectories_top.png`` and ``trajectories_3d.png``: the first episodes of each controller
    (from ``first_episode`` on)."""
    if episodes <= 0:
        return
    import apf_marl
    from apf_marl import policies
    from apf_marl.evaluation import episode_seed
    from apf_marl.rollout import run_episode
    from apf_marl.controllers import display_name
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401

    plt = _plt()
    fig_top, axes = plt.subplots(1, episodes, figsize=(5 * episodes, 5), squeeze=False)
    fig_3d = plt.figure(figsize=(5 * episodes, 5))
    colors = plt.cm.tab10(np.arange(len(controllers)) % 10)
    for k in range(episodes):
        ax = axes[0, k]
        ax3 = fig_3d.add_subplot(1, episodes, k + 1, projection="3d")
        for c, name in enumerate(controllers):
            env = apf_marl.parallel_env(scenario, **({} if max_steps is None else {"max_steps": max_steps}))
            ep = run_episode(env, policies.make(name, env), seed=episode_seed(seed, first_episode + k))
            if c == 0:
                _draw_obstacles_top(ax, env.field_obstacles)
                ax.plot(*ep.starts[:, :2].T, "ko", ms=4)
                ax.plot(*ep.goals[:, :2].T, "k*", ms=8)
            for i in range(len(ep.agents)):
                p = ep.positions[:, i]
                ax.plot(p[:, 0], p[:, 1], color=colors[c], lw=1.2, label=display_name(name) if i == 0 else None)
                ax3.plot(p[:, 0], p[:, 1], p[:, 2], color=colors[c], lw=1.0)
        ax.set_aspect("equal")
        ax.set_title(f"episode {first_episode + k} (from above)")
        ax3.set_title(f"episode {first_episode + k}")
        if k == 0:
            ax.legend(fontsize=8)
    fig_top.tight_layout()
    fig_top.savefig(out / "trajectories_top.png", dpi=90)
    fig_3d.savefig(out / "trajectories_3d.png", dpi=90)
    plt.close(fig_top)
    plt.close(fig_3d)


def _draw_obstacles_top(ax: Any, specs: list[Any]) -> None:
    import matplotlib.patches as mpatches

    from apf_marl.world.geometry import rotate_z
    from apf_marl.world.obstacles import u_shape_boxes

    for s in specs:
        if s.type == "cylinder":
            ax.add_patch(mpatches.Circle(s.center, s.radius, color="0.6"))
            continue
        if s.type == "box":
            centers, halves = np.zeros((1, 3)), np.array([s.size]) / 2
            origin = np.array(s.center[:2])
        else:
            centers, halves = u_shape_boxes(s.width, s.depth, s.thickness, 1.0)
            origin = np.array(s.center)
        for c, h in zip(rotate_z(centers, np.float64(s.yaw)), halves):
            corners = np.array([[-h[0], -h[1], 0], [h[0], -h[1], 0], [h[0], h[1], 0], [-h[0], h[1], 0]])
            xy = rotate_z(corners, np.float64(s.yaw))[:, :2] + c[:2] + origin
            ax.add_patch(mpatches.Polygon(xy, color="0.45"))
