"""Monte Carlo evaluation: every controller scored by the same metrics on the same fields.

``evaluate(controllers, scenario, episodes, seed, workers)`` runs controller × episode jobs in
worker processes.  Episode k of a run with seed s resets the env with ``episode_seed(s, k)``, so
every controller meets the same field, and the results do not depend on the number of workers.
Rows stream to ``episodes.csv`` as they finish (an interrupted run loses only the episodes in
flight; ``resume=True`` completes it without duplicates); at the end the file is rewritten in
(controller, episode) order.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import os
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from apf_marl.metrics import FAILURE_MODES, EpisodeMetrics
from apf_marl.statistics import bootstrap_interval, wilson_interval

__all__ = [
    "COLUMNS",
    "RunLocked",
    "WorkerLost",
    "SPLITS",
    "TIMING_COLUMNS",
    "episode_seed",
    "evaluate",
    "Job",
    "read_episodes",
    "run_jobs",
    "write_episodes",
    "summarize",
    "wilson_interval",
    "bootstrap_interval",
]

JOB_COLUMNS = {"controller": "str", "scenario": "str", "episode": "int", "seed": "int", "category": "str"}
"""The columns that say which episode a row is, before the metrics (with their types)."""
COLUMNS = [*JOB_COLUMNS, *(f.name for f in dataclasses.fields(EpisodeMetrics))]
"""episodes.csv's header: the job columns, then one per :class:`~apf_marl.metrics.EpisodeMetrics` field."""
TIMING_COLUMNS = ("act_time", "wall_time")

SPLITS = {"development": 0, "test": 1000}
"""Master seeds of the two field sets of a generated scenario (docs/scenarios.md): the
development fields (episode k resets with ``episode_seed(0, k)``) are the only ones any
controller or policy is tuned on; the test fields (``episode_seed(1000, k)``) are scored only."""


def episode_seed(seed: int, episode: int) -> int:
    """The reset seed of episode ``episode`` of a run seeded ``seed`` (independent streams)."""
    return int(np.random.SeedSequence([seed, episode]).generate_state(1, dtype=np.uint32)[0])


@dataclass(frozen=True)
class Job:
    controller: str
    scenario: Any  # a name, a path or a dict: picklable
    episode: int
    seed: int
    max_steps: int | None = None


def run_job(job: Job) -> dict[str, Any]:
    """Fly one controller × episode and return its episodes.csv row (runs in a worker)."""
    import apf_marl
    from apf_marl import metrics, policies
    from apf_marl.rollout import run_episode

    limit = {} if job.max_steps is None else {"max_steps": job.max_steps}
    env = apf_marl.parallel_env(job.scenario, **limit)
    ctrl = policies.make(job.controller, env)
    ep = run_episode(env, ctrl, seed=episode_seed(job.seed, job.episode))
    row = {"controller": job.controller, "scenario": env.scenario.name, "episode": job.episode, "seed": job.seed,
           "category": env.field_category}
    row.update(metrics.episode_metrics(ep).row())
    return row


def _read_rows(path: Path) -> list[dict[str, str]]:
    if not path.exists():
        return []
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        header = [k for k in COLUMNS if k in (reader.fieldnames or ())]
        if "controller" not in header:
            return []
        # a row cut short by a kill mid-write has empty trailing cells: drop it, it will rerun;
        # a metric added after the file was written is missing from its header: read as nan
        rows = [r for r in reader if all(r.get(k) not in (None, "") for k in header)]
    added = [k for k in COLUMNS if k not in header]
    for r in rows:
        r.update(dict.fromkeys(added, "nan"))
    return rows


def _fmt(value: Any) -> str:
    """Exact, numpy-free text of a cell (floats round-trip through repr)."""
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return str(value)


