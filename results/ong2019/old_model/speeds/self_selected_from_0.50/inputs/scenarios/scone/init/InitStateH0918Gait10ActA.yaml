# Initial state of SCONE's gait tutorial, transcribed from SCONE scone-core
# scenarios/Tutorials3/init/InitStateH0918Gait10ActA.zml (snapshot 2026-05), values unchanged.
# Coordinates in rad and m, speeds in rad/s and m/s.
coordinates:
  pelvis_tilt: -0.105763
  pelvis_tx: 0
  pelvis_ty: 0.900237
  hip_flexion_r: 0.439316
  knee_angle_r: -0.393922
  ankle_angle_r: 0.104714
  hip_flexion_l: 0.198813
  knee_angle_l: -1.03755
  ankle_angle_l: -0.348473
speeds:
  pelvis_tilt: -0.0895989
  pelvis_tx: 1.0757
  pelvis_ty: 0.1543
  hip_flexion_r: -1.35971
  knee_angle_r: 0.267883
  ankle_angle_r: 0.840122
  hip_flexion_l: 3.34368
  knee_angle_l: -3.15281
  ankle_angle_l: 1.26642
activations:
  hamstrings_r: 0.125725
  bifemsh_r: 0.01
  glut_max_r: 0.171001
  iliopsoas_r: 0.0538081
  rect_fem_r: 0.0100574
  vasti_r: 0.484147
  gastroc_r: 0.143909
  soleus_r: 0.0691398
  tib_ant_r: 0.135264
  hamstrings_l: 0.0118698
  bifemsh_l: 0.01
  glut_max_l: 0.0100005
  iliopsoas_l: 0.289591
  rect_fem_l: 0.01
  vasti_l: 0.0107261
  gastroc_l: 0.106133
  soleus_l: 0.123399
  tib_ant_l: 0.261864
