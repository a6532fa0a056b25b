road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -933.3986191015941
mean_power_w: 7.411559140037732
rms_body_accel_mps2: 0.8810485095243837
host: x86_64 torch 2.13.0+cpu AVX512
