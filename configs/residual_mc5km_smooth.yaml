# Ablation of configs/residual_gated_mc5km_smooth.yaml, declared with it before training: the
# same recipe (negotiated APF base, alpha 0.2, train_fields_2km_smooth's turning charge, 500 k
# agent-steps, seeds 0, 1, 2) without the residual gate, so the correction keeps its full
# authority next to obstacles and walls as residual_mc5km_rays's did. Flown on the test fields
# under the same rule as the gated recipe, and on the development fields beside it either way.
algo: ppo
scenario: train_fields_2km_smooth
residual: negotiated_apf
alpha: 0.2
timesteps: 500000
seed: 0
n_envs: 32
checkpoint_every: 100000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -1.5
net_arch: [128, 128]
bounds_features: true
surface_features: true
