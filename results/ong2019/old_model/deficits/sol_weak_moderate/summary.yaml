scenario: sol_weak_moderate
scenario_file: scenarios/ong2019/deficits/sol_weak_moderate.yaml
model: ong2019
parameters: best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 39.9556406167686
speed_m_s: 1.3318546872258752
steps: 47
initial_com_height_m: 0.9537017497706177
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 6.841392664647796
  cost_of_transport: {value: 6.4450506991305145, weight: 1, unit: J/(kg m)}
  speed: {value: 0.00000000000019184653865522705, weight: 10000}
  ligament_injury: {value: 0.17694852968193106, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.5145884425224918, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 19356.09686676267
  step_speeds_m_s: [1.4087, 1.3044, 1.2696, 1.2860, 1.3388, 1.3591, 1.3543, 1.3431, 1.3310, 1.3347, 1.3436, 1.3314, 1.3256, 1.3425, 1.3229, 1.3331, 1.3441, 1.3165, 1.2939, 1.3156, 1.3366, 1.3468, 1.3401, 1.3269, 1.3348, 1.3419, 1.3401, 1.3124, 1.3064, 1.3336, 1.3361, 1.3416, 1.3366, 1.3364, 1.3423, 1.3442, 1.3360, 1.3337, 1.3271, 1.3384, 1.3493, 1.3357, 1.3257, 1.3294, 1.3314, 1.3333, 1.3250, 1.4830]
