road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -969.3657323256986
mean_power_w: 9.14542999672567
rms_body_accel_mps2: 0.9103881419609994
host: x86_64 torch 2.13.0+cpu AVX2
