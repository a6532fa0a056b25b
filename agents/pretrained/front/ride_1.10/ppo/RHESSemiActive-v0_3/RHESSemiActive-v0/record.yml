road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1093.1990882844755
mean_power_w: 3.57054728311833
rms_body_accel_mps2: 0.9106217819792389
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1093.2019792411668
