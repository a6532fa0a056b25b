road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -977.4160044301169
mean_power_w: 7.760893531160499
rms_body_accel_mps2: 0.9015819521604583
host: x86_64 torch 2.13.0+cpu AVX512
