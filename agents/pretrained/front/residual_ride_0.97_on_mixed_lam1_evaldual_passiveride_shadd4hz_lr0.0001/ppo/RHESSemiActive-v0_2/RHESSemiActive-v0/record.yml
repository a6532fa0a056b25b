road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -870.7356985869881
mean_power_w: 4.0962237403388
rms_body_accel_mps2: 0.8246628070117532
host: x86_64 torch 2.13.0+cpu AVX512
