road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -943.2099837964801
mean_power_w: 3.7000058880211495
rms_body_accel_mps2: 0.8515545994962587
replays:
  x86_64 torch 2.13.0+cpu AVX2: -943.2093804596897
