road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1122.2545258691807
mean_power_w: 4.9652975894689515
rms_body_accel_mps2: 0.9335947292714062
host: x86_64 torch 2.13.0+cpu AVX2
