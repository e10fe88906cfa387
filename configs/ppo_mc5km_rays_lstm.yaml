# RecurrentPPO from scratch with the surface features, declared before training: ppo_mc5km_rays's
# recipe (same training fields, rewards, inputs, MLP, PPO settings, budget of 2 M agent-steps and
# checkpoints) with an LSTM of 128 between the inputs and the MLP (sb3-contrib's RecurrentPPO, an
# LSTM each for the actor and the critic). Aim: the stalls in U-shapes, where a memoryless policy
# sees the same inputs on the way in and on the way out. ppo_mc5km_rays is its ablation row.
# Rule, fixed before any field was flown with it: its seeds are flown on the 300 test fields
# only if their mean safe success on 40 development fields beats ppo_mc5km_rays's (57.5 %).
# Their checkpoints (0.5, 1, 1.5, 2 M) are chosen on the same 40 fields with apf-marl select, and
# the kept ones flown on the test fields only if their mean beats ppo_mc5km_rays_devsel's kept
# checkpoints on those fields (87 of 120 = 72.5 %). Both rules added before any field was flown.
algo: recurrent_ppo
scenario: train_fields_2km
timesteps: 2000000
seed: 0
n_envs: 32
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 256
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
log_std_init: -0.5
net_arch: [128, 128]
lstm_hidden_size: 128
bounds_features: true
surface_features: true
