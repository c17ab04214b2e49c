gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_1.75
scenario_file: scenarios/ong2019/speed_1.75.yaml
model: ong2019
parameters: best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 17.592025961053537
speed_m_s: 1.7592025961053521
steps: 18
initial_com_height_m: 0.9876732044801014
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 33.79051818214394
  cost_of_transport: {value: 6.157852006318816, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00004744391716471341, weight: 10000}
  ligament_injury: {value: 269.63494382191294, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.7789304879467833, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 8142.512895563837
  step_speeds_m_s: [1.7201, 1.7444, 1.7678, 1.7487, 1.7505, 1.7674, 1.7498, 1.7597, 1.7657, 1.7526, 1.7755, 1.7640, 1.7819, 1.7817, 1.7752, 1.7424, 1.7442, 1.7601, 2.0372]
