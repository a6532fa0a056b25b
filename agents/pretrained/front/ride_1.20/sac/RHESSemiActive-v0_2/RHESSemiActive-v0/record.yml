road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1416.3597080614786
mean_power_w: 17.318585421357785
rms_body_accel_mps2: 1.1282070912598752
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1416.2642583606507
