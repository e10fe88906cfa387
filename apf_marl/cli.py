"""``apf-marl``: evaluate controllers, list scenarios, render a replay.

    apf-marl eval --controllers t_apf,negotiated_apf,a_apf,b_apf --scenario monte_carlo_5km \\
                  --episodes 300 --split test --workers 2 --out results/ [--resume]
    apf-marl eval --controllers t_apf,negotiated_apf --scenario monte_carlo_5km_swarm \\
                  --set generator.n_uavs=16 --set link.drop=0.2 --episodes 100 --out results/swarm16
    apf-marl train --scenario monte_carlo_5km --residual negotiated_apf --timesteps 200000 --out runs/res
    apf-marl eval --controllers negotiated_apf,residual:runs/res/model.zip --scenario monte_carlo_5km ...
    apf-marl scenarios
    apf-marl render --scenario u_trap --controller negotiated_apf --out u_trap.gif

Bad input (unknown controller or scenario, episodes <= 0, an unwritable --out, a malformed
scenario file) prints one line and exits with status 2.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

__all__ = ["main"]

from apf_marl.controllers import display_name as _label
from apf_marl.metrics import FAILURE_MODES


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {value}")
    return value


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, got {value}")
    return value


def _controller_names() -> list[str]:
    from apf_marl import controllers

    return list(controllers.BASELINES)


def _parser() -> argparse.ArgumentParser:
    from apf_marl.training.config import ALGORITHMS

    p = argparse.ArgumentParser(prog="apf-marl", description="3D UAV collision-avoidance benchmark")
    sub = p.add_subparsers(dest="command", required=True)
    ev = sub.add_parser("eval", help="score controllers on a scenario's fields")
    ev.add_argument("--controllers", required=True,
                    help=f"comma-separated: {', '.join(_controller_names())}, ppo:PATH or residual:PATH; "
                         "NAME[key=value,...] overrides parameters (ablations); a trained policy takes "
                         "[channels=...], [ensemble=PATH+PATH] and [deterministic=false] (sampled actions)")
    ev.add_argument("--scenario", required=True, help="a bundled scenario name or a scenario file")
    ev.add_argument("--episodes", type=_positive_int, default=20)
    ev.add_argument("--first-episode", type=_non_negative_int, default=0,
                    help="fly episodes K … K+episodes−1 (the same fields as in a longer run; default 0)")
    seed = ev.add_mutually_exclusive_group()
    seed.add_argument("--seed", type=_non_negative_int, default=None, help="master seed of the fields (default 0)")
    seed.add_argument("--split", choices=["development", "test"], default=None,
                      help="the development fields (--seed 0, for tuning) or the frozen test fields (--seed 1000)")
    ev.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                    help="override a scenario value: dotted key, YAML value (e.g. generator.n_uavs=16); repeatable")
    ev.add_argument("--workers", type=_positive_int, default=1)
    ev.add_argument("--out", required=True, help="output folder (episodes.csv, summary.*, plots)")
    ev.add_argument("--resume", action="store_true", help="complete an interrupted run in --out")
    ev.add_argument("--max-steps", type=_positive_int, default=None, help="override the scenario's max_steps")
    ev.add_argument("--executor", default="local", choices=["local", "ray"],
                    help="where episodes run (ray: the ray extra)")
    ev.add_argument("--no-plots", action="store_true")
    ev.add_argument("--trajectories", type=_non_negative_int, default=3, help="episodes to plot")
    tr = sub.add_parser("train", help="train a PPO or residual-PPO policy with Stable-Baselines3")
    tr.add_argument("--config", default=None, help="a training config file (configs/*.yaml); flags override it")
    tr.add_argument("--algo", default=None, choices=list(ALGORITHMS),
                    help="ppo, or recurrent_ppo (sb3-contrib: an LSTM policy)")
    tr.add_argument("--scenario", default=None, help="a bundled scenario name or a scenario file")
    tr.add_argument("--residual", default=None, help="base controller of residual RL, e.g. negotiated_apf")
    tr.add_argument("--alpha", type=float, default=None, help="residual scale of clip(base + alpha * r)")
    tr.add_argument("--timesteps", type=_positive_int, default=None)
    tr.add_argument("--seed", type=_non_negative_int, default=None)
    tr.add_argument("--n-envs", type=_positive_int, default=None)
    tr.add_argument("--max-steps", type=_positive_int, default=None, help="override the scenario's max_steps")
    tr.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                    help="patch the training scenario, e.g. --set rewards.time=-0.05 (repeatable; added to "
                         "the config's scenario_overrides)")
    tr.add_argument("--out", required=True, help="run folder (model.zip, train_config.yaml, checkpoints/, logs/)")
    tr.add_argument("--resume", action="store_true", help="continue from the newest checkpoint in --out")
    tr.add_argument("--init-from", default=None, metavar="MODEL",
                    help="start from this model's policy weights (a curriculum's next stage; same inputs and "
                         "network), recorded in --out/init_from.json")
    tr.add_argument("--no-progress", action="store_true")
    se = sub.add_parser("select", help="keep a training run's checkpoint with the most safe successes on "
                                       "development fields (docs/training.md)")
    se.add_argument("--run", required=True, help="a run folder of `apf-marl train` (model.zip, checkpoints/)")
    se.add_argument("--development", required=True, nargs="+", metavar="EVAL_DIR",
                    help="folder(s) of `apf-marl eval --split development` holding every candidate")
    se.add_argument("--out", required=True, help="folder for the chosen model.zip, train_config.yaml, selection.json")
    se.add_argument("--checkpoints-only", action="store_true",
                    help="choose among checkpoints/ only, leaving the final model.zip out")
    sub.add_parser("scenarios", help="list the bundled scenarios")
    rd = sub.add_parser("render", help="record a replay: a GIF, or an interactive 3D HTML page")
    rd.add_argument("--scenario", required=True)
    rd.add_argument("--controller", required=True,
                    help="a controller spec; with --format html a comma-separated list, flown on the same field")
    rd.add_argument("--out", required=True)
    rd.add_argument("--format", choices=["gif", "html"], default=None,
                    help="gif (matplotlib frames) or html (plotly, one self-contained file); default: from --out")
    rd.add_argument("--seed", type=_non_negative_int, default=0)
    rd.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                    help="override a scenario value: dotted key, YAML value; repeatable")
    rd.add_argument("--every", type=_positive_int, default=20, help="render every k-th step")
    rd.add_argument("--max-steps", type=_positive_int, default=3000)
    return p


def _check_out(parser: argparse.ArgumentParser, out: str, is_dir: bool = True) -> Path:
    path = Path(out)
    folder = path if is_dir else path.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / ".apf-marl-write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as e:
        parser.error(f"--out {out!r} is not writable: {e.strerror or e}")
    return path


def parse_overrides(items: list[str]) -> dict[str, Any]:
    """``["generator.n_uavs=16", "link.drop=0.2"]`` → ``{"generator": {"n_uavs": 16}, "link": {"drop": 0.2}}``.

    Each value is read as YAML (``16`` an int, ``0.2`` a float, ``[1, 2]`` a list, ``null``);
    raises ValueError naming the item that is not ``KEY=VALUE``.
    """
    import yaml

    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        parts = key.strip().split(".")
        if not sep or not all(parts):
            raise ValueError(f"--set {item!r}: expected KEY=VALUE with a dotted KEY, e.g. generator.n_uavs=16")
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError:
            raise ValueError(f"--set {key}: the value {text!r} is not valid YAML") from None
        node = out
        for part in parts[:-1]:
            child = node.setdefault(part, {})
            if not isinstance(child, dict):
                raise ValueError(f"--set {key}: {part} is set to a value and used as a section")
            node = child
        node[parts[-1]] = value
    return out


def _load_scenario(parser: argparse.ArgumentParser, name: str, overrides: list[str] | None = None) -> Any:
    from apf_marl import scenarios

    try:
        return scenarios.load(name, **parse_overrides(overrides or []))
    except ValueError as e:
        parser.error(" ".join(str(e).split()))


def terminal_table(summary: list[dict[str, Any]]) -> str:
    """The results table ``apf-marl eval`` and ``make demo`` print: one line per controller."""
    head = (f"{'controller':<26}{'episodes':>9}{'safe success %':>15}{'95 % CI':>15}{'success %':>11}"
            f"{'95 % CI':>15}{'path length [m]':>17}{'mission wall [s]':>18}")
    lines = [head]
    for s in summary:
        safe_ci = f"[{100 * s['safe_success_ci_low']:.1f}, {100 * s['safe_success_ci_high']:.1f}]"
        ci = f"[{100 * s['success_ci_low']:.1f}, {100 * s['success_ci_high']:.1f}]"
        lines.append(f"{_label(s['controller']):<26}{s['episodes']:>9}"
                     f"{100 * s['safe_success_rate']:>15.1f}{safe_ci:>15}{100 * s['success_rate']:>11.1f}{ci:>15}"
                     f"{s['path_length_mean']:>17.1f}{s['wall_time_mean']:>18.2f}")
    modes = [m for m in FAILURE_MODES[1:] if any(s[f"failures_{m}"] for s in summary)]
    if modes:
        lines.append("failure modes: " + "; ".join(
            f"{_label(s['controller'])}: " + ", ".join(f"{m} {s[f'failures_{m}']}" for m in modes if s[f"failures_{m}"])
            for s in summary if any(s[f"failures_{m}"] for m in modes)))
    return "\n".join(lines)


def _eval(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from apf_marl import controllers, evaluation, policies, report

    names = controllers.split_list(args.controllers)
    if not names:
        parser.error(f"--controllers: give at least one; allowed: {', '.join(controllers.names())}")
    for name in names:
        try:
            policies.validate(name)
        except controllers.ControllerError as e:
            parser.error(f"--controllers: {e}")
    scenario = _load_scenario(parser, args.scenario, args.overrides)
    from apf_marl import scenarios as _scenarios

    if args.overrides:  # the workers get the validated scenario itself
        source: Any = _scenarios.dump(scenario)
    else:
        source = args.scenario if Path(args.scenario).is_file() else scenario.name
    seed = evaluation.SPLITS[args.split] if args.split else (args.seed if args.seed is not None else 0)
    args.seed = seed
    out = _check_out(parser, args.out)
    try:
        from tqdm import tqdm

        bar = tqdm(total=len(names) * args.episodes, unit="episode", desc=f"eval {scenario.name}", file=sys.stderr)
    except ImportError:  # pragma: no cover
        bar = None

    def progress(done: int, total: int) -> None:
        if bar is not None:
            bar.n = done
            bar.refresh()

    t0 = time.perf_counter()
    try:
        rows = evaluation.evaluate(names, source, args.episodes, seed=args.seed, workers=args.workers, out=out,
                                   resume=args.resume, max_steps=args.max_steps, progress=progress,
                                   executor=args.executor, first_episode=args.first_episode)
    except ValueError as e:
        if bar is not None:
            bar.close()
        parser.error(str(e))
    except evaluation.RunLocked as e:
        if bar is not None:
            bar.close()
        print(f"apf-marl eval: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # a full disk, an unwritable file: the rows written so far are intact
        if bar is not None:
            bar.close()
        print(f"apf-marl eval: cannot write the results ({e}); the finished episodes in "
              f"{out / 'episodes.csv'} are kept (--resume continues)", file=sys.stderr)
        return 1
    except RuntimeError as e:  # an episode failed or a worker died: not the user's input
        if bar is not None:
            bar.close()
        print(f"apf-marl eval: {e}; the finished episodes are in {out / 'episodes.csv'} (--resume continues)",
              file=sys.stderr)
        return 1
    if bar is not None:
        bar.close()
    if args.resume:  # the folder's summary covers every controller it holds, not only this call's
        rows = _folder_rows(out, args.seed, range(args.first_episode, args.first_episode + args.episodes), rows)
    summary = evaluation.summarize(rows)
    _write_summary(out, summary)
    (out / "summary.md").write_text(report.summary_markdown(summary, scenario.name, args.episodes, args.seed,
                                                                   args.first_episode))
    print(terminal_table(summary))
    wall = time.perf_counter() - t0
    print(f"wall time {wall:.1f} s on {args.workers} worker(s); results in {out}/")
    _write_run(out, args, wall)
    if not args.no_plots:
        try:
            from apf_marl import plots

            plots.summary_plots(summary, out)
            plots.trajectory_plots(names, source, args.seed, args.trajectories, out, args.max_steps,
                                   args.first_episode)
        except ImportError:
            print("plots skipped: matplotlib is not installed (pip install 'apf-marl[viz]')", file=sys.stderr)
    return 0


def _folder_rows(out: Path, seed: int, fields: range, rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Every row of ``out/episodes.csv`` on this run's fields (same seed, episodes in ``fields``): the
    controllers an earlier call put in the folder first, in the order they appear there."""
    from apf_marl import evaluation

    mine = {r["controller"] for r in rows}
    earlier = [r for r in evaluation.read_episodes(out / "episodes.csv")
               if r["controller"] not in mine and int(r["seed"]) == seed and int(r["episode"]) in fields]
    return earlier + rows


