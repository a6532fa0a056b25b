algo: sac
env: RHESSemiActive-v0
env_kwargs:
  road_classes:
  - A
  - B
  - C
  - D
  - mixed
  load_jump: resolve
  opening_exponent: 3.0
seed: 1
n_timesteps: 60000
gym_packages:
- rhes_gym
log_folder: /work/main/runs/front
trained_by: train.py
