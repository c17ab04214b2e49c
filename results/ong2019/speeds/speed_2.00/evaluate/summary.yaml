scenario: speed_2.00
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_2.00/inputs/scenarios/ong2019/speed_2.00.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 20.18015482526048
speed_m_s: 2.0180154825260463
steps: 20
initial_com_height_m: 0.9727435766358397
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 10.082834593700651
  cost_of_transport: {value: 8.03391497213608, weight: 1, unit: J/(kg m)}
  speed: {value: 0, weight: 10000}
  ligament_injury: {value: 17.12107000307133, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.3472504850297546, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 12186.109480960591
  step_speeds_m_s: [1.9937, 1.9741, 1.9807, 2.0500, 2.0238, 2.0259, 2.0076, 2.0445, 2.0149, 2.0334, 2.0168, 2.0139, 2.0247, 2.0371, 2.0190, 2.0289, 2.0218, 2.0176, 2.0115, 2.0403, 1.9844]
