road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1000.2371360557012
mean_power_w: 9.579113269330394
rms_body_accel_mps2: 0.9259745812741904
host: x86_64 torch 2.13.0+cpu AVX2
