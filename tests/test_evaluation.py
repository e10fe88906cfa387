"""The evaluation harness: worker-count independence, resumption after a kill, the CLI's errors."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from apf_marl import evaluation
from apf_marl.cli import main

LOSSY = {
    "name": "eval_test",
    "dt": 0.1,
    "max_steps": 150,
    "bounds": {"min": [-600.0, -600.0, 0.0], "max": [600.0, 600.0, 300.0]},
    "agents": [{"start": [-150.0, 0.0, 100.0], "goal": [150.0, 0.0, 100.0]},
               {"start": [0.0, -150.0, 100.0], "goal": [0.0, 150.0, 100.0]}],
    "obstacles": [{"type": "cylinder", "center": [60.0, 60.0], "radius": 20.0, "height": [0.0, 200.0]}],
    "link": {"delay": 0.2, "drop": 0.3},
}


def rows_without_timing(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return [{k: v for k, v in r.items() if k not in evaluation.TIMING_COLUMNS} for r in csv.DictReader(f)]


@pytest.fixture
def scenario_file(tmp_path):
    path = tmp_path / "eval_test.yaml"
    path.write_text(yaml.safe_dump(LOSSY))
    return str(path)


def test_same_seed_same_csv_with_one_and_two_workers(tmp_path, scenario_file):
    for w in (1, 2):
        evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 4, seed=3, workers=w, out=tmp_path / f"w{w}")
    one, two = rows_without_timing(tmp_path / "w1" / "episodes.csv"), rows_without_timing(tmp_path / "w2" / "episodes.csv")
    assert len(one) == 8 and one == two
    assert set(evaluation.COLUMNS) <= set(one[0]) | set(evaluation.TIMING_COLUMNS)


def test_killed_run_resumes_to_exactly_the_uninterrupted_rows(tmp_path, scenario_file):
    ref = tmp_path / "ref"
    evaluation.evaluate(["negotiated_apf", "t_apf"], scenario_file, 6, seed=1, workers=1, out=ref)
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "apf_marl.cli", "eval", "--controllers", "negotiated_apf,t_apf", "--scenario",
           scenario_file, "--episodes", "6", "--seed", "1", "--out", str(out), "--no-plots"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    csv_path = out / "episodes.csv"
    deadline = time.time() + 120
    while time.time() < deadline:
        if csv_path.exists() and len(csv_path.read_text().strip().splitlines()) >= 4:  # header + 3 rows
            break
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = rows_without_timing(csv_path)
    assert 3 <= len(partial) < 12, "the kill should land mid-run"
    assert main(cmd[3:] + ["--resume"]) == 0
    assert rows_without_timing(csv_path) == rows_without_timing(ref / "episodes.csv")


def test_summary_intervals():
    lo, hi = evaluation.wilson_interval(298, 300)
    assert 0.97 < lo < 0.99 < hi <= 1.0
    assert evaluation.wilson_interval(0, 10)[0] == 0.0
    ci = evaluation.bootstrap_interval([1.0, 2.0, 3.0, 4.0])
    assert 1.0 <= ci[0] < 2.5 < ci[1] <= 4.0


@pytest.mark.parametrize("args, message", [
    (["--controllers", "t_apf,nope"], "--controllers: unknown controller 'nope'; allowed: a_apf"),
    (["--controllers", "t_apf,sac:x.zip"], "unknown controller 'sac:x.zip'"),
    (["--scenario", "no_such_scenario"], "unknown scenario 'no_such_scenario'"),
    (["--episodes", "0"], "--episodes: must be > 0"),
    (["--episodes", "-3"], "--episodes: must be > 0"),
    (["--out", "/proc/apf-marl-cannot-write"], "is not writable"),
])
def test_cli_bad_input_is_one_line_and_exit_code_2(args, message, scenario_file, tmp_path):
    base = {"--controllers": "t_apf", "--scenario": scenario_file, "--episodes": "1", "--out": str(tmp_path / "o")}
    for k, v in zip(args[::2], args[1::2]):
        base[k] = v
    argv = [sys.executable, "-m", "apf_marl.cli", "eval", "--no-plots"] + [x for kv in base.items() for x in kv]
    res = subprocess.run(argv, capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    err = res.stderr.strip().splitlines()
    assert message in res.stderr and "Traceback" not in res.stderr
    assert len([line for line in err if not line.startswith("usage:") and not line.startswith("  ")]) == 1


def test_cli_malformed_scenario_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ndt: -1\nbounds: {min: [0, 0, 0], max: [1, 1, 1]}\nagents: [{start: [0, 0, 0], goal: [1, 1, 1]}]\n")
    res = subprocess.run([sys.executable, "-m", "apf_marl.cli", "eval", "--controllers", "t_apf", "--scenario", str(bad),
                          "--out", str(tmp_path / "o")], capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "dt: Input should be greater than or equal to 0.001" in res.stderr and "Traceback" not in res.stderr


def test_cli_scenarios_lists_the_bundled_ones(capsys):
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    assert "monte_carlo_5km" in out and "u_trap" in out and "crossing_3uav" in out


def test_cli_eval_writes_tables_and_plots(tmp_path, scenario_file, capsys):
    assert main(["eval", "--controllers", "t_apf,negotiated_apf", "--scenario", scenario_file, "--episodes", "2",
                 "--out", str(tmp_path), "--trajectories", "1"]) == 0
    out = capsys.readouterr().out
    assert "success %" in out and "negotiated_apf" in out
    for f in ("episodes.csv", "summary.csv", "summary.md", "success_rate.png", "path_length.png",
              "trajectories_top.png", "trajectories_3d.png"):
        assert (tmp_path / f).stat().st_size > 0, f


def test_cli_render_writes_a_gif(tmp_path):
    out = tmp_path / "replay.gif"
    assert main(["render", "--scenario", "u_trap", "--controller", "negotiated_apf", "--out", str(out),
                 "--max-steps", "60", "--every", "30"]) == 0
    assert out.stat().st_size > 1000


def test_executors_share_one_interface_and_give_the_same_rows(tmp_path, scenario_file, monkeypatch):
    """Every executor gets (jobs, workers, finish); a custom one plugged in gives the local rows."""
    calls = []

    def recording(jobs, workers, finish):
        calls.append(len(jobs))
        for job in reversed(jobs):  # a different completion order must not matter
            finish(evaluation.run_job(job))

    monkeypatch.setitem(evaluation.EXECUTORS, "recording", recording)
    a = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=5, out=tmp_path / "a")
    b = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=5, out=tmp_path / "b", executor="recording")
    assert calls == [3]
    def strip(rows):  # NaN-aware: NaN (no time to goal) compares equal to NaN here
        return [{k: (None if isinstance(v, float) and v != v else v) for k, v in r.items()
                 if k not in evaluation.TIMING_COLUMNS} for r in rows]

    assert strip(a) == strip(b)
    with pytest.raises(ValueError, match="unknown executor 'dask'; allowed: local, ray"):
        evaluation.evaluate(["t_apf"], scenario_file, 1, executor="dask")


def test_resume_ignores_a_row_cut_short_by_a_kill(tmp_path, scenario_file):
    ref = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=2, out=tmp_path / "ref")
    out = tmp_path / "cut"
    evaluation.evaluate(["t_apf"], scenario_file, 2, seed=2, out=out)
    path = out / "episodes.csv"
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines + [lines[-1][: len(lines[-1]) // 2]]))  # a half-written row, no newline
    rows = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=2, out=out, resume=True)
    assert [r["episode"] for r in rows] == [0, 1, 2]
    assert rows_without_timing(path) == rows_without_timing(tmp_path / "ref" / "episodes.csv")
    assert len(ref) == 3


def test_first_episode_flies_the_same_fields_as_the_longer_run_and_resumes_within_them(tmp_path, scenario_file):
    """``first_episode=k``: episodes k … k+n−1 are the rows a run from 0 gives them; a resume into a
    folder of fields 0 … 3 flies only the missing ones of its range and keeps the others; the CLI
    names the range in summary.md and run.json; a negative start is refused by name."""
    evaluation.evaluate(["t_apf"], scenario_file, 4, seed=2, out=tmp_path / "whole")
    whole = rows_without_timing(tmp_path / "whole" / "episodes.csv")
    rows = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=2, out=tmp_path / "late", first_episode=2)
    assert [r["episode"] for r in rows] == [2, 3, 4]
    assert rows_without_timing(tmp_path / "late" / "episodes.csv")[:2] == whole[2:]
    done = []
    again = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=2, out=tmp_path / "whole", resume=True,
                                first_episode=2, progress=lambda k, n: done.append((k, n)))
    assert [r["episode"] for r in again] == [2, 3, 4] and done[0] == (2, 3)  # two rows were there already
    assert [int(r["episode"]) for r in rows_without_timing(tmp_path / "whole" / "episodes.csv")] == [0, 1, 2, 3, 4]
    with pytest.raises(ValueError, match="first_episode must be a non-negative integer, got -1"):
        evaluation.evaluate(["t_apf"], scenario_file, 1, first_episode=-1)
    out = tmp_path / "cli"
    assert main(["eval", "--controllers", "t_apf", "--scenario", scenario_file, "--episodes", "2", "--seed", "2",
                 "--first-episode", "3", "--out", str(out), "--no-plots"]) == 0
    assert rows_without_timing(out / "episodes.csv") == whole[3:] + rows_without_timing(tmp_path / "late" /
                                                                                     "episodes.csv")[2:]
    assert "2 episodes (fields 3–4), seed 2" in (out / "summary.md").read_text()
    assert '"first_episode": 3' in (out / "run.json").read_text()


def test_a_resume_with_another_controller_keeps_the_folders_other_rows(tmp_path, scenario_file):
    """Adding a controller to a folder (``--resume --controllers other``) loses none of the rows
    already there: the folder then holds both, each as a run of its own would have written it."""
    out = tmp_path / "both"
    evaluation.evaluate(["t_apf"], scenario_file, 2, seed=2, out=out)
    first = rows_without_timing(out / "episodes.csv")
    rows = evaluation.evaluate(["negotiated_apf"], scenario_file, 2, seed=2, out=out, resume=True)
    assert [r["controller"] for r in rows] == ["negotiated_apf"] * 2  # the run's own rows
    both = rows_without_timing(out / "episodes.csv")
    assert [r for r in both if r["controller"] == "t_apf"] == first
    assert len(both) == 4
    alone = evaluation.evaluate(["negotiated_apf"], scenario_file, 2, seed=2, out=tmp_path / "alone")
    assert [r for r in both if r["controller"] == "negotiated_apf"] == rows_without_timing(tmp_path / "alone" /
                                                                                         "episodes.csv")
    assert len(alone) == 2


def test_a_resumed_cli_run_summarises_every_controller_of_the_folder(tmp_path, scenario_file):
    """``apf-marl eval --resume --controllers other`` into a folder writes summary.csv/md for
    every controller there on the same fields (the earlier ones first), not only its own."""
    out = tmp_path / "both"
    common = ["--scenario", scenario_file, "--episodes", "2", "--seed", "2", "--out", str(out), "--no-plots"]
    assert main(["eval", "--controllers", "t_apf", *common]) == 0
    assert main(["eval", "--controllers", "t_apf", "--scenario", scenario_file, "--episodes", "1", "--seed", "5",
                 "--out", str(out), "--no-plots", "--resume"]) == 0  # another seed's row: not these fields
    assert main(["eval", "--controllers", "negotiated_apf", *common, "--resume"]) == 0
    with (out / "summary.csv").open(newline="") as f:
        summary = list(csv.DictReader(f))
    assert [(s["controller"], s["episodes"]) for s in summary] == [("t_apf", "2"), ("negotiated_apf", "2")]
    markdown = (out / "summary.md").read_text()
    assert "t_apf" in markdown and "negotiated_apf" in markdown


def test_a_metric_added_after_a_run_reads_as_nan_and_its_rows_are_kept(tmp_path, scenario_file):
    """An episodes.csv written before a metric existed keeps its rows on resume (the new column
    is nan there); only the missing episodes run."""
    out = tmp_path / "old"
    evaluation.evaluate(["t_apf"], scenario_file, 2, seed=2, out=out)
    path = out / "episodes.csv"
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    with path.open("w", newline="") as f:  # as an older version wrote it: no energy_seed003
        cols = [c for c in evaluation.COLUMNS if c != "energy_seed003"]
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    kept = evaluation._read_rows(path)
    assert len(kept) == 2 and all(r["energy_seed003"] == "nan" for r in kept)
    again = evaluation.evaluate(["t_apf"], scenario_file, 3, seed=2, out=out, resume=True)
    assert [r["episode"] for r in again] == [0, 1, 2]
    assert [r["path_length"] for r in again[:2]] == [float(r["path_length"]) for r in rows]
    assert np.isnan(float(again[0]["energy_seed003"])) and np.isfinite(again[2]["energy_seed003"])


def test_ray_executor_gives_the_local_rows(tmp_path, scenario_file):
    """A real local Ray instance (2 CPUs): the same episodes.csv as the local executor, timings aside."""
    pytest.importorskip("ray", reason="ray is in the dev install")
    local = evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 2, seed=3, workers=2, out=tmp_path / "local")
    ray_rows = evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 2, seed=3, workers=2, out=tmp_path / "ray",
                                   executor="ray")
    assert len(ray_rows) == len(local) == 4
    assert rows_without_timing(tmp_path / "ray" / "episodes.csv") == rows_without_timing(tmp_path / "local" / "episodes.csv")


_run_job = evaluation.run_job  # the real one: the tests below patch evaluation.run_job with failing_job


def failing_job(job):
    """A stand-in worker job: episode 1 fails, the others run normally (through the real run_job,
    not the patched name, which would recurse and fail episodes 0 and 2 as well)."""
    if job.episode == 1:
        raise ValueError("actions of ['uav_0'] contain NaN or inf")
    return _run_job(job)


def test_a_failing_episode_stops_the_run_naming_it_and_keeps_the_finished_rows(tmp_path, scenario_file, monkeypatch):
    monkeypatch.setattr(evaluation, "run_job", failing_job)
    with pytest.raises(RuntimeError, match=r"t_apf on episode 1 failed: actions of \['uav_0'\] contain NaN"):
        evaluation.evaluate(["t_apf"], scenario_file, 3, seed=0, workers=2, out=tmp_path)
    kept = rows_without_timing(tmp_path / "episodes.csv")
    assert {r["episode"] for r in kept} <= {"0", "2"}


def test_run_jobs_spans_scenarios_in_one_pool_and_keeps_job_order(tmp_path, scenario_file):
    """The demo's batch runner: jobs of two scenarios in one pool give, in job order, the rows
    that ``evaluate`` gives scenario by scenario."""
    other = dict(LOSSY, name="eval_test_b", link={"delay": 0.0, "drop": 0.0})
    jobs = [evaluation.Job(c, s, k, 3) for s in (scenario_file, other) for k in (1, 0) for c in ("negotiated_apf", "t_apf")]
    rows = evaluation.run_jobs(jobs, workers=2)
    assert [(r["controller"], r["scenario"], r["episode"]) for r in rows] == [
        (j.controller, "eval_test" if j.scenario == scenario_file else "eval_test_b", j.episode) for j in jobs]
    def strip(rr):
        return sorted(({k: repr(v) for k, v in r.items() if k not in evaluation.TIMING_COLUMNS} for r in rr),
                      key=lambda r: (r["controller"], r["episode"]))
    for s, name in ((scenario_file, "eval_test"), (other, "eval_test_b")):
        alone = evaluation.evaluate(["negotiated_apf", "t_apf"], s, 2, seed=3, workers=1)
        assert strip(r for r in rows if r["scenario"] == name) == strip(alone)
    with pytest.raises(ValueError, match="share controller"):
        evaluation.run_jobs(jobs + jobs[:1])


def test_cli_set_overrides_the_scenario(tmp_path):
    out = tmp_path / "swarm"
    assert main(["eval", "--controllers", "t_apf", "--scenario", "monte_carlo_5km_swarm", "--set", "generator.n_uavs=3",
                 "--set", "max_steps=30", "--set", "link.drop=0.5", "--episodes", "1", "--out", str(out),
                 "--no-plots"]) == 0
    rows = evaluation._read_rows(out / "episodes.csv")
    assert len(rows) == 1 and rows[0]["agents"] == "3" and rows[0]["steps"] == "30"
    import json

    run = json.loads((out / "run.json").read_text())
    assert "--set generator.n_uavs=3" in run["command"] and run["wall_time_s"] >= 0.0
    assert main(["eval", "--controllers", "t_apf", "--scenario", "monte_carlo_5km_swarm", "--set", "generator.n_uavs=3",
                 "--set", "max_steps=30", "--episodes", "1", "--out", str(out), "--no-plots", "--resume"]) == 0
    assert json.loads((out / "run.json").read_text())["wall_time_s"] >= run["wall_time_s"]  # the folder's total


def test_parse_overrides_reads_yaml_values():
    from apf_marl.cli import parse_overrides

    assert parse_overrides(["generator.n_uavs=16", "link.drop=0.2", "wind.velocity=[1, 0, 0]", "link.range=null"]) == {
        "generator": {"n_uavs": 16}, "link": {"drop": 0.2, "range": None}, "wind": {"velocity": [1, 0, 0]}}


@pytest.mark.parametrize("item, message", [
    ("generator.n_uav=16", "generator.n_uav: unknown key; allowed keys:"),
    ("link.drop=2", "link.drop: Input should be less than or equal to 1 (got 2)"),
    ("link.drop=lots", "link.drop: Input should be a valid number"),
    ("n_uavs", "--set 'n_uavs': expected KEY=VALUE"),
    ("link.drop=[1", "--set link.drop: the value '[1' is not valid YAML"),
])
def test_cli_bad_set_is_one_line_naming_the_key_and_exit_code_2(item, message, tmp_path):
    argv = [sys.executable, "-m", "apf_marl.cli", "eval", "--no-plots", "--controllers", "t_apf", "--scenario",
            "monte_carlo_5km_swarm", "--episodes", "1", "--out", str(tmp_path / "o"), "--set", item]
    res = subprocess.run(argv, capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and message in res.stderr and "Traceback" not in res.stderr
    err = res.stderr.strip().splitlines()
    assert len([line for line in err if not line.startswith("usage:") and not line.startswith("  ")]) == 1


def test_development_and_test_fields_are_disjoint():
    dev = {evaluation.episode_seed(evaluation.SPLITS["development"], k) for k in range(1000)}
    test = {evaluation.episode_seed(evaluation.SPLITS["test"], k) for k in range(1000)}
    assert not dev & test and len(dev) == len(test) == 1000


def test_cli_split_selects_the_master_seed(tmp_path, scenario_file):
    assert main(["eval", "--controllers", "t_apf", "--scenario", scenario_file, "--episodes", "1", "--split", "test",
                 "--out", str(tmp_path / "t"), "--no-plots"]) == 0
    assert evaluation._read_rows(tmp_path / "t" / "episodes.csv")[0]["seed"] == "1000"


def test_paired_statistics_on_known_rows():
    from apf_marl import statistics

    def row(ctrl, k, success, safe, path):
        return {"controller": ctrl, "scenario": "s", "seed": 0, "episode": k, "success": success,
                "safe_success": safe, "path_length": path}

    rows = [row("a", k, True, k < 5, 100.0) for k in range(20)] + [row("b", k, k != 0, True, 90.0) for k in range(20)]
    m = statistics.mcnemar(rows, "a", "b", "success")
    assert (m.fields, m.only_a, m.only_b, m.p_value) == (20, 1, 0, 1.0)
    m = statistics.mcnemar(rows, "a", "b", "safe_success")
    assert (m.only_a, m.only_b) == (0, 15) and m.p_value == pytest.approx(2 * 0.5**15)
    d = statistics.paired_difference(rows, "a", "b", "path_length")
    assert d.fields == 19 and d.difference == pytest.approx(-10.0) and d.significant and d.ratio == pytest.approx(0.9)


def test_the_demo_and_the_baselines_report_import_and_render(tmp_path, scenario_file):
    """``make demo``'s module imports; the baselines report renders from a small evaluation."""
    import apf_marl.demo  # noqa: F401
    from apf_marl import baselines_report

    evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 2, seed=0, out=tmp_path / "monte_carlo_5km_test")
    text = baselines_report.write_readme(tmp_path).read_text()
    assert "safe success" in text and "Not run yet" in text and "McNemar" in text


