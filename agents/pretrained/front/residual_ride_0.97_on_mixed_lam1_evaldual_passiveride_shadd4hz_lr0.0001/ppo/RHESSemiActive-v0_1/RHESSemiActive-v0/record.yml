road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -877.6217454395962
mean_power_w: 4.3062287635449685
rms_body_accel_mps2: 0.8295929547355181
host: x86_64 torch 2.13.0+cpu AVX512
