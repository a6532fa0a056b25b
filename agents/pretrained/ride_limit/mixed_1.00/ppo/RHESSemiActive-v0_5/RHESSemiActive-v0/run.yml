env_id: RHESSemiActive-v0
algo: ppo
seed: 4
conf_file: agents/hyperparams/ride_limit/ppo.yml
timesteps: 1000000
n_envs: 64
env_kwargs:
  opening_exponent: 3.0
  road_classes: mixed
hyperparams:
  policy: MlpPolicy
  n_envs: 64
  n_timesteps: 1000000
  normalize:
    norm_obs: true
    norm_reward: false
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_kwargs:
    opening_exponent: 3.0
  vec_env: batched
  eval_freq: 20000
  eval_roads: 16
  eval_roads_by_seed: false
  eval_classes: null
  critic_warmup: 200000
  ride_limit:
    kp: 20.0
    ki: 1.0
    kd: 10.0
    initial: 1.0
    base_roads: 12
    base_slack: 0.01
    margin_se: 0.0
    scale: 1.0
  env_wrapper:
  - agents.residual.ResidualRule:
      rule: SkyhookADDRule
      scale: 1.0
      crossover_hz: 4.0
      hard_bypass: 0.0
      hard_load: 200.0
      soft_bypass: 1.0
      soft_load: 500.0
eval_roads:
- - mixed
  - 2000500
- - mixed
  - 2000501
- - mixed
  - 2000502
- - mixed
  - 2000503
- - mixed
  - 2000504
- - mixed
  - 2000505
- - mixed
  - 2000506
- - mixed
  - 2000507
- - mixed
  - 2000508
- - mixed
  - 2000509
- - mixed
  - 2000510
- - mixed
  - 2000511
- - mixed
  - 2000512
- - mixed
  - 2000513
- - mixed
  - 2000514
- - mixed
  - 2000515
