scenario: healthy_self_selected
scenario_file: results/ong2019/healthy_self_selected/inputs/scenarios/ong2019/healthy_self_selected.yaml
model: ong2019
parameters: ../best.par
duration_s: 29.99999999999425
fell: false
fall_time_s: null
diverged: false
distance_m: 39.3037442850538
speed_m_s: 1.3101248095020444
steps: 47
initial_com_height_m: 0.9702983189919078
integration_step_s: 0.002
integration_steps: 15000
objective:
  J: 5.424448089574636
  cost_of_transport: {value: 5.278330231291814, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0000000000001915134717478395, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.5844714254707504, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 15593.508234824865
  step_speeds_m_s: [1.1842, 1.0810, 1.1463, 1.2255, 1.2719, 1.3287, 1.3511, 1.3658, 1.3612, 1.3284, 1.3236, 1.3469, 1.3600, 1.3587, 1.3245, 1.3212, 1.3400, 1.3547, 1.3370, 1.3256, 1.3373, 1.3451, 1.3277, 1.3222, 1.3402, 1.3494, 1.3300, 1.3299, 1.3413, 1.3383, 1.3229, 1.3128, 1.2970, 1.3083, 1.3215, 1.3086, 1.3024, 1.2961, 1.3096, 1.3248, 1.3159, 1.3069, 1.3139, 1.3184, 1.3072, 1.2969, 1.2914, 1.2664]
