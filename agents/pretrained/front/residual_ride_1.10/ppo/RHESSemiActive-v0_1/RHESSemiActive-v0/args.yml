algo: ppo
env: RHESSemiActive-v0
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
seed: 0
n_timesteps: 1000000
gym_packages:
- rhes_gym
log_folder: /work/main/runs/front
trained_by: train.py
