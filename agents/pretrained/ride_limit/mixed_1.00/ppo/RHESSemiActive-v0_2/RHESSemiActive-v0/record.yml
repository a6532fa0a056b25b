road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -871.7499504691041
mean_power_w: 4.116677839495689
rms_body_accel_mps2: 0.8252915578004829
host: x86_64 torch 2.13.0+cpu AVX2