def _command_line(args: argparse.Namespace) -> str:
    """The invocation as a shell line (``apf-marl eval --controllers ...``), for the records it writes."""
    import shlex

    return "apf-marl " + " ".join(shlex.quote(a) for a in (args.argv or []))


def _write_run(out: Path, args: argparse.Namespace, wall: float) -> None:
    """``run.json``: the command that wrote this folder and its wall time (for baselines/README.md);
    with ``--resume`` the wall time adds to the earlier invocations' (the folder's total)."""
    import json

    command = _command_line(args)
    path = out / "run.json"
    if args.resume and path.exists():
        try:
            wall += float(json.loads(path.read_text()).get("wall_time_s", 0.0))
        except (ValueError, TypeError, AttributeError):
            pass  # an unreadable run.json: this invocation's time only
    path.write_text(json.dumps({"command": command, "wall_time_s": round(wall, 3),
                                              "workers": args.workers, "episodes": args.episodes,
                                              "first_episode": args.first_episode, "seed": args.seed,
                                              "resumed": bool(args.resume)}, indent=1) + "\n")


def _write_summary(out: Path, summary: list[dict[str, Any]]) -> None:
    import csv

    keys = list(summary[0]) if summary else []
    with (out / "summary.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for s in summary:
            w.writerow(s)


def _select(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from apf_marl import selection

    try:
        chosen = selection.select_checkpoint(Path(args.run), [Path(d) for d in args.development],
                                             checkpoints_only=args.checkpoints_only)
    except (FileNotFoundError, ValueError) as e:
        parser.error(str(e))
    out = _check_out(parser, args.out)
    selection.write_selection(chosen, out, command=_command_line(args))
    for steps, count in chosen.safe_successes.items():
        mark = "  <- chosen" if steps == chosen.chosen_steps else ""
        print(f"{steps:>10} agent-steps: {count}/{chosen.fields} safe successes{mark}")
    print(f"model in {out / 'model.zip'} ({chosen.chosen})")
    return 0


def _render(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    import apf_marl
    from apf_marl import controllers, policies
    from apf_marl.controllers import ControllerError

    scenario = _load_scenario(parser, args.scenario, args.overrides)
    fmt = args.format or ("html" if args.out.endswith(".html") else "gif")
    names = controllers.split_list(args.controller) if fmt == "html" else [args.controller]
    for name in names:
        try:
            policies.validate(name)
        except ControllerError as e:
            parser.error(f"--controller: {e}")
    out = _check_out(parser, args.out, is_dir=False)
    if fmt == "html":
        try:
            from apf_marl.replay import html_replay
            import plotly  # noqa: F401
        except ImportError:
            parser.error("render --format html needs plotly: pip install 'apf-marl[viz]'")
        html_replay(scenario, names, seed=args.seed, out=out, max_steps=args.max_steps)
        print(f"3D replay of {', '.join(names)} on seed {args.seed} written to {out}")
        return 0
    try:
        import imageio.v2 as imageio
    except ImportError:
        parser.error("render needs imageio and matplotlib: pip install 'apf-marl[viz]'")
    env = apf_marl.parallel_env(scenario, render_mode="rgb_array")
    ctrl = policies.make(args.controller, env)
    obs, _ = env.reset(seed=args.seed)
    ctrl.reset(seed=args.seed)
    frames = [env.render()]
    steps = 0
    while env.agents and steps < args.max_steps:
        obs, *_ = env.step(ctrl.act({a: obs[a] for a in env.agents}))
        steps += 1
        if steps % args.every == 0 or not env.agents:
            frames.append(env.render())
    env.close()
    imageio.mimsave(out, frames, duration=0.1, loop=0)
    print(f"{len(frames)} frames of {steps} steps written to {out}")
    return 0


def _train(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    from apf_marl import controllers

    try:
        from apf_marl.training.config import TrainConfig, TrainConfigError
        import stable_baselines3  # noqa: F401
    except ImportError:
        parser.error("train needs the rl extra: pip install 'apf-marl[rl]'")
    overrides = {"algo": args.algo, "scenario": args.scenario, "residual": args.residual, "alpha": args.alpha,
                 "timesteps": args.timesteps, "seed": args.seed, "n_envs": args.n_envs, "max_steps": args.max_steps}
    try:
        if args.config is not None:
            config = TrainConfig.from_file(args.config, **overrides)
        else:
            config = TrainConfig.parse({k: v for k, v in overrides.items() if v is not None}, "train")
        if args.overrides:
            from apf_marl import scenarios

            patch = scenarios.merge(config.scenario_overrides, parse_overrides(args.overrides))
            config = TrainConfig.parse({**config.model_dump(), "scenario_overrides": patch}, "--set")
        config.training_scenario()
    except ValueError as e:  # TrainConfigError, and --set items that are not KEY=VALUE
        parser.error(" ".join(str(e).split()))
    if config.residual is not None and config.residual not in controllers.names():
        allowed = ", ".join(controllers.names())
        parser.error(f"--residual: unknown base controller {config.residual!r}; allowed: {allowed}")
    out = _check_out(parser, args.out)
    from apf_marl.training.trainer import train

    t0 = time.perf_counter()
    try:
        path = train(config, out, resume=args.resume, progress=not args.no_progress, init_from=args.init_from)
    except TrainConfigError as e:
        parser.error(str(e))
    wall = time.perf_counter() - t0
    print(f"trained {config.timesteps} steps in {wall:.1f} s; model in {path}")
    kind = "residual" if config.residual else "ppo"  # the prefix of LearnedPolicy, whichever algorithm
    print(f"evaluate: apf-marl eval --controllers {config.residual or 'negotiated_apf'},{kind}:{path} "
          f"--scenario {config.scenario} --episodes 20 --out {out}/eval")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    if args.command == "scenarios":
        from apf_marl import scenarios

        for name in scenarios.names():
            s = scenarios.load(name)
            desc = " ".join(s.description.split())
            print(f"{name:<22} {desc[:100]}")
        return 0
    if args.command == "eval":
        return _eval(args, parser)
    if args.command == "train":
        return _train(args, parser)
    if args.command == "select":
        return _select(args, parser)
    return _render(args, parser)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
