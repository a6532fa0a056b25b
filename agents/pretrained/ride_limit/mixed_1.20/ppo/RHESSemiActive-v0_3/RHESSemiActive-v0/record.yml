road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1219.990018876314
mean_power_w: 14.96501919137338
rms_body_accel_mps2: 1.0474357940057848
host: x86_64 torch 2.13.0+cpu AVX512