def killing_job(job):
    """Episode 1 of t_apf kills its own worker process, as the OOM killer or a SIGKILL would."""
    import signal

    if job.controller == "t_apf" and job.episode == 1:
        os.kill(os.getpid(), signal.SIGKILL)
    return REAL_RUN_JOB(job)


REAL_RUN_JOB = evaluation.run_job


def test_a_killed_worker_loses_one_episode_keeps_the_rest_and_resume_completes_the_run(tmp_path, scenario_file,
                                                                                         monkeypatch):
    monkeypatch.setattr(evaluation, "run_job", killing_job)
    with pytest.raises(evaluation.WorkerLost, match=r"a worker process died .* t_apf on episode 1"):
        evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 3, seed=0, workers=2, out=tmp_path / "run")
    kept = rows_without_timing(tmp_path / "run" / "episodes.csv")
    assert ("t_apf", "1") not in {(r["controller"], r["episode"]) for r in kept}
    monkeypatch.setattr(evaluation, "run_job", REAL_RUN_JOB)
    evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 3, seed=0, workers=2, out=tmp_path / "run",
                        resume=True)
    evaluation.evaluate(["t_apf", "negotiated_apf"], scenario_file, 3, seed=0, workers=2, out=tmp_path / "clean")
    assert rows_without_timing(tmp_path / "run" / "episodes.csv") == rows_without_timing(
        tmp_path / "clean" / "episodes.csv")


