gaitsim: 0.1.0 (git 989463af9c)
scenario: healthy_self_selected
scenario_file: results/ong2019/speeds/self_selected_from_2.00/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 52.89620907391811
speed_m_s: 1.7632069691309415
steps: 54
initial_com_height_m: 0.980987750285653
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 6.152428617745678
  cost_of_transport: {value: 5.653778534502163, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0000000000001915134717478395, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.9946003253135192, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 22478.984700502766
  step_speeds_m_s: [1.7716, 1.7095, 1.7030, 1.6465, 1.6946, 1.7012, 1.7600, 1.7241, 1.7499, 1.7926, 1.8359, 1.8250, 1.7437, 1.7159, 1.7447, 1.7740, 1.7190, 1.7408, 1.7664, 1.7845, 1.8077, 1.8272, 1.7994, 1.7582, 1.7923, 1.7935, 1.7629, 1.7725, 1.7976, 1.8209, 1.7717, 1.7280, 1.7457, 1.7428, 1.7673, 1.8117, 1.8054, 1.7492, 1.7040, 1.7484, 1.7780, 1.8187, 1.8042, 1.7615, 1.7002, 1.7163, 1.7623, 1.7957, 1.8194, 1.8061, 1.7730, 1.7631, 1.7345, 1.7640, 2.0418]
