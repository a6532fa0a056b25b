road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -855.372458042316
mean_power_w: 3.2478666223999664
rms_body_accel_mps2: 0.8098969077041808
host: x86_64 torch 2.13.0+cpu AVX512
