"""TorchRL: a random-policy rollout on ring_swap_6uav in which each UAV's episode ends at its own step.

    python examples/torchrl_rollout.py          (needs the torchrl extra)
"""

from apf_marl.integrations.torchrl import torchrl_env

env = torchrl_env("ring_swap_6uav", seed=0)
rollout = env.rollout(1500, break_when_any_done=False)
done = rollout["next", "uav", "done"].squeeze(-1)
first = done.float().argmax(dim=0).tolist()
print(f"{rollout.batch_size[0]} steps; each UAV's first done at steps {first}; "
      f"global state {tuple(rollout['state'].shape)}")
