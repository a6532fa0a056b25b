road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -858.3725029333103
mean_power_w: 3.164681011627231
rms_body_accel_mps2: 0.8104039310679078
host: x86_64 torch 2.13.0+cpu AVX512
