road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1187.969731716582
mean_power_w: 13.158026194902488
rms_body_accel_mps2: 1.0228442528335733
host: x86_64 torch 2.13.0+cpu AVX2
