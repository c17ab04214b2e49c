scenario: speed_1.50
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_1.50/inputs/scenarios/ong2019/speed_1.50.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 14.936218282194826
speed_m_s: 1.4936218282194813
steps: 16
initial_com_height_m: 0.98739184701757
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 15.719980835795722
  cost_of_transport: {value: 8.412558595032696, weight: 1, unit: J/(kg m)}
  speed: {value: 0.000016232825529427508, weight: 10000}
  ligament_injury: {value: 69.33060367467147, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.848134472006412, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 9444.568149707979
  step_speeds_m_s: [1.4094, 1.4981, 1.5008, 1.4998, 1.4815, 1.4825, 1.4891, 1.4984, 1.5013, 1.4782, 1.4760, 1.4930, 1.5042, 1.4860, 1.4926, 1.5234, 1.5040]
