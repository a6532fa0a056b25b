road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1172.9232837818295
mean_power_w: 11.136643725472224
rms_body_accel_mps2: 1.0019753566173017
host: x86_64 torch 2.13.0+cpu AVX512
