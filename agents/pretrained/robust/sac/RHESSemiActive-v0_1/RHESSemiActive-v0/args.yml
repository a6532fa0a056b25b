algo: sac
env: RHESSemiActive-v0
env_kwargs:
  road_classes:
  - A
  - B
  - C
  - D
  - mixed
  randomize:
    car__m_s:
    - 300.0
    - 450.0
    car__k_t:
    - 150000.0
    - 210000.0
    generator__k_g:
    - 0.25
    - 0.35
    motor__displacement:
    - 5.0e-06
    - 6.5e-06
seed: 0
n_timesteps: 100000
gym_packages:
- rhes_gym
log_folder: runs
trained_by: train.py
