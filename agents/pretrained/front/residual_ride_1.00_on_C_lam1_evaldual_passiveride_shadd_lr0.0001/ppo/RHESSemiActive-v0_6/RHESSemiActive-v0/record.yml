road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -907.3114786475146
mean_power_w: 5.682662719952053
rms_body_accel_mps2: 0.8548414247648572
host: x86_64 torch 2.13.0+cpu AVX512
