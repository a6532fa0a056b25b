road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -916.3311352208772
mean_power_w: 5.046095185530522
rms_body_accel_mps2: 0.8527485406105879
host: x86_64 torch 2.13.0+cpu AVX2
