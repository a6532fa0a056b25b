road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -966.7315388643901
mean_power_w: 4.442988211739094
rms_body_accel_mps2: 0.8679889280756743
replays:
  x86_64 torch 2.13.0+cpu AVX2: -966.7330696071717
