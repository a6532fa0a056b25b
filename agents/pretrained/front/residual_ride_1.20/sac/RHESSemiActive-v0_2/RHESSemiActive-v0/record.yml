road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1439.085008296847
mean_power_w: 11.37872437408933
rms_body_accel_mps2: 1.0936357461485162
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1439.1850325647968
