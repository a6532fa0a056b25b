algo: ppo
env: RHES-v0
env_kwargs: {}
seed: 0
n_timesteps: 1000000
gym_packages:
- rhes_gym
log_folder: /work/runs/ship
trained_by: train.py
