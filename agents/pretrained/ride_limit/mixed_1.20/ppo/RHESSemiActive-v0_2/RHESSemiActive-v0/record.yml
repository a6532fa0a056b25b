road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1216.7759794021017
mean_power_w: 12.097087458893943
rms_body_accel_mps2: 1.0246942746091412
host: x86_64 torch 2.13.0+cpu AVX2
