road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -920.0991576576082
mean_power_w: 0.6015848679866548
rms_body_accel_mps2: 0.8126138111837276
replays:
  x86_64 torch 2.13.0+cpu AVX2: -920.0994237092597
