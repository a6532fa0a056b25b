road_class: C
speed: 10.0
seed: 1000000
episode_reward: 539.6837280078939
mean_power_w: 30.742658943110655
rms_body_accel_mps2: 2.2243905903900676
replays:
  x86_64 torch 2.13.0+cpu AVX2: 539.7604785248471
