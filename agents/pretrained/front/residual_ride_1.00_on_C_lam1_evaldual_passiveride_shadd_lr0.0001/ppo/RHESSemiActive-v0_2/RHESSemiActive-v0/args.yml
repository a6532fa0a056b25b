algo: ppo
env: RHESSemiActive-v0
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
  road_classes: C
seed: 1
n_timesteps: 1000000
gym_packages:
- rhes_gym
log_folder: /work/main/runs/front_per_class
trained_by: train.py
