gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_0.50
scenario_file: results/ong2019/speeds/speed_0.50/inputs/scenarios/ong2019/speed_0.50.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_0.50/best.par
inputs_digest: 340fa6a25538e615
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 5.066709695848531
speed_m_s: 0.5066709695848531
steps: 9
initial_com_height_m: 0.9443458253380911
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 123.17051139799764
  cost_of_transport:
    value: 14.660822838108498
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0106546670386789
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 19.542396824527827
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.03511396258944608
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 5583.386830850642
  step_speeds_m_s:
  - 0.6894589926528637
  - 0.4794402560772099
  - 0.4547434806406571
  - 0.5003895385297829
  - 0.48085121912356193
  - 0.5119463326437507
  - 0.48894302773032805
  - 0.5143336068347396
  - 0.4897520927358496
  - 0.5197604791893586
