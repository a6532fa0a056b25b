road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -981.2735560399854
mean_power_w: 9.389875035744048
rms_body_accel_mps2: 0.9170897362901805
host: x86_64 torch 2.13.0+cpu AVX2
