# Ong et al. 2019: healthy model, prescribed speed 1.25 m/s (steps within 1.20 to 1.30 m/s), 10 s.
# 90 design variables: 74 controller parameters (controller.yaml) and 16 initial-state
# offsets. 
name: speed_1.25
model: ../../models/ong2019.yaml
initial_state:
  # SCONE's gait initial state (same coordinate names and conventions as gait10dof18musc)
  file: ../scone/init/InitStateH0918Gait10ActA.yaml
  # 7 angle offsets (pelvis tilt, hips, knees, ankles) ...
  offset: "0~0.02<-0.5,0.5>"
  # ... and 9 speed offsets (7 angular, pelvis forward and vertical)
  speed_offset: "0~0.1<-2,2>"
  offset_exclude: "pelvis_tx;pelvis_ty"
  ground_load: 0.5   # Ong 2019: pelvis height such that the ground carries half the body weight
simulation:
  duration: 10
  fall_height: 0.8
controller:
  include: controller.yaml
objective:  # Ong 2019 eq. 6-12 (docs/objective.md)
  cost_of_transport: {weight: 1}
  speed: {weight: 10000, min: 1.20, max: 1.30}   # prescribed: v +- 0.05 m/s
  ligament_injury: {weight: 0.1}
  head_acceleration: {weight: 0.25, limit_x: 0.25, limit_y: 0.5}   # limits in g
optimizer:  # Ong 2019 prescribed speeds: 20 runs x 3000 generations, lambda 16, mu 8
  lambda: 16
  mu: 8
  runs: 20
  max_generations: 3000
  max_sets: 3
  min_improvement: 0.05
  seed: 1
