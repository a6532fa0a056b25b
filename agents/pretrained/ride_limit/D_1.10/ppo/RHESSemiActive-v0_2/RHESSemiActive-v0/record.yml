road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -969.2356594787339
mean_power_w: 7.911982029589478
rms_body_accel_mps2: 0.8996807857947617
host: x86_64 torch 2.13.0+cpu AVX2
