road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -969.8645130282728
mean_power_w: 4.240437729278971
rms_body_accel_mps2: 0.8674408844027118
replays:
  x86_64 torch 2.13.0+cpu AVX2: -964.9065028896052
