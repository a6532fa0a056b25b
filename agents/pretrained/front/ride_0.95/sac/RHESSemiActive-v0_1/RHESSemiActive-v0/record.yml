road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -945.4254012252212
mean_power_w: 0.639354969407453
rms_body_accel_mps2: 0.8239230383527555
replays:
  x86_64 torch 2.13.0+cpu AVX2: -945.4300157203384
