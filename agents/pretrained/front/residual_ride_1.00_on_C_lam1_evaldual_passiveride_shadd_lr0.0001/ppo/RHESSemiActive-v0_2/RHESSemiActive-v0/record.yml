road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -904.6307776386144
mean_power_w: 6.603978066751939
rms_body_accel_mps2: 0.8621282849886879
host: x86_64 torch 2.13.0+cpu AVX512
