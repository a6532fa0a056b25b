road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -983.0051312445779
mean_power_w: 8.650825960568936
rms_body_accel_mps2: 0.9114390448196477
host: x86_64 torch 2.13.0+cpu AVX2