def evaluate(
    controllers: Iterable[str],
    scenario: Any,
    episodes: int,
    seed: int = 0,
    workers: int = 1,
    out: str | Path | None = None,
    resume: bool = False,
    max_steps: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    executor: str = "local",
    first_episode: int = 0,
) -> list[dict[str, Any]]:
    """Run every controller on ``episodes`` fields of ``scenario``, episodes ``first_episode`` …
    ``first_episode + episodes − 1``; return the rows (sorted). Episode k is the same field in every
    run of a seed, so ``first_episode=200, episodes=160`` flies fields 200–359 of a 360-field run.

    ``out``: a folder for ``episodes.csv`` (streamed, resumable).  ``progress(done, total)`` is
    called after each finished episode.  ``executor``: ``"local"`` (processes on this machine)
    or ``"ray"`` (Ray tasks; the ``ray`` extra).
    """
    from apf_marl import policies

    names = list(controllers)
    if not names:
        raise ValueError("controllers: give at least one controller")
    for c in names:
        policies.validate(c)  # ControllerError is a ValueError naming the allowed forms
    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes <= 0:
        raise ValueError(f"episodes must be a positive integer, got {episodes!r}")
    if isinstance(first_episode, bool) or not isinstance(first_episode, int) or first_episode < 0:
        raise ValueError(f"first_episode must be a non-negative integer, got {first_episode!r}")
    _check_executor(executor)  # before any file is touched
    # episode-major, so that a partial run holds comparable episodes of every controller
    fields = range(first_episode, first_episode + episodes)
    jobs = [Job(c, scenario, k, seed, max_steps) for k in fields for c in names]
    path = Path(out) / "episodes.csv" if out is not None else None
    done: dict[tuple[str, int], dict[str, Any]] = {}
    others: list[dict[str, Any]] = []  # rows of the folder that are not this run's: kept as they are
    lock = None
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        lock = _lock(path.parent)
        if resume:
            kept = _read_rows(path)
            for r in kept:
                if int(r["seed"]) == seed and r["controller"] in names and int(r["episode"]) in fields:
                    done[(r["controller"], int(r["episode"]))] = r
                else:
                    others.append(r)
            _write_rows(path, kept)  # drop a row cut short by a kill before appending after it
        elif path.exists():
            path.unlink()
    todo = [j for j in jobs if (j.controller, j.episode) not in done]
    writer_file = None
    writer = None
    if path is not None:
        fresh = not path.exists() or path.stat().st_size == 0
        writer_file = path.open("a", newline="")
        writer = csv.DictWriter(writer_file, fieldnames=COLUMNS)
        if fresh:
            writer.writeheader()
            writer_file.flush()
    results: dict[tuple[str, int], dict[str, Any]] = dict(done)
    total = len(jobs)

    def stream(row: dict[str, Any]) -> None:
        results[(row["controller"], row["episode"])] = row
        if writer is not None:
            writer.writerow({k: _fmt(row[k]) for k in COLUMNS})
            writer_file.flush()
            os.fsync(writer_file.fileno())
        if progress is not None:
            progress(len(results), total)

    try:
        if progress is not None:
            progress(len(results), total)
        run_jobs(todo, workers, executor, on_row=stream)
    finally:
        if writer_file is not None:
            writer_file.close()
        if lock is not None:
            lock.close()
    order = {c: i for i, c in enumerate(names)}
    rows = sorted(results.values(), key=lambda r: (order[r["controller"]], int(r["episode"])))
    rows = [_typed(r) for r in rows]
    if path is not None:
        _write_rows(path, [_typed(r) for r in others] + rows)  # a resume with other controllers loses nothing
    return rows


class RunLocked(RuntimeError):
    """Another run is writing to the same output folder."""


