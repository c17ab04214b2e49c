scenario: healthy_self_selected
scenario_file: scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: results/ong2019/speeds/self_selected_from_0.50//best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 42.824774098285275
speed_m_s: 1.427492469943116
steps: 45
initial_com_height_m: 0.970310933110347
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 6.274699265357018
  cost_of_transport: {value: 5.733053269379372, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0.4490836869842404, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.9869505014474675, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 18454.165387251607
  step_speeds_m_s: [1.2883, 1.2395, 1.2846, 1.3812, 1.4423, 1.4892, 1.5176, 1.5180, 1.4090, 1.3151, 1.3572, 1.4237, 1.4695, 1.4938, 1.4713, 1.4462, 1.4204, 1.4123, 1.4138, 1.4259, 1.4469, 1.4579, 1.4617, 1.4605, 1.4554, 1.4477, 1.4403, 1.4309, 1.4280, 1.4329, 1.4382, 1.4420, 1.4461, 1.4472, 1.4493, 1.4508, 1.4502, 1.4466, 1.4437, 1.4391, 1.4358, 1.4297, 1.4288, 1.4322, 1.4354, 1.4022]
