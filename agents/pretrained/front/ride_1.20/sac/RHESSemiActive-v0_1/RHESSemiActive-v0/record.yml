road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1447.193502879052
mean_power_w: 10.361576614975457
rms_body_accel_mps2: 1.0889761788837045
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1447.784279913617
