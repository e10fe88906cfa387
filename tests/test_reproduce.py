"""Rebuilding what git does not keep of a committed run (apf_marl.training.reproduce)."""

from __future__ import annotations

import io
import zipfile
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from apf_marl.training import TrainConfig, TrainConfigError  # noqa: E402
from apf_marl.training.reproduce import main, rebuild, same_weights, scratch_folder  # noqa: E402

CONFIG = TrainConfig(scenario="single_uav_open", timesteps=1000, checkpoint_every=500, seed=3)


def _model(path: Path, value: float) -> None:
    """A file shaped like SB3's model.zip: the policy's state dict as policy.pth."""
    buffer = io.BytesIO()
    torch.save({"w": torch.full((2, 2), value), "b": torch.zeros(2)}, buffer)
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("policy.pth", buffer.getvalue())


class FakeTrainer:
    """Writes what train() writes (checkpoints every 500 steps, model.zip), with weights ``value``."""

    def __init__(self, value: float = 1.0) -> None:
        self.value, self.calls = value, []

    def __call__(self, config: TrainConfig, out: Path, resume: bool = False, **start) -> Path:
        self.calls.append((Path(out), resume, *start.values()))
        Path(out).mkdir(parents=True, exist_ok=True)
        config.dump(Path(out) / "train_config.yaml")
        for k in range(config.checkpoint_every, config.timesteps + 1, config.checkpoint_every):
            _model(Path(out) / "checkpoints" / f"model_{k}_steps.zip", self.value)
        _model(Path(out) / "model.zip", self.value)
        (Path(out) / "logs").mkdir(exist_ok=True)
        (Path(out) / "logs" / "events.out.tfevents.1").write_text("rebuilt")
        (Path(out) / "policy_inputs.json").write_text("{}")  # a file the committed record may lack
        return Path(out) / "model.zip"


def _committed_run(tmp_path: Path, model: float | None = None) -> Path:
    run = tmp_path / "rl" / "ppo_x_seed3"
    (run / "logs").mkdir(parents=True)
    CONFIG.dump(run / "train_config.yaml")
    (run / "logs" / "progress.csv").write_text("committed\n")
    if model is not None:
        _model(run / "model.zip", model)
    return run


def test_a_run_without_its_model_is_trained_in_scratch_and_the_committed_record_is_untouched(tmp_path):
    run = _committed_run(tmp_path)
    scratch_folder(run).mkdir(parents=True)
    (scratch_folder(run) / "train_config.yaml").write_text("killed before its first checkpoint")
    trainer = FakeTrainer()
    status = rebuild(run, trainer=trainer, say=lambda s: None)
    assert status == "trained"
    assert TrainConfig.from_file(scratch_folder(run) / "train_config.yaml") == CONFIG  # started again
    assert trainer.calls == [(scratch_folder(run), False)]
    assert (run / "model.zip").is_file() and (run / "checkpoints" / "model_1000_steps.zip").is_file()
    assert (run / "logs" / "progress.csv").read_text() == "committed\n"
    assert sorted(p.name for p in (run / "logs").iterdir()) == ["progress.csv"]  # the rebuilt curve stays in scratch
    assert not (run / "policy_inputs.json").exists()  # nor does a file the record never had
    # a second call finds everything and trains nothing
    assert rebuild(run, checkpoints=True, trainer=trainer, say=lambda s: None) == "kept"
    assert len(trainer.calls) == 1


def test_a_committed_model_gets_its_checkpoints_and_is_compared_not_overwritten(tmp_path):
    same = _committed_run(tmp_path / "a", model=1.0)
    assert rebuild(same, trainer=FakeTrainer(1.0), say=lambda s: None) == "kept"  # model.zip is enough
    status = rebuild(same, checkpoints=True, trainer=FakeTrainer(1.0), say=lambda s: None)
    assert status == "trained: the same weights as the committed model.zip"
    assert (same / "checkpoints" / "model_500_steps.zip").is_file()

    other = _committed_run(tmp_path / "b", model=1.0)
    status = rebuild(other, checkpoints=True, trainer=FakeTrainer(1.5), say=lambda s: None)
    assert status.startswith("trained: weights differ from the committed model.zip (largest |Δ| 0.5)")
    assert same_weights(other / "model.zip", same / "model.zip") == (True, 0.0)  # the committed one kept


def test_start_from_resumes_another_runs_checkpoint_and_a_missing_one_is_named(tmp_path):
    run = _committed_run(tmp_path)
    start = tmp_path / "earlier" / "checkpoints" / "model_500_steps.zip"
    with pytest.raises(FileNotFoundError, match="start_from: no checkpoint"):
        rebuild(run, start_from=start, trainer=FakeTrainer(), say=lambda s: None)
    assert not (run / "model.zip").exists()
    _model(start, 2.0)
    trainer = FakeTrainer()
    rebuild(run, start_from=start, trainer=trainer, say=lambda s: None)
    assert trainer.calls == [(scratch_folder(run), True)]
    assert TrainConfig.from_file(scratch_folder(run) / "train_config.yaml") == CONFIG


def test_a_config_that_disagrees_with_the_saved_run_is_refused(tmp_path, capsys):
    run = _committed_run(tmp_path)
    with pytest.raises(TrainConfigError, match="differ from the config given"):
        rebuild(run, CONFIG.model_copy(update={"seed": 4}), trainer=FakeTrainer(), say=lambda s: None)
    assert main([str(tmp_path / "empty")]) == 2
    assert "no train_config.yaml; give the run's config" in capsys.readouterr().err
    assert not (run / "model.zip").exists() and not scratch_folder(run).exists()


def test_a_run_that_started_from_other_weights_starts_from_them_again(tmp_path):
    import json

    from apf_marl.training.trainer import policy_sha256

    run = _committed_run(tmp_path)
    source = tmp_path / "stage1" / "model.zip"
    record = {"init_from": str(source), "policy_sha256": "", "its_agent_steps": 500}
    (run / "init_from.json").write_text(json.dumps(record))
    with pytest.raises(FileNotFoundError, match="no model .* to start from"):
        rebuild(run, trainer=FakeTrainer(), say=lambda s: None)
    _model(source, 2.0)
    (run / "init_from.json").write_text(json.dumps({**record, "policy_sha256": policy_sha256(source)}))
    said, trainer = [], FakeTrainer()
    rebuild(run, trainer=trainer, say=said.append)
    assert trainer.calls == [(scratch_folder(run), False, source)]
    assert "from the weights of" in said[0] and "does not hold" not in " ".join(said)
