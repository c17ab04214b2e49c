gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_weak_mild_right
scenario_file: scenarios/ong2019/unilateral/pf_weak_mild_right.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 30.29576325210388
speed_m_s: 1.0098587750701293
steps: 40
initial_com_height_m: 0.9603767908606811
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 6.382453227959802
  cost_of_transport:
    value: 6.055659702863282
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 2.220446049250313e-16
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 1.7916895953234275
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.5904982622478258
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 13789.760105055188
  step_speeds_m_s:
  - 1.3018018139151195
  - 0.998483596111931
  - 1.0375486853859857
  - 0.9392910048262462
  - 1.0524346715347788
  - 0.9790222453198388
  - 1.0587273544068256
  - 0.9554298368356642
  - 1.0508120389171332
  - 0.9664476605956993
  - 1.0624484897080926
  - 0.9730267582264461
  - 1.054916160994239
  - 0.9605711045034482
  - 1.056147624463847
  - 0.9632700599689409
  - 1.0529751385643438
  - 0.9635107418205998
  - 1.0606657990016448
  - 0.9676319543715179
  - 1.0521935661207908
  - 0.9621625948087061
  - 1.0608137003313887
  - 0.9665533858761223
  - 1.0483717367709011
  - 0.9569690636329414
  - 1.0618438119908724
  - 0.9744536298721409
  - 1.0537244046890266
  - 0.9610561658634549
  - 1.0608268232381575
  - 0.9667914721716592
  - 1.050551468817414
  - 0.9605856875026461
  - 1.0616407377414534
  - 0.968550918615886
  - 1.049558241145318
  - 0.9577205265413585
  - 1.0634571588430402
  - 0.9738399085484842
  - 1.0412128312048639
convergence:
- set: 1
  run: 0
  best: 6.382453227959802
  generations: 300
  within_1_percent_at: 272
- set: 1
  run: 1
  best: 6.787418280702344
  generations: 300
  within_1_percent_at: 293
- set: 1
  run: 2
  best: 6.779578404269345
  generations: 300
  within_1_percent_at: 292
spread:
  set: 1
  runs: 3
  analysed: 3
  J:
    "n": 3
    mean: 6.649816637643831
    sd: 0.2315766839386541
    min: 6.382453227959802
    max: 6.787418280702344
  measures:
  - measure: speed
    unit: m/s
    best: 1.006503610818609
    runs:
      "n": 3
      mean: 1.007111693825351
      sd: 0.01940628411009754
      min: 0.9880165977382386
      max: 1.0268148729192055
  - measure: stance
    unit: "% cycle"
    best: 61.03176202955802
    runs:
      "n": 3
      mean: 61.71982740649361
      sd: 0.9240058293555099
      min: 61.03176202955802
      max: 62.77005504005789
  - measure: step_length
    unit: m
    best: 0.7533524836823116
    runs:
      "n": 3
      mean: 0.7487890366155465
      sd: 0.015010123433644594
      min: 0.7320268083035013
      max: 0.7609878178608266
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 1.1572878469795986
    runs:
      "n": 3
      mean: 1.147265102130388
      sd: 0.008740751350278403
      min: 1.1412245681863369
      max: 1.1572878469795986
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: 11.825461099199373
    runs:
      "n": 3
      mean: 10.92188128214723
      sd: 1.4583032798582358
      min: 9.239519924371951
      max: 11.825461099199373
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 22.22603171722994
    runs:
      "n": 3
      mean: 22.44781550538859
      sd: 2.36362919371227
      min: 20.20289502815066
      max: 24.914519770785166
