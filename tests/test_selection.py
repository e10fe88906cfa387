"""Choosing a checkpoint on development fields (apf_marl.selection, `apf-marl select`)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from apf_marl import evaluation
from apf_marl.cli import main
from apf_marl.selection import candidates, select_checkpoint


def _run(tmp_path: Path) -> Path:
    run = tmp_path / "run"
    (run / "checkpoints").mkdir(parents=True)
    (run / "train_config.yaml").write_text("algo: ppo\ntimesteps: 3000\n")
    (run / "model.zip").write_bytes(b"final")
    (run / "logs").mkdir()
    (run / "logs" / "progress.csv").write_text("time/total_timesteps\n3000\n")
    for steps in (1000, 2000):
        (run / "checkpoints" / f"model_{steps}_steps.zip").write_bytes(f"at {steps}".encode())
    return run


def _results(folder: Path, run: Path, safe: dict[str, list[bool]], seed: int = 0) -> Path:
    """An episodes.csv like `apf-marl eval`'s: ``safe`` maps a model path (relative to ``run``) to
    its safe successes on episodes 0, 1, …; a scripted controller's rows come first."""
    folder.mkdir(parents=True, exist_ok=True)
    blank = {k: {"str": "-", "int": 0, "float": 0.0, "bool": False}[t] for k, t in evaluation._column_types().items()}
    rows = [{**blank, "controller": "t_apf", "scenario": "monte_carlo_5km", "episode": 0, "seed": seed,
             "safe_success": True}]
    rows += [{**blank, "controller": f"ppo:{run / model}", "scenario": "monte_carlo_5km", "episode": k, "seed": seed,
              "safe_success": ok} for model, outcomes in safe.items() for k, ok in enumerate(outcomes)]
    evaluation.write_episodes(folder / "episodes.csv", rows)
    return folder


def test_candidates_are_the_checkpoints_and_the_final_model(tmp_path):
    run = _run(tmp_path)
    assert {s: p.name for s, p in candidates(run).items()} == {
        1000: "model_1000_steps.zip", 2000: "model_2000_steps.zip", 3000: "model.zip"}


def test_a_run_without_its_final_model_chooses_among_its_checkpoints(tmp_path):
    run = _run(tmp_path)
    (run / "model.zip").unlink()
    assert sorted(candidates(run)) == [1000, 2000]
    assert sorted(candidates(_run(tmp_path / "other"), checkpoints_only=True)) == [1000, 2000]
    dev = _results(tmp_path / "dev", run, {"checkpoints/model_1000_steps.zip": [False],
                                          "checkpoints/model_2000_steps.zip": [True]})
    assert select_checkpoint(run, dev).chosen_steps == 2000


def test_the_most_safe_successes_win_and_a_tie_goes_to_the_later_checkpoint(tmp_path):
    run = _run(tmp_path)
    dev = _results(tmp_path / "dev", run, {"checkpoints/model_1000_steps.zip": [True, True, False],
                                          "checkpoints/model_2000_steps.zip": [True, False, False],
                                          "model.zip": [False, True, False]})
    chosen = select_checkpoint(run, dev)
    assert (chosen.chosen_steps, chosen.safe_successes, chosen.fields) == (1000, {1000: 2, 2000: 1, 3000: 1}, 3)
    tie = _results(tmp_path / "tie", run, {"checkpoints/model_1000_steps.zip": [True, False],
                                          "checkpoints/model_2000_steps.zip": [False, True],
                                          "model.zip": [False, False]})
    assert select_checkpoint(run, tie).chosen_steps == 2000


def test_results_split_over_folders_are_read_as_one(tmp_path):
    run = _run(tmp_path)
    a = _results(tmp_path / "a", run, {"checkpoints/model_1000_steps.zip": [False, False],
                                      "checkpoints/model_2000_steps.zip": [False, True]})
    b = _results(tmp_path / "b", run, {"model.zip": [True, True]})
    assert select_checkpoint(run, [a, b]).chosen_steps == 3000


def test_test_fields_are_refused(tmp_path):
    run = _run(tmp_path)
    dev = _results(tmp_path / "dev", run, {"checkpoints/model_1000_steps.zip": [True],
                                          "checkpoints/model_2000_steps.zip": [True], "model.zip": [True]},
                   seed=1000)
    with pytest.raises(ValueError, match="development fields only"):
        select_checkpoint(run, dev)


def test_a_missing_candidate_or_unequal_fields_are_errors(tmp_path):
    run = _run(tmp_path)
    missing = _results(tmp_path / "m", run, {"checkpoints/model_1000_steps.zip": [True], "model.zip": [True]})
    with pytest.raises(ValueError, match="model_2000_steps.zip"):
        select_checkpoint(run, missing)
    unequal = _results(tmp_path / "u", run, {"checkpoints/model_1000_steps.zip": [True, True],
                                            "checkpoints/model_2000_steps.zip": [True], "model.zip": [True]})
    with pytest.raises(ValueError, match="different fields"):
        select_checkpoint(run, unequal)


def test_a_row_cut_short_by_a_killed_eval_is_not_counted_as_a_failure(tmp_path):
    run = _run(tmp_path)
    folder = _results(tmp_path / "k", run, {"checkpoints/model_1000_steps.zip": [True, True],
                                           "checkpoints/model_2000_steps.zip": [True, True], "model.zip": [True, True]})
    table = folder / "episodes.csv"
    lines = table.read_text().splitlines()
    table.write_text("\n".join(lines[:-1] + [lines[-1][: len(lines[-1]) // 3]]) + "\n")  # the last row, cut
    with pytest.raises(ValueError, match="different fields"):  # model.zip has one field left: fly it again
        select_checkpoint(run, folder)


def test_the_cli_writes_the_chosen_model_and_its_record(tmp_path, capsys):
    run = _run(tmp_path)
    dev = _results(tmp_path / "dev", run, {"checkpoints/model_1000_steps.zip": [False],
                                          "checkpoints/model_2000_steps.zip": [True], "model.zip": [False]})
    out = tmp_path / "chosen"
    (run / "init_from.json").write_text('{"init_from": "earlier/model.zip"}')  # a curriculum's later stage
    assert main(["select", "--run", str(run), "--development", str(dev), "--out", str(out)]) == 0
    assert (out / "model.zip").read_bytes() == b"at 2000"
    assert (out / "train_config.yaml").read_text() == (run / "train_config.yaml").read_text()
    assert (out / "logs" / "progress.csv").read_text() == (run / "logs" / "progress.csv").read_text()
    assert (out / "init_from.json").read_text() == (run / "init_from.json").read_text()
    record = json.loads((out / "selection.json").read_text())
    assert record["chosen_steps"] == 2000 and record["safe_successes"] == {"1000": 0, "2000": 1, "3000": 0}
    assert record["command"].startswith("apf-marl select --run")
    assert "<- chosen" in capsys.readouterr().out


def test_the_cli_names_a_folder_that_is_not_a_run(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["select", "--run", str(tmp_path), "--development", str(tmp_path), "--out", str(tmp_path / "o")])
    assert "has train_config.yaml and model.zip or checkpoints/" in capsys.readouterr().err
