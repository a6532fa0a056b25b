road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -994.3278214073304
mean_power_w: 9.754629185621136
rms_body_accel_mps2: 0.9251989470824579
host: x86_64 torch 2.13.0+cpu AVX2
