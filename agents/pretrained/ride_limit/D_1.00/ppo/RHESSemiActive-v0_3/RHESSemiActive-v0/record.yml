road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -855.1430909019426
mean_power_w: 3.2408624818596645
rms_body_accel_mps2: 0.8097290905894061
host: x86_64 torch 2.13.0+cpu AVX512
