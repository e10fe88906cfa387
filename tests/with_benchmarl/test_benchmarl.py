"""BenchMARL's own code on the env (run by ``make test-benchmarl`` in its own venv; skipped elsewhere)."""

from __future__ import annotations

import pytest

pytest.importorskip("benchmarl")

from apf_marl.integrations.benchmarl import ApfMarlTask  # noqa: E402


def test_the_task_builds_the_env_with_its_state_and_groups():
    task = ApfMarlTask.SCENARIO.get_task({"scenario": "crossing_3uav", "max_steps": 50})
    env = task.get_env_fun(num_envs=1, continuous_actions=True, seed=0, device="cpu")()
    assert task.group_map(env) == {"uav": ["uav_0", "uav_1", "uav_2"]}
    assert task.max_steps(env) == 50
    assert task.state_spec(env) is not None and "state" in task.state_spec(env).keys()
    assert list(task.observation_spec(env)["uav"].keys()) == ["observation"]
    with pytest.raises(ValueError, match="unknown keys"):
        ApfMarlTask.SCENARIO.get_task({"scenario": "crossing_3uav", "steps": 3}).get_env_fun(1, True, 0, "cpu")


def test_mappo_trains_an_iteration_on_it(tmp_path):
    """MAPPO with its centralised critic on the global state: BenchMARL's Experiment runs."""
    from benchmarl.algorithms import MappoConfig
    from benchmarl.experiment import Experiment, ExperimentConfig
    from benchmarl.models.mlp import MlpConfig

    config = ExperimentConfig.get_from_yaml()
    config.max_n_iters = 2
    config.max_n_frames = None
    config.on_policy_collected_frames_per_batch = 200
    config.on_policy_n_envs_per_worker = 2
    config.on_policy_n_minibatch_iters = 1
    config.on_policy_minibatch_size = 100
    config.evaluation = False
    config.loggers = []
    config.create_json = False
    config.checkpoint_interval = 0
    config.save_folder = str(tmp_path)
    config.sampling_device = config.train_device = config.buffer_device = "cpu"
    task = ApfMarlTask.SCENARIO.get_task({"scenario": "crossing_3uav", "max_steps": 100})
    experiment = Experiment(task=task, algorithm_config=MappoConfig.get_from_yaml(),
                            model_config=MlpConfig.get_from_yaml(), critic_model_config=MlpConfig.get_from_yaml(),
                            seed=0, config=config)
    experiment.run()
    assert experiment.n_iters_performed == 2
    assert experiment.total_frames == 400


def test_the_example_runs(capsys):
    import runpy
    from pathlib import Path

    runpy.run_path(str(Path(__file__).resolve().parents[2] / "examples" / "benchmarl_mappo.py"), run_name="__main__")
    assert "2 iterations, 400 frames" in capsys.readouterr().out
