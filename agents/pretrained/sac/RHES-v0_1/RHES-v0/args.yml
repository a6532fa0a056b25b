algo: sac
env: RHES-v0
env_kwargs: {}
seed: 0
n_timesteps: 60000
gym_packages:
- rhes_gym
log_folder: runs
trained_by: train.py
