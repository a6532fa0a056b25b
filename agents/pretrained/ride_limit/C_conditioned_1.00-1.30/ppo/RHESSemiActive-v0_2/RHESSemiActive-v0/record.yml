road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -938.5323072852353
mean_power_w: 6.622258662027792
rms_body_accel_mps2: 0.8760907696900744
host: x86_64 torch 2.13.0+cpu AVX512
