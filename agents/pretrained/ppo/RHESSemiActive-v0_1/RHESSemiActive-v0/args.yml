algo: ppo
env: RHESSemiActive-v0
env_kwargs: {}
seed: 0
n_timesteps: 1200000
gym_packages:
- rhes_gym
log_folder: /work/main/runs/learning_curves
trained_by: train.py
