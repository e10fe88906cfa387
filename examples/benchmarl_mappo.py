"""BenchMARL: two MAPPO iterations on crossing_3uav, apf-marl registered as a task of its own.

    make test-benchmarl                          (BenchMARL lives in its own venv: .venv-benchmarl)
    .venv-benchmarl/bin/python examples/benchmarl_mappo.py
"""

import tempfile

from benchmarl.algorithms import MappoConfig
from benchmarl.experiment import Experiment, ExperimentConfig
from benchmarl.models.mlp import MlpConfig

from apf_marl.integrations.benchmarl import ApfMarlTask

config = ExperimentConfig.get_from_yaml()
config.max_n_iters, config.max_n_frames = 2, None
config.on_policy_collected_frames_per_batch, config.on_policy_n_envs_per_worker = 200, 2
config.on_policy_n_minibatch_iters, config.on_policy_minibatch_size = 1, 100
config.evaluation, config.loggers, config.create_json, config.checkpoint_interval = False, [], False, 0
config.sampling_device = config.train_device = config.buffer_device = "cpu"
config.save_folder = tempfile.mkdtemp()
task = ApfMarlTask.SCENARIO.get_task({"scenario": "crossing_3uav", "max_steps": 100})
experiment = Experiment(task=task, algorithm_config=MappoConfig.get_from_yaml(), model_config=MlpConfig.get_from_yaml(),
                        critic_model_config=MlpConfig.get_from_yaml(), seed=0, config=config)
experiment.run()
print(f"MAPPO on apf-marl: {experiment.n_iters_performed} iterations, {experiment.total_frames} frames")
