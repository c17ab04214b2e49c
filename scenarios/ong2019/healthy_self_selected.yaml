# Ong et al. 2019: healthy model, self-selected speed, 30 s. The objective and optimizer
# blocks follow with the optimization work; this file already fixes the model, the initial
# state and the controller, i.e. the paper's 90 design variables (74 controller + 16
# initial-state parameters).
name: healthy_self_selected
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
  duration: 30
  fall_height: 0.8
controller:
  include: controller.yaml
