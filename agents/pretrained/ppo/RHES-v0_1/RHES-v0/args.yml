algo: ppo
env: RHES-v0
env_kwargs: {}
seed: 0
n_timesteps: 300000
gym_packages:
- rhes_gym
log_folder: runs
trained_by: train.py
