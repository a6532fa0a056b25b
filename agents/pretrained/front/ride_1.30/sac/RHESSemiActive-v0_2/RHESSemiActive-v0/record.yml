road_class: C
speed: 10.0
seed: 1000000
env_kwargs:
  load_jump: resolve
  opening_exponent: 3.0
episode_reward: -1286.8557664779346
mean_power_w: 6.830697685089327
rms_body_accel_mps2: 1.0085730601818164
replays:
  x86_64 torch 2.13.0+cpu AVX2: -1287.021355946435
