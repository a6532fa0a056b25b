road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -873.7197464101993
mean_power_w: 4.143217851635599
rms_body_accel_mps2: 0.8263865609518025
host: x86_64 torch 2.13.0+cpu AVX512
