road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1472.668292780979
mean_power_w: 19.375899868187055
rms_body_accel_mps2: 1.159681086118534
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1472.666520320423
