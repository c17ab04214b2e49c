gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_weak_moderate_right
scenario_file: scenarios/ong2019/unilateral/pf_weak_moderate_right.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 32.4915058182
speed_m_s: 1.08305019394
steps: 47
initial_com_height_m: 0.961041754179688
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 11.876319644843988
  cost_of_transport:
    value: 11.140722676058948
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 2.220446049250313e-16
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 3.0657698135583065e-6
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 2.942386648823358
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 27207.995893248823
  step_speeds_m_s:
  - 1.0589828099628134
  - 0.9322822737883796
  - 1.106593809448907
  - 1.0084795784400944
  - 1.1013265758055308
  - 1.032213950420051
  - 1.1441841444394811
  - 1.0529280208917344
  - 1.1383592672265166
  - 1.048556284382683
  - 1.1350331503731814
  - 1.0455809190893968
  - 1.1382413515303287
  - 1.0481137290003681
  - 1.136630292901061
  - 1.0469307966685082
  - 1.1380466130344906
  - 1.0498760915475038
  - 1.1398837137747833
  - 1.050577068622752
  - 1.1391563415024735
  - 1.05019860854335
  - 1.135990211909753
  - 1.0479348552079775
  - 1.13696510505182
  - 1.051882364248699
  - 1.13796533699201
  - 1.0495332886947435
  - 1.1409417761209228
  - 1.0523443352095498
  - 1.138026363677218
  - 1.0483762054971086
  - 1.1356716601221861
  - 1.0456556076281962
  - 1.1397634162572046
  - 1.0511215060771915
  - 1.1362911969719227
  - 1.0474803157544053
  - 1.1381588833984793
  - 1.0485646236573982
  - 1.1382321403193003
  - 1.0512462165267813
  - 1.1397250561949788
  - 1.044178350148854
  - 1.132693962200885
  - 1.050948880024396
  - 1.1426433637566118
  - 1.0121667925236004
convergence:
- set: 1
  run: 0
  best: 11.876319644843988
  generations: 300
  within_1_percent_at: 298
- set: 1
  run: 1
  best: 170.91538626064067
  generations: 300
  within_1_percent_at: 285
- set: 1
  run: 2
  best: 21.102284152463383
  generations: 300
  within_1_percent_at: 287
spread:
  set: 1
  runs: 3
  analysed: 3
  J:
    "n": 3
    mean: 67.96466335264934
    sd: 89.27719818482473
    min: 11.876319644843988
    max: 170.91538626064067
  measures:
  - measure: speed
    unit: m/s
    best: 1.0885123241344818
    runs:
      "n": 3
      mean: 1.0917235928437885
      sd: 0.01648081826837897
      min: 1.0770847454968668
      max: 1.1095737089000168
  - measure: stance
    unit: "% cycle"
    best: 63.97096728154149
    runs:
      "n": 3
      mean: 62.69902641728174
      sd: 1.7560148799817124
      min: 60.695498641898276
      max: 63.97096728154149
  - measure: step_length
    unit: m
    best: 0.6882684936278168
    runs:
      "n": 3
      mean: 0.667181388441625
      sd: 0.02122508910273817
      min: 0.6458209553569532
      max: 0.6882684936278168
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 0.8632113598888695
    runs:
      "n": 3
      mean: 0.8615310292253033
      sd: 0.0015725046442909218
      min: 0.8600949297510802
      max: 0.8632113598888695
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: -1.949724306380194
    runs:
      "n": 3
      mean: 4.729927334435907
      sd: 5.892296292112112
      min: -1.949724306380194
      max: 9.190398532314111
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 31.47211495394785
    runs:
      "n": 3
      mean: 29.973614581412573
      sd: 8.250412308490345
      min: 21.07665454910705
      max: 37.37207424118282
