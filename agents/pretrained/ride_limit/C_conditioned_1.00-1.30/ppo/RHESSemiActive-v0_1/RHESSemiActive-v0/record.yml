road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -930.733853620406
mean_power_w: 4.787518486071796
rms_body_accel_mps2: 0.8563443943118336
host: x86_64 torch 2.13.0+cpu AVX512
