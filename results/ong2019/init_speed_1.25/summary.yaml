scenario: speed_1.25
scenario_file: scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 12.110718415105872
speed_m_s: 1.2110718415105861
steps: 15
initial_com_height_m: 0.9776229902940253
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 14.59309360593574
  cost_of_transport: {value: 9.667208150866585, weight: 1, unit: J/(kg m)}
  speed: {value: 0, weight: 10000}
  ligament_injury: {value: 3.672552520036219, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 18.234520812262133, weight: 0.25, unit: m^2/s^3}
  metabolic_energy_J: 8800.03353032074
  step_speeds_m_s: [1.2865, 1.2034, 1.2079, 1.2051, 1.2054, 1.2065, 1.2113, 1.2103, 1.2141, 1.2110, 1.2112, 1.2105, 1.2066, 1.2070, 1.2069, 1.2028]
