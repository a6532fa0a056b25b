road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -943.1310261657677
mean_power_w: 2.4066218935357093
rms_body_accel_mps2: 0.8395612232175097
replays:
  x86_64 torch 2.13.0+cpu AVX2: -943.1133424248471
