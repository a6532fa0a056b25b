road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1137.3650130640738
mean_power_w: 13.874132434742966
rms_body_accel_mps2: 1.0107463735752216
host: x86_64 torch 2.13.0+cpu AVX2
