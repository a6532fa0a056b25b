road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1223.7936856935282
mean_power_w: 14.033073845520894
rms_body_accel_mps2: 1.041747878639881
host: x86_64 torch 2.13.0+cpu AVX2
