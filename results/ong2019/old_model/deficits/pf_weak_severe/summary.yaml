scenario: pf_weak_severe
scenario_file: scenarios/ong2019/deficits/pf_weak_severe.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 23.893571546769692
speed_m_s: 0.7964523848924757
steps: 48
initial_com_height_m: 0.9570449065378683
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 14.678402985384691
  cost_of_transport: {value: 8.032572631132027, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00008375134168381315, weight: 10000}
  ligament_injury: {value: 56.09126606964379, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.7967613218006198, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 14426.104824316724
  step_speeds_m_s: [0.9689, 0.7990, 0.7987, 0.7874, 0.7896, 0.7932, 0.8095, 0.7942, 0.8045, 0.7952, 0.7919, 0.7887, 0.7950, 0.7889, 0.8007, 0.7980, 0.8077, 0.7927, 0.8028, 0.7934, 0.7914, 0.7976, 0.7934, 0.7822, 0.7995, 0.7925, 0.8039, 0.7895, 0.7882, 0.7839, 0.7924, 0.7909, 0.8069, 0.7865, 0.7944, 0.7943, 0.7655, 0.7963, 0.8056, 0.8017, 0.8015, 0.8035, 0.7878, 0.7771, 0.7946, 0.7979, 0.7868, 0.8049, 0.7436]
