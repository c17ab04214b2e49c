gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_contract_moderate_right
scenario_file: scenarios/ong2019/unilateral/pf_contract_moderate_right.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 41.49449034035347
speed_m_s: 1.3831496780117825
steps: 51
initial_com_height_m: 0.9670055784484327
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 8.204508701078591
  cost_of_transport:
    value: 7.8255321794591115
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.2969345434865144
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 1.3971322690833115
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 24407.18353801981
  step_speeds_m_s:
  - 1.2478644909066372
  - 1.4613958073515316
  - 1.4045996013841044
  - 1.4598066773941876
  - 1.3496633736264603
  - 1.4946339177015893
  - 1.3382123399781967
  - 1.4196434195697925
  - 1.3332536752289654
  - 1.4789648237712247
  - 1.3175060069404083
  - 1.4124305521639635
  - 1.326358909312246
  - 1.466106487577737
  - 1.3270809822513745
  - 1.4231354520297492
  - 1.3273406381713269
  - 1.4624693117741399
  - 1.3277642136019623
  - 1.4306216996634122
  - 1.3287835932522383
  - 1.4515781125504659
  - 1.3235371055123692
  - 1.436374784298409
  - 1.3328716727421182
  - 1.456467211309413
  - 1.3323988791123058
  - 1.4377993294560525
  - 1.3325769753734384
  - 1.4566277433117267
  - 1.3325590094451334
  - 1.4384519891788563
  - 1.3287149661255944
  - 1.4498476671222558
  - 1.3301567832239123
  - 1.4403776462998796
  - 1.3316712798380688
  - 1.4530942959819204
  - 1.3273747440773924
  - 1.4396112279088373
  - 1.3356523201595325
  - 1.4570386743521924
  - 1.330643123916811
  - 1.4424903606075559
  - 1.3369317302314137
  - 1.4583125516342303
  - 1.3328342512585503
  - 1.4432340570051683
  - 1.3344378199472073
  - 1.454221840123402
  - 1.331191221023866
  - 1.3499800628721357
convergence:
- set: 1
  run: 0
  best: 9.50320635377178
  generations: 300
  within_1_percent_at: 285
- set: 1
  run: 1
  best: 8.33586768549047
  generations: 300
  within_1_percent_at: 223
- set: 1
  run: 2
  best: 8.204508701078591
  generations: 300
  within_1_percent_at: 280
spread:
  set: 1
  runs: 3
  analysed: 3
  J:
    "n": 3
    mean: 8.681194246780281
    sd: 0.7149067937338991
    min: 8.204508701078591
    max: 9.50320635377178
  measures:
  - measure: speed
    unit: m/s
    best: 1.383281002089814
    runs:
      "n": 3
      mean: 1.2713189316539175
      sd: 0.09963640053433809
      min: 1.1924079291612528
      max: 1.383281002089814
  - measure: stance
    unit: "% cycle"
    best: 58.75544507230986
    runs:
      "n": 3
      mean: 58.02891118209427
      sd: 1.3789736416906093
      min: 56.43858283499649
      max: 58.89270563897644
  - measure: step_length
    unit: m
    best: 0.8150405789617916
    runs:
      "n": 3
      mean: 0.6799520643862079
      sd: 0.17870900418848515
      min: 0.4773144020026759
      max: 0.8150405789617916
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 1.3846017676653095
    runs:
      "n": 3
      mean: 1.0694286167415499
      sd: 0.4617658239613489
      min: 0.5393811844352289
      max: 1.3846017676653095
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: 3.6593687221883013
    runs:
      "n": 3
      mean: -4.568601102036056
      sd: 8.558915134956738
      min: -13.4239373738485
      max: 3.6593687221883013
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 32.33400335992219
    runs:
      "n": 3
      mean: 31.93134298563187
      sd: 8.833449947334453
      min: 22.903448549624333
      max: 40.55657704734907
