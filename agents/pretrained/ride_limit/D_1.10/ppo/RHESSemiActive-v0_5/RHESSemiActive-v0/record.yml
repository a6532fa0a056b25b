road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -983.0088529029456
mean_power_w: 7.31511157401356
rms_body_accel_mps2: 0.8999085847395766
host: x86_64 torch 2.13.0+cpu AVX512
