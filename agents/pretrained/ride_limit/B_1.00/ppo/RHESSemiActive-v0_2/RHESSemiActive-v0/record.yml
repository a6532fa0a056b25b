road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -982.9013335116853
mean_power_w: 4.9762749001934425
rms_body_accel_mps2: 0.8793087977825257
host: x86_64 torch 2.13.0+cpu AVX2
