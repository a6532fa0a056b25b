road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1188.3750307203975
mean_power_w: 12.609738172166669
rms_body_accel_mps2: 1.0187849650206682
host: x86_64 torch 2.13.0+cpu AVX512
