road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1005.4685546280548
mean_power_w: 8.700399361125703
rms_body_accel_mps2: 0.9205369910692531
host: x86_64 torch 2.13.0+cpu AVX512
