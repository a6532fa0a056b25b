road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -941.3040904122055
mean_power_w: 7.85472294977178
rms_body_accel_mps2: 0.8881270241189425
host: x86_64 torch 2.13.0+cpu AVX2
