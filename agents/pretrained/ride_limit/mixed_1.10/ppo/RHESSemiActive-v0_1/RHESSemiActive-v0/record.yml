road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -972.0456517328169
mean_power_w: 8.660445696148246
rms_body_accel_mps2: 0.9072586038697658
host: x86_64 torch 2.13.0+cpu AVX2