def test_two_runs_cannot_write_to_one_folder(tmp_path, scenario_file):
    """A run in another process holds the folder: this one is refused, naming it; once that run
    has ended, this one runs."""
    code = ("import sys, time; from pathlib import Path; from apf_marl import evaluation; "
            "lock = evaluation._lock(Path(sys.argv[1])); print('held', flush=True); time.sleep(60)")
    holder = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(evaluation.RunLocked, match=rf"another run is writing here \(pid {holder.pid}"):
            evaluation.evaluate(["t_apf"], scenario_file, 1, seed=0, out=tmp_path)
    finally:
        holder.kill()
        holder.wait()
    assert evaluation.evaluate(["t_apf"], scenario_file, 1, seed=0, out=tmp_path)  # released: runs


def test_a_full_disk_fails_in_one_line_and_keeps_the_finished_rows(tmp_path, scenario_file, monkeypatch, capsys):
    import errno

    from apf_marl.cli import main

    calls = {"n": 0}
    real_fsync = os.fsync

    def fsync(fd):
        calls["n"] += 1
        if calls["n"] == 3:  # the header and the first row are on disk
            raise OSError(errno.ENOSPC, "No space left on device")
        return real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    code = main(["eval", "--controllers", "t_apf", "--scenario", str(scenario_file), "--episodes", "3",
                 "--out", str(tmp_path), "--no-plots"])
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip() and "episode/s]" not in line]
    assert code == 1 and len(err) == 1 and "No space left on device" in err[0] and "--resume continues" in err[0]
    assert len(rows_without_timing(tmp_path / "episodes.csv")) >= 1


