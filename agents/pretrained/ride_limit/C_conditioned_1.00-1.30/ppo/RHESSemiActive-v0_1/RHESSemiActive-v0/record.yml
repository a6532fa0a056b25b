road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -903.2579076711309
mean_power_w: 5.374171556315418
rms_body_accel_mps2: 0.850330432189628
host: x86_64 torch 2.13.0+cpu AVX512
