road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1790.2249430711288
mean_power_w: 12.5433123462693
rms_body_accel_mps2: 1.209408457055087
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1790.2248513669736
