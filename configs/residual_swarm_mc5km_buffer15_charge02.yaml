# residual_swarm_mc5km_buffer15 with an L1 charge on the residual's output, residual_charge
# -0.02 per step times |r_v| + |r_w| + |r_mu| (docs/training.md, "Residual charge"). One change;
# residual_swarm_mc5km_buffer15 is its ablation row, residual_swarm_mc5km_buffer15_charge10 its twin
# (the same change at five times the weight). Declared with its twin after the buffer15
# recipes' development rows and before either trained. Why: flown as trained on three
# development fields, the negotiated APF commands within 0.1 m/s of its maximum speed on about
# 80 % of the swarm steps, where a positive speed correction is cut off by the bound and costs
# nothing; the buffer15 residuals' speed outputs sat at +0.07 to +0.23 (+0.37 trained on v and
# omega only), hardly lower where the base flew slower or near an obstacle
# (examples/residual_outputs.py). A charge on the output makes the cheapest correction 0 wherever
# none pays for itself. At -0.1, staying 100 steps at |r| = 1 costs what one step inside the 15 m
# buffer does (-10); -0.02 is gentler.
#   apf-marl train --config configs/<this>.yaml --seed S --out baselines/rl/<this>_seedS
#
# Rule, fixed before any field is flown with either: the buffer15 recipes' rule (the first 60
# development fields of monte_carlo_5km_swarm at N = 8, link delay 0.1 s, no drops; every seed at
# least 56 safe successes and 58 successes, the three together more than 170 safe successes; the
# negotiated APF has 55 and 60). If both pass, only the one with more safe successes flies the
# 100 test fields at N = 8 (on a tie: charge10), scored on safe success, McNemar against the
# negotiated APF on the same fields. Otherwise no test field is flown.
algo: ppo
scenario: train_swarm_5km
scenario_overrides: {rewards: {buffer: 15.0, clearance: -10.0, separation: -3.0}}
residual: negotiated_apf
alpha: 0.2
timesteps: 1000000
seed: 0
n_envs: 8
checkpoint_every: 500000
learning_rate: 0.0003
n_steps: 128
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
residual_charge: -0.02
