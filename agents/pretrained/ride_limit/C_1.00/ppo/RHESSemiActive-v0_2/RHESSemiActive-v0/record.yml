road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -921.2251697408719
mean_power_w: 6.179345472509128
rms_body_accel_mps2: 0.865080642170228
host: x86_64 torch 2.13.0+cpu AVX2
