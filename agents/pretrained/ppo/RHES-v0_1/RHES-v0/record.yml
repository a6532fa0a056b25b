road_class: C
speed: 10.0
seed: 1000000
episode_reward: 536.9802815343626
mean_power_w: 30.50744259338464
rms_body_accel_mps2: 2.204455332464424
replays:
  x86_64 torch 2.13.0+cpu AVX2: 537.0493938739892
