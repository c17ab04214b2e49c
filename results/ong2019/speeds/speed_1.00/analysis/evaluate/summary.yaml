gaitsim: 0.1.0 (git 46417f923f)
scenario: speed_1.00
scenario_file: results/ong2019/speeds/speed_1.00/inputs/scenarios/ong2019/speed_1.00.yaml
model: ong2019
parameters: /work/main/results/ong2019/speeds/speed_1.00/best.par
inputs_digest: 7d6dc84a73bbd414
duration_s: 10.0
fell: false
fall_time_s: null
diverged: false
distance_m: 10.270852768373691
speed_m_s: 1.027085276837369
steps: 13
initial_com_height_m: 0.9520910497939176
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 7.3918356636016505
  cost_of_transport:
    value: 7.358332288915805
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 0.0
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.1340134987433805
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 5680.665933825244
  step_speeds_m_s:
  - 1.039597980419457
  - 1.0269691626598532
  - 1.034555819635143
  - 1.026741795760546
  - 1.024433749766539
  - 1.0278163486720617
  - 1.0251566157173984
  - 1.0249852041858094
  - 1.023709837751538
  - 1.026390543454632
  - 1.026814164936614
  - 1.0273189821946405
  - 1.0270273713408478
  - 1.0186138801885687
