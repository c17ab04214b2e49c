gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_1.25
scenario_file: results/ong2019/speeds/speed_1.00/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 10.164055973202931
speed_m_s: 1.0164055973202921
steps: 12
initial_com_height_m: 0.982512329034871
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 1842.2182024465912
  cost_of_transport: {value: 6.22698029327393, weight: 1, unit: J/(kg m)}
  speed: {value: 0.18359440267970706, weight: 10000}
  ligament_injury: {value: 0.0010194074483027477, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.18837366200769892, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 4757.2709788949915
  step_speeds_m_s: [0.9599, 0.9614, 1.0259, 1.0318, 1.0279, 1.0236, 1.0293, 1.0244, 1.0325, 1.0103, 1.0368, 1.0237, 1.0045]
