road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1062.8423502567564
mean_power_w: 3.5527704611037763
rms_body_accel_mps2: 0.8985977129070364
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1062.8432042024228
