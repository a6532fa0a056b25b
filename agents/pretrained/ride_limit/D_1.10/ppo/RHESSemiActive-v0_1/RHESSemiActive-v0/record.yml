road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -951.032361050256
mean_power_w: 7.92778244821322
rms_body_accel_mps2: 0.8926334638277562
host: x86_64 torch 2.13.0+cpu AVX2
