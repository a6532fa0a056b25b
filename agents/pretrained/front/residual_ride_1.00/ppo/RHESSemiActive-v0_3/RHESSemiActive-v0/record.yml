road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -946.6548869823633
mean_power_w: 4.1446809883094184
rms_body_accel_mps2: 0.8570509499510864
replays:
  x86_64 torch 2.13.0+cpu AVX2: -946.6553612011344