RAY_FAULTS = """
import os, signal, sys
from pathlib import Path

import pytest
import ray
from ray import cloudpickle

from apf_marl import evaluation

REAL_RUN_JOB = evaluation.run_job
MARKER = Path(sys.argv[2])


def ray_killing_job(job):
    # episode 1 of t_apf kills its Ray worker: once, or on every try when the marker says so
    if job.controller == "t_apf" and job.episode == 1 and MARKER.read_text() in ("", "always"):
        if MARKER.read_text() == "":
            MARKER.write_text("killed once")
        os.kill(os.getpid(), signal.SIGKILL)
    return REAL_RUN_JOB(job)


cloudpickle.register_pickle_by_value(sys.modules[__name__])  # Ray's workers cannot import this script
evaluation.run_job = ray_killing_job
scenario, out = sys.argv[1], Path(sys.argv[3])
ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
evaluation.evaluate(["t_apf", "negotiated_apf"], scenario, 3, seed=0, workers=2, out=out / "retried", executor="ray")
assert MARKER.read_text() == "killed once"
MARKER.write_text("always")
with pytest.raises(evaluation.WorkerLost, match=r"Ray worker died .* t_apf on episode 1") as lost:
    evaluation.evaluate(["t_apf", "negotiated_apf"], scenario, 3, seed=0, workers=2, out=out / "lost", executor="ray")
ray.shutdown()
print(lost.value)
"""


