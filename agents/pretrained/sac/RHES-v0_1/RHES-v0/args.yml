algo: sac
env: RHES-v0
env_kwargs:
  road_classes:
  - A
  - B
  - C
  - D
  - mixed
seed: 0
n_timesteps: 60000
gym_packages:
- rhes_gym
log_folder: /work/runs/ship
trained_by: train.py