eval_freq: 20000
ride_limit:
  limit: 1.0
  settings:
    initial: 1.0
    base_roads: 12
    scale: 1.0
    base_slack: 0.01
    margin_se: 0.0
    kp: 20.0
    ki: 1.0
    kd: 10.0
  base: skyhook-ADD 4 Hz bypass 0/1 load 200
  base_candidates:
  - rule: skyhook-ADD 1.5 Hz bypass 0/0.5 load 200
    power_w: 6.118010205814102
    ride: 1.0240542644801731
  - rule: skyhook-ADD 1.5 Hz bypass 0/1 load 200
    power_w: 3.3406879640872407
    ride: 0.9584162682552101
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/0.5 load 200
    power_w: 5.368295583794673
    ride: 1.0225125370576553
  - rule: skyhook-ADD 1.5 Hz bypass 0.1/1 load 200
    power_w: 2.9279373808159934
    ride: 0.9613797981117383
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/0.5 load 200
    power_w: 4.406494307715381
    ride: 1.0367817471997036
  - rule: skyhook-ADD 1.5 Hz bypass 0.25/1 load 200
    power_w: 2.3287154703296444
    ride: 0.9763353016250327
  - rule: skyhook-ADD 2.5 Hz bypass 0/0.5 load 200
    power_w: 6.993882316057062
    ride: 1.0337269972216843
  - rule: skyhook-ADD 2.5 Hz bypass 0/1 load 200
    power_w: 4.094539984154108
    ride: 0.9679186994695045
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/0.5 load 200
    power_w: 5.983694852317517
    ride: 1.0295685312759706
  - rule: skyhook-ADD 2.5 Hz bypass 0.1/1 load 200
    power_w: 3.494121335190396
    ride: 0.964708693724808
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/0.5 load 200
    power_w: 4.749528441714387
    ride: 1.0399422289550069
  - rule: skyhook-ADD 2.5 Hz bypass 0.25/1 load 200
    power_w: 2.7163964873175384
    ride: 0.976707964648679
  - rule: skyhook-ADD 4 Hz bypass 0/0.5 load 200
    power_w: 7.9961392855973585
    ride: 1.050955369358536
  - rule: skyhook-ADD 4 Hz bypass 0/1 load 200
    power_w: 4.843882036049832
    ride: 0.9821825770001046
  - rule: skyhook-ADD 4 Hz bypass 0.1/0.5 load 200
    power_w: 6.662946067417482
    ride: 1.0418202243093069
  - rule: skyhook-ADD 4 Hz bypass 0.1/1 load 200
    power_w: 4.09218669581094
    ride: 0.9760193145395144
  - rule: skyhook-ADD 4 Hz bypass 0.25/0.5 load 200
    power_w: 5.056726082928185
    ride: 1.0447797354817026
  - rule: skyhook-ADD 4 Hz bypass 0.25/1 load 200
    power_w: 3.089725713433417
    ride: 0.9843116304567483
  - rule: skyhook bypass 0/1 load 20
    power_w: 3.790807282739378
    ride: 1.1035244748107111
  - rule: skyhook bypass 0.25/1 load 20
    power_w: 1.967644499548163
    ride: 1.027030761031348
  - rule: skyhook bypass 0/0.5 load 20
    power_w: 7.026512523948898
    ride: 1.2136659396035434
  - rule: skyhook bypass 0.25/0.5 load 20
    power_w: 3.176495157035982
    ride: 1.0936952382759388
  - rule: skyhook bypass 0/1 load 200
    power_w: 7.816638894598184
    ride: 1.0539174266961109
  - rule: skyhook bypass 0.25/1 load 200
    power_w: 4.201929416468746
    ride: 1.0182517276473826
  - rule: skyhook bypass 0/0.5 load 200
    power_w: 11.189906852623865
    ride: 1.1136649349497958
  - rule: skyhook bypass 0.25/0.5 load 200
    power_w: 5.907686854975687
    ride: 1.0670294681840478
  - rule: skyhook bypass 0/1 load 500
    power_w: 6.726115427050114
    ride: 1.0435272032157048
  - rule: skyhook bypass 0.25/1 load 500
    power_w: 3.6929236309355153
    ride: 1.0213499416478304
  - rule: skyhook bypass 0/0.5 load 500
    power_w: 8.893150800024713
    ride: 1.0981786590451033
  - rule: skyhook bypass 0.25/0.5 load 500
    power_w: 4.908101103596755
    ride: 1.064905188215832
  - rule: groundhook bypass 0/1 load 20
    power_w: 7.383126729258684
    ride: 1.376443634150824
  - rule: groundhook bypass 0.25/1 load 20
    power_w: 2.5743391715932753
    ride: 1.1746802619225991
  - rule: groundhook bypass 0/0.5 load 20
    power_w: 11.751815752438148
    ride: 1.470180878524143
  - rule: groundhook bypass 0.25/0.5 load 20
    power_w: 3.3211504398821803
    ride: 1.1719440772517806
  - rule: groundhook bypass 0/1 load 200
    power_w: 14.770752659408055
    ride: 1.2426828733487527
  - rule: groundhook bypass 0.25/1 load 200
    power_w: 6.434097301889364
    ride: 1.1471228316699758
  - rule: groundhook bypass 0/0.5 load 200
    power_w: 17.43978987573183
    ride: 1.2430426439713897
  - rule: groundhook bypass 0.25/0.5 load 200
    power_w: 7.2467138401938955
    ride: 1.132040609983308
  - rule: groundhook bypass 0/1 load 500
    power_w: 11.23156583836142
    ride: 1.2145767572777066
  - rule: groundhook bypass 0.25/1 load 500
    power_w: 5.343915952512109
    ride: 1.1369795575803945
  - rule: groundhook bypass 0/0.5 load 500
    power_w: 12.487539927270078
    ride: 1.2115814282210664
  - rule: groundhook bypass 0.25/0.5 load 500
    power_w: 5.7970566923789635
    ride: 1.1262927754283567
  - rule: fixed load=50 bypass=0
    power_w: 34.90294235250864
    ride: 1.6434972206445473
  - rule: fixed load=50 bypass=0.02
    power_w: 28.38681752778767
    ride: 1.5526394964633816
  - rule: fixed load=50 bypass=0.05
    power_w: 21.598888836028564
    ride: 1.446882645830058
  - rule: fixed load=50 bypass=0.1
    power_w: 14.619085839556883
    ride: 1.3240253087995204
  - rule: fixed load=50 bypass=0.15
    power_w: 10.486431665269123
    ride: 1.245883018546618
  - rule: fixed load=50 bypass=0.25
    power_w: 6.037820192078889
    ride: 1.1529782223882103
  - rule: fixed load=50 bypass=0.5
    power_w: 2.2069403881820295
    ride: 1.0857424311897483
  - rule: fixed load=50 bypass=1
    power_w: 0.6067259857767587
    ride: 1.0803309841779911
  - rule: fixed load=200 bypass=0
    power_w: 24.814819323299286
    ride: 1.2753620265489627
  - rule: fixed load=200 bypass=0.02
    power_w: 22.37594985109376
    ride: 1.2544216317948766
  - rule: fixed load=200 bypass=0.05
    power_w: 19.251057302381057
    ride: 1.2258224172420795
  - rule: fixed load=200 bypass=0.1
    power_w: 15.166340871711727
    ride: 1.185184461184715
  - rule: fixed load=200 bypass=0.15
    power_w: 12.152113535671793
    ride: 1.156546118110692
  - rule: fixed load=200 bypass=0.25
    power_w: 8.077203953282185
    ride: 1.1180528559678127
  - rule: fixed load=200 bypass=0.5
    power_w: 3.4056074085710475
    ride: 1.0793017551895714
  - rule: fixed load=200 bypass=1
    power_w: 0.963552409898672
    ride: 1.0824181375609518
  - rule: fixed load=500 bypass=0
    power_w: 15.125506310672472
    ride: 1.2085987567661378
  - rule: fixed load=500 bypass=0.02
    power_w: 13.982647082644895
    ride: 1.1961385472024872
  - rule: fixed load=500 bypass=0.05
    power_w: 12.481031705909267
    ride: 1.1788626101561157
  - rule: fixed load=500 bypass=0.1
    power_w: 10.41792616485013
    ride: 1.1583367791370633
  - rule: fixed load=500 bypass=0.15
    power_w: 8.738434283878997
    ride: 1.1387960508221584
  - rule: fixed load=500 bypass=0.25
    power_w: 6.221277035263625
    ride: 1.1122754939586617
  - rule: fixed load=500 bypass=0.5
    power_w: 2.93060703973091
    ride: 1.0812175861533488
  - rule: fixed load=500 bypass=1
    power_w: 0.8924613039192552
    ride: 1.0846982221653532
  passive_accel_mps2: 0.9269218358927589
  reward_reference:
    road_power_w: 60.082959499904796
    passive_accel_mps2: 0.969327314706546
  best_ride: 0.9931338832902931
  best_within_limit: true
versions:
  rhes_gym: 0.5.0
  python: 3.11.7
  torch: 2.13.0+cpu
  stable_baselines3: 2.9.2
wall_time_s: 168.4
trained_timesteps: 1003520
best_eval_reward: -951.0551388837218
best_eval_score: 4.852531663928503
shipped_from:
  run: runs/ride_limit/ppo/mixed_1.00_s4
  model: best_model.zip
