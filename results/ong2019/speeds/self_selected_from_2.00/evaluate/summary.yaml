scenario: healthy_self_selected
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/self_selected_from_2.00/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 57.15827160500441
speed_m_s: 1.9052757201671786
steps: 60
initial_com_height_m: 0.9661127470336618
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 8.230231714559645
  cost_of_transport: {value: 7.796394759140139, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019173551635276453, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.7353478140086038, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 33495.48413144285
  step_speeds_m_s: [1.9544, 1.9011, 1.8874, 1.8990, 1.9130, 1.8956, 1.8889, 1.9014, 1.9123, 1.9222, 1.9334, 1.8949, 1.8767, 1.9125, 1.9302, 1.9232, 1.8970, 1.8903, 1.9153, 1.9215, 1.8979, 1.8952, 1.9109, 1.9202, 1.9302, 1.8966, 1.8478, 1.8552, 1.9258, 1.9330, 1.8964, 1.8730, 1.9035, 1.9221, 1.9297, 1.8840, 1.8649, 1.9186, 1.9371, 1.9115, 1.8603, 1.8617, 1.9223, 1.9349, 1.9070, 1.8803, 1.9052, 1.9261, 1.9287, 1.9298, 1.9098, 1.9032, 1.9150, 1.9227, 1.8938, 1.8754, 1.8968, 1.8980, 1.8972, 1.9217, 1.9176]
