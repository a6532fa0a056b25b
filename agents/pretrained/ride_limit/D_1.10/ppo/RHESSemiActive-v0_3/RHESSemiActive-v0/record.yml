road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -1008.4747529693484
mean_power_w: 9.721751784643734
rms_body_accel_mps2: 0.9303157176801592
host: x86_64 torch 2.13.0+cpu AVX2
