road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -958.5663925059471
mean_power_w: 5.7850842434940635
rms_body_accel_mps2: 0.8767076859294277
host: x86_64 torch 2.13.0+cpu AVX512
