road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -906.8195122539507
mean_power_w: 6.399863327591259
rms_body_accel_mps2: 0.8611745550856785
host: x86_64 torch 2.13.0+cpu AVX512
