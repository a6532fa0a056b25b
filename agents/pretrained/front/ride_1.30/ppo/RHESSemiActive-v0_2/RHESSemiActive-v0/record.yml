road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1160.5078374419008
mean_power_w: 16.262527696269316
rms_body_accel_mps2: 1.0369818233691872
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1160.4607826686888