def _lock(folder: Path) -> Any:
    """Hold ``folder/.lock`` for this run (an exclusive POSIX record lock, ``lockf``: it belongs to
    this process alone — forked workers do not inherit it, unlike ``flock``'s — and is released
    when the run ends or dies); raise :class:`RunLocked` naming the run that holds it."""
    import fcntl
    import sys
    import time

    handle = (folder / ".lock").open("a+")
    try:
        fcntl.lockf(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.seek(0)
        holder = handle.read().strip() or "another process"
        handle.close()
        raise RunLocked(f"{folder}: another run is writing here ({holder}); wait for it or give another --out") \
            from None
    handle.seek(0)
    handle.truncate()
    handle.write(f"pid {os.getpid()}, started {time.strftime('%Y-%m-%d %H:%M:%S')}: {' '.join(sys.argv)}\n")
    handle.flush()
    return handle


def run_jobs(
    jobs: list[Job],
    workers: int = 1,
    executor: str = "local",
    progress: Callable[[int, int], None] | None = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Run any mix of jobs (controllers, scenarios, episodes) in one pool; rows in job order.

    ``evaluate`` runs one scenario with resumable output on top of this; a batch may also span
    several scenarios (the demo's seven seed 000 scenarios and its Monte Carlo), so that no
    worker idles while another finishes a long episode of the previous scenario.  Jobs must
    differ in (controller, scenario, episode, seed).  ``on_row(row)`` is called with each row
    as its episode finishes (in finishing order), ``progress(done, total)`` after it.
    """
    from apf_marl import scenarios

    _check_executor(executor)
    slot = {(j.controller, scenarios.load(j.scenario).name, j.episode, j.seed): i for i, j in enumerate(jobs)}
    if len(slot) != len(jobs):
        raise ValueError("jobs: two jobs share controller, scenario, episode and seed")
    out: list[dict[str, Any] | None] = [None] * len(jobs)
    done = 0

    def finish(row: dict[str, Any]) -> None:
        nonlocal done
        row = _typed(row)
        out[slot[(row["controller"], row["scenario"], row["episode"], row["seed"])]] = row
        if on_row is not None:
            on_row(row)
        done += 1
        if progress is not None:
            progress(done, len(jobs))

    EXECUTORS[executor](jobs, workers, finish)
    return out


def _check_executor(executor: str) -> None:
    if executor not in EXECUTORS:
        raise ValueError(f"unknown executor {executor!r}; allowed: {', '.join(EXECUTORS)}")


def read_episodes(path: str | Path) -> list[dict[str, Any]]:
    """The typed rows of an ``episodes.csv`` (a row cut short by a kill is dropped)."""
    return [_typed(r) for r in _read_rows(Path(path))]


def write_episodes(path: str | Path, rows: list[dict[str, Any]]) -> None:
    """Atomically replace ``path`` with an ``episodes.csv`` of ``rows`` (header first)."""
    _write_rows(Path(path), rows)


def _write_rows(path: Path, rows: list[dict[str, Any]]) -> None:
    """Atomically replace ``path`` with a header and ``rows``."""
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: _fmt(r[k]) for k in COLUMNS})
    tmp.replace(path)


def run_local(jobs: list[Job], workers: int, finish: Callable[[dict[str, Any]], None]) -> None:
    """Run jobs in this process (workers = 1) or in a pool of worker processes."""
    if workers <= 1:
        for job in jobs:
            finish(run_job(job))
        return
    import multiprocessing

    # fork where the platform has it, whatever start method another library set (importing TorchRL
    # sets spawn for the whole process): the workers start at once, with the kernels loaded
    ctx = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn")
    with ctx.Manager() as manager:
        running = manager.dict()  # worker pid -> the job it runs: names the episode a dead worker lost
        with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_register,
                                 initargs=(running,)) as pool:
            job_of: dict[Future, Job] = {pool.submit(_tracked_job, j): j for j in jobs}
            pending: set[Future] = set(job_of)
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    try:
                        row = fut.result()
                    except BrokenProcessPool as e:
                        # a worker died (killed, out of memory): its episode is lost, the finished rows are kept
                        pool.shutdown(wait=False, cancel_futures=True)
                        lost = ", ".join(f"{c} on episode {k}" for c, k in sorted(running.values(), key=lambda x: x[1]))
                        raise WorkerLost(f"a worker process died (killed or out of memory) while running "
                                         f"{lost or 'an episode'}; every finished episode is kept and --resume "
                                         "runs the rest") from e
                    except Exception as e:
                        # stop at once: the finished rows are on disk and --resume continues
                        pool.shutdown(wait=False, cancel_futures=True)
                        job = job_of[fut]
                        raise RuntimeError(f"{job.controller} on episode {job.episode} failed: {e}") from e
                    finish(row)


_REGISTRY: Any = None


def _register(registry: Any) -> None:
    """Pool initializer: the shared pid -> job registry of :func:`run_local`."""
    global _REGISTRY
    _REGISTRY = registry


def _tracked_job(job: Job) -> dict[str, Any]:
    """:func:`run_job` with the job in the registry while it runs (a dead worker's stays there)."""
    _REGISTRY[os.getpid()] = (job.controller, job.episode)
    row = run_job(job)
    del _REGISTRY[os.getpid()]
    return row


class WorkerLost(RuntimeError):
    """A worker process died mid-episode; the message names the episodes it may have been running."""


def run_ray(jobs: list[Job], workers: int, finish: Callable[[dict[str, Any]], None]) -> None:
    """Run jobs as Ray tasks (the ``ray`` extra): a local Ray instance with ``workers`` CPUs,
    or the cluster named by ``RAY_ADDRESS``.  Results are the same as the local executor's.  A
    task whose worker dies is run again by Ray (its default ``max_retries``, 3), from its seed, so
    the row is the one an undisturbed run writes; if every try dies, :class:`WorkerLost` names the
    episode, as the local executor does."""
    try:
        import ray
    except ImportError:
        raise ValueError("executor 'ray' needs Ray: pip install 'apf-marl[ray]'") from None
    started = not ray.is_initialized()
    if started:
        address = os.environ.get("RAY_ADDRESS")
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address:
            ray.init(address=address, **kwargs)
        else:
            ray.init(num_cpus=max(1, workers), **kwargs)
    try:
        task = ray.remote(run_job)
        job_of = {task.remote(j): j for j in jobs}
        pending = list(job_of)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            try:
                row = ray.get(done[0])
            except (ray.exceptions.WorkerCrashedError, ray.exceptions.RayTaskError) as e:
                for ref in pending:
                    ray.cancel(ref, force=True)
                job = job_of[done[0]]
                if isinstance(e, ray.exceptions.WorkerCrashedError):
                    # Ray ran the task again on a fresh worker (its max_retries) and lost that too
                    raise WorkerLost(f"a Ray worker died (killed or out of memory) while running {job.controller} "
                                     f"on episode {job.episode}, also on Ray's retries; every finished episode "
                                     "is kept and --resume runs the rest") from e
                raise RuntimeError(f"{job.controller} on episode {job.episode} failed: {e}") from e
            finish(row)
    finally:
        if started:
            ray.shutdown()


EXECUTORS: dict[str, Callable[[list[Job], int, Callable[[dict[str, Any]], None]], None]] = {
    "local": run_local,
    "ray": run_ray,
}

@functools.lru_cache(maxsize=None)
def _column_types() -> dict[str, str]:
    """Each column's type name, from the job columns and ``EpisodeMetrics``'s annotations."""
    return {**JOB_COLUMNS, **{f.name: str(f.type) for f in dataclasses.fields(EpisodeMetrics)}}


_PARSE: dict[str, Callable[[str], Any]] = {"str": str, "int": int, "float": float, "bool": lambda v: v == "True"}


def _typed(row: dict[str, Any]) -> dict[str, Any]:
    types = _column_types()
    return {k: _PARSE[types[k]](row[k]) if isinstance(row[k], str) else row[k] for k in COLUMNS}


def summarize(rows: list[dict[str, Any]], by: str = "controller") -> list[dict[str, Any]]:
    """Per controller (or per ``by`` value: ``("controller", "category")`` groups by both): every
    :class:`~apf_marl.metrics.EpisodeMetrics` field aggregated as its ``summary`` metadata says
    (:data:`apf_marl.metrics.AGGREGATIONS`: success and safe success with Wilson CIs, collisions
    summed, the failure-mode counts, means with std and bootstrap CI over the successful episodes
    — path length, energy, time to goal, heading change, RMSE, as seed 000's table — or over all),
    and the agent-level success rate."""
    keys = (by,) if isinstance(by, str) else tuple(by)
    out = []
    for group in dict.fromkeys(tuple(r[k] for k in keys) for r in rows):
        rs = [r for r in rows if tuple(r[k] for k in keys) == group]
        ok = [r for r in rs if r["success"]]
        entry: dict[str, Any] = dict(zip(keys, group))
        entry["episodes"] = len(rs)
        for f in dataclasses.fields(EpisodeMetrics):
            for how in f.metadata["summary"]:
                entry.update(_aggregate(f.name, how, rs, ok))
        entry["agent_success_rate"] = sum(r["agents_succeeded"] for r in rs) / max(sum(r["agents"] for r in rs), 1)
        out.append(entry)
    return out


def _aggregate(name: str, how: str, rows: list[dict[str, Any]], successes: list[dict[str, Any]]) -> dict[str, Any]:
    """The summary entries of one metric aggregated one way (:data:`apf_marl.metrics.AGGREGATIONS`)."""
    if how == "rate":
        hits = sum(bool(r[name]) for r in rows)
        lo, hi = wilson_interval(hits, len(rows))
        return {f"{name}_rate": hits / len(rows), f"{name}_ci_low": lo, f"{name}_ci_high": hi}
    if how == "sum":
        return {name: sum(r[name] for r in rows)}
    if how == "counts":
        return {f"failures_{mode}": sum(r[name] == mode for r in rows) for mode in FAILURE_MODES}
    if how == "min":
        return {f"{name}_min": float(min((r[name] for r in rows), default=float("nan")))}
    if how == "median":
        return {f"{name}_median": float(np.median([r[name] for r in rows]))}
    vals = np.array([r[name] for r in (successes if how == "mean of successes" else rows)], dtype=float)
    vals = vals[np.isfinite(vals)]
    lo, hi = bootstrap_interval(vals)
    return {f"{name}_mean": float(vals.mean()) if vals.size else float("nan"),
            f"{name}_std": float(vals.std(ddof=1)) if vals.size > 1 else float("nan"),
            f"{name}_ci_low": lo, f"{name}_ci_high": hi}