def test_a_killed_ray_worker_is_retried_or_reported_and_resume_completes_the_run(tmp_path, scenario_file):
    """Ray runs a task whose worker was killed again, from its seed: the rows are an undisturbed
    run's.  A task that kills every worker it gets is reported by name, the finished rows kept,
    and --resume completes them to the undisturbed rows.  (Ray runs in a process of its own.)"""
    pytest.importorskip("ray")
    script, marker = tmp_path / "ray_faults.py", tmp_path / "marker"
    script.write_text(RAY_FAULTS)
    marker.write_text("")
    done = subprocess.run([sys.executable, str(script), str(scenario_file), str(marker), str(tmp_path)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "t_apf on episode 1, also on Ray's retries" in done.stdout
    kept = rows_without_timing(tmp_path / "lost" / "episodes.csv")
    assert ("t_apf", "1") not in {(r["controller"], r["episode"]) for r in kept} and len(kept) >= 1
    ctrls = ["t_apf", "negotiated_apf"]
    evaluation.evaluate(ctrls, scenario_file, 3, seed=0, workers=2, out=tmp_path / "lost", resume=True)
    evaluation.evaluate(ctrls, scenario_file, 3, seed=0, workers=2, out=tmp_path / "clean")
    clean = rows_without_timing(tmp_path / "clean" / "episodes.csv")
    assert rows_without_timing(tmp_path / "retried" / "episodes.csv") == clean
    assert rows_without_timing(tmp_path / "lost" / "episodes.csv") == clean
