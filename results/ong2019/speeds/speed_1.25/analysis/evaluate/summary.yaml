gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_1.25
scenario_file: results/ong2019/speeds/speed_1.25/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_1.25/best.par
inputs_digest: 13fa26e9276d2fa1
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 12.747433549185542
speed_m_s: 1.2747433549185543
steps: 16
initial_com_height_m: 0.9576445586629373
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 6.715069997226641
  cost_of_transport:
    value: 6.6963798917002055
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 2.220446049250313e-16
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.0
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.07476042209686265
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 6416.174855571999
  step_speeds_m_s:
  - 1.2523923972701687
  - 1.2788712456187705
  - 1.2610864182433992
  - 1.261474655455086
  - 1.2724680758403264
  - 1.278398821559811
  - 1.277244644637186
  - 1.2752655661360788
  - 1.27588059905803
  - 1.2810030014088847
  - 1.280394098987711
  - 1.2776594970218063
  - 1.2768549636435373
  - 1.2772704439342266
  - 1.2786144603094967
  - 1.2807392952139693
  - 1.2775702170852357
