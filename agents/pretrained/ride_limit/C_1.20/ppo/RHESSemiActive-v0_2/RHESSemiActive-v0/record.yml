road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1142.0376521690157
mean_power_w: 12.417836746499706
rms_body_accel_mps2: 1.0010694012861963
host: x86_64 torch 2.13.0+cpu AVX2
