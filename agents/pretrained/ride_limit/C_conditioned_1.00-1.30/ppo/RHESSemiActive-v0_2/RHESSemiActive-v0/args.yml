algo: ppo
env: RHESSemiActive-v0
env_kwargs:
  opening_exponent: 3.0
  road_classes: C
seed: 1
n_timesteps: 4000000
gym_packages:
- rhes_gym
log_folder: /tmp/probe
trained_by: train.py
