road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -973.2170491474138
mean_power_w: 9.794260689913184
rms_body_accel_mps2: 0.917430014814465
host: x86_64 torch 2.13.0+cpu AVX512
