road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1214.0975691763342
mean_power_w: 4.006018357815402
rms_body_accel_mps2: 0.9599858900022729
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1211.91559037915
