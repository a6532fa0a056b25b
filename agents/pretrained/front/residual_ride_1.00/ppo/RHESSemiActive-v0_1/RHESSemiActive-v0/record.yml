road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -928.7566641286218
mean_power_w: 3.913668300345592
rms_body_accel_mps2: 0.8475030420121139
replays:
  x86_64 torch 2.13.0+cpu AVX2: -928.7590265616442
