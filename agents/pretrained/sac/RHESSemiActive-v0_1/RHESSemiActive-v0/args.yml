algo: sac
env: RHESSemiActive-v0
env_kwargs:
  road_classes:
  - A
  - B
  - C
  - D
  - mixed
seed: 0
n_timesteps: 100000
gym_packages:
- rhes_gym
log_folder: /work/scratch/ship_sac
trained_by: train.py
