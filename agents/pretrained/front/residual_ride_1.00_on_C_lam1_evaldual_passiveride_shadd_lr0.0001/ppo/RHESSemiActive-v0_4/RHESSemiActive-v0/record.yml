road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  opening_exponent: 3.0
  load_jump: resolve
episode_reward: -893.9917038755342
mean_power_w: 5.949151943867711
rms_body_accel_mps2: 0.8517617572933366
host: x86_64 torch 2.13.0+cpu AVX512
