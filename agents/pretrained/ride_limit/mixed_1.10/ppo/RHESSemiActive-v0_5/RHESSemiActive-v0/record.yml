road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
episode_reward: -985.3920766395182
mean_power_w: 8.491113290097424
rms_body_accel_mps2: 0.9109951515412592
host: x86_64 torch 2.13.0+cpu AVX512
