algo: ppo
env: RHESSemiActive-v0
env_kwargs: {}
seed: 0
n_timesteps: 1400000
gym_packages:
- rhes_gym
log_folder: /tmp/probe/fbA
trained_by: train.py
