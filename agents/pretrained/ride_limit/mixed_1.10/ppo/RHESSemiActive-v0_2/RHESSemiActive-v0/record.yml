road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1005.2821783334609
mean_power_w: 8.349590202519092
rms_body_accel_mps2: 0.9174804840981041
host: x86_64 torch 2.13.0+cpu AVX2
