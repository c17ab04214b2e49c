# Ong, Geijtenbeek, Hicks & Delp 2019's own model: scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim
# (CC BY 3.0; credits in scenarios/ong2019/published/README.md), written by
#   gaitsim convert scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim --out DIR
# with the name set to ong2019. Line numbers below are the .osim's. gaitsim reads the .osim
# itself as well; this copy exists for reading and for the built-in default scenario.
# OpenSim model gait9dof18musc_Thelen_20170320.osim (document version 30000), converted by gaitsim.
# Each block names the .osim line it comes from; numbers are the file's unless marked.
name: "ong2019"
source: "gait9dof18musc_Thelen_20170320.osim (OpenSim document version 30000)"
gravity: [0.0, -9.80665]  # <gravity>
muscle_model: thelen2003
bodies:  # <Body>: mass, mass_center (x, y), inertia_zz about the centre of mass
  - {name: "pelvis", mass: 11.777, com: [-0.0707, 0.0], inertia: 0.0579}  # line 44
  - {name: "femur_r", mass: 9.3014, com: [0.0, -0.17], inertia: 0.1412}  # line 199
  - {name: "tibia_r", mass: 3.7075, com: [0.0, -0.1867], inertia: 0.0511}  # line 286
  - {name: "talus_r", mass: 0.1, com: [0.0, 0.0], inertia: 0.001}  # line 468
  - {name: "calcn_r", mass: 1.25, com: [0.1, 0.03], inertia: 0.0041}  # line 555
  - {name: "toes_r", mass: 0.2166, com: [0.0346, 0.006], inertia: 0.0001}  # line 623
  - {name: "femur_l", mass: 9.3014, com: [0.0, -0.17], inertia: 0.1412}  # line 691
  - {name: "tibia_l", mass: 3.7075, com: [0.0, -0.1867], inertia: 0.0511}  # line 778
  - {name: "talus_l", mass: 0.1, com: [0.0, 0.0], inertia: 0.001}  # line 960
  - {name: "calcn_l", mass: 1.25, com: [0.1, 0.03], inertia: 0.0041}  # line 1047
  - {name: "toes_l", mass: 0.2166, com: [0.0346, 0.006], inertia: 0.0001}  # line 1115
  - {name: "torso", mass: 34.2366, com: [-0.03, 0.32], inertia: 1.4314}  # line 1183
  - {name: "head", mass: 0.0, com: [0.0, 0.0], inertia: 0.0}  # line 1318
joints:
  - name: "ground_pelvis"  # <PlanarJoint> line 55
    type: planar
    parent: "ground"
    child: "pelvis"
    coordinates:  # rotation, x, y
      - {name: "pelvis_tilt", default: 0.0, range: [-1.57079633, 1.57079633]}
      - {name: "pelvis_tx", default: 0.0, range: [-5.0, 5.0]}
      - {name: "pelvis_ty", default: 0.0, range: [-1.0, 2.0]}
  - name: "hip_r"  # <PinJoint> line 210
    type: revolute
    parent: "pelvis"
    child: "femur_r"
    parent_offset: [-0.0707, -0.0661, 0.0835]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: "hip_flexion_r", default: 0.0, range: [-2.0943951, 2.0943951]}
  - name: "knee_r"  # <CustomJoint> line 297
    type: revolute
    parent: "femur_r"
    child: "tibia_r"
    parent_offset: [0.0, 0.0, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: "knee_angle_r", default: 0.0, range: [-2.0943951, 0.17453293]}
    translation_x: {x: [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944], y: [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]}
    translation_y: {x: [-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944], y: [-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396]}
  - name: "ankle_r"  # <PinJoint> line 479
    type: revolute
    parent: "tibia_r"
    child: "talus_r"
    parent_offset: [0.0, -0.43, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: "ankle_angle_r", default: 0.0, range: [-1.57079633, 1.57079633]}
  - name: "subtalar_r"  # <WeldJoint> line 566
    type: weld
    parent: "talus_r"
    child: "calcn_r"
    parent_offset: [-0.04877, -0.04195, 0.00792]
    child_offset: [0.0, 0.0, 0.0]
  - name: "mtp_r"  # <WeldJoint> line 634
    type: weld
    parent: "calcn_r"
    child: "toes_r"
    parent_offset: [0.1788, -0.002, 0.00108]
    child_offset: [0.0, 0.0, 0.0]
  - name: "hip_l"  # <PinJoint> line 702
    type: revolute
    parent: "pelvis"
    child: "femur_l"
    parent_offset: [-0.0707, -0.0661, -0.0835]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: "hip_flexion_l", default: 0.0, range: [-2.0943951, 2.0943951]}
  - name: "knee_l"  # <CustomJoint> line 789
    type: revolute
    parent: "femur_l"
    child: "tibia_l"
    parent_offset: [0.0, 0.0, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: "knee_angle_l", default: 0.0, range: [-2.0943951, 0.17453293]}
    translation_x: {x: [-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344, 0.337395, 0.490178, 1.52146, 2.0944], y: [-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.001, -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525]}
    translation_y: {x: [-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944], y: [-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396]}
  - name: "ankle_l"  # <PinJoint> line 971
    type: revolute
    parent: "tibia_l"
    child: "talus_l"
    parent_offset: [0.0, -0.43, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    coordinate: {name: "ankle_angle_l", default: 0.0, range: [-1.04719755, 1.04719755]}
  - name: "subtalar_l"  # <WeldJoint> line 1058
    type: weld
    parent: "talus_l"
    child: "calcn_l"
    parent_offset: [-0.04877, -0.04195, -0.00792]
    child_offset: [0.0, 0.0, 0.0]
  - name: "mtp_l"  # <WeldJoint> line 1126
    type: weld
    parent: "calcn_l"
    child: "toes_l"
    parent_offset: [0.1788, -0.002, -0.00108]
    child_offset: [0.0, 0.0, 0.0]
  - name: "back"  # <PinJoint> line 1194
    type: weld
    parent: "pelvis"
    child: "torso"
    parent_offset: [-0.1007, 0.0815, 0.0]
    child_offset: [0.0, 0.0, 0.0]
    angle: -0.0872665  # locked coordinate at its default_value
  - name: "back"  # <WeldJoint> line 1328
    type: weld
    parent: "torso"
    child: "head"
    parent_offset: [0.0, 0.55, 0.0]
    child_offset: [0.0, 0.0, 0.0]
muscle_defaults:  # OpenSim 3.3 Thelen2003Muscle defaults for properties the file omits (docs/models.md)
  max_contraction_velocity: 10.0
  activation_time_constant: 0.015
  deactivation_time_constant: 0.05
  minimum_activation: 0.01
  tendon_strain_at_max_force: 0.04
  passive_strain_at_max_force: 0.6
  passive_shape: 5.0
  active_shape: 0.45
  force_velocity_af: 0.25
  force_velocity_flen: 1.4
  force_velocity_extrapolation: 0.95
muscles:
  - name: "hamstrings_r"  # <Thelen2003Muscle> line 1354
    max_isometric_force: 4105.465574
    optimal_fiber_length: 0.069
    tendon_slack_length: 0.349
    pennation_angle: 0.26179939
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    passive_strain_at_max_force: 0.8
    path:
      - {body: "pelvis", pos: [-0.1192, -0.09747, 0.07151]}  # <PathPoint> line 1366
      - {body: "tibia_r", pos: [-0.0348, -0.03519, -0.01891], coordinate: "knee_angle_r", range: [-0.558505, 0.174533]}  # <ConditionalPathPoint> line 1370
      - {body: "tibia_r", pos: [-0.027, -0.04771, -0.01957]}  # <PathPoint> line 1376
  - name: "bifemsh_r"  # <Thelen2003Muscle> line 1426
    max_isometric_force: 557.11475409836
    optimal_fiber_length: 0.11
    tendon_slack_length: 0.117
    pennation_angle: 0.40142573
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "femur_r", pos: [0.005, -0.2111, 0.0234]}  # <PathPoint> line 1438
      - {body: "tibia_r", pos: [-0.0301, -0.036, 0.02943]}  # <PathPoint> line 1442
      - {body: "tibia_r", pos: [-0.0234, -0.0563, 0.0343]}  # <PathPoint> line 1446
  - name: "glut_max_r"  # <Thelen2003Muscle> line 1494
    max_isometric_force: 3337.583607
    optimal_fiber_length: 0.157
    tendon_slack_length: 0.048
    pennation_angle: 0.0
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "pelvis", pos: [-0.1349, 0.0176, 0.0563]}  # <PathPoint> line 1506
      - {body: "pelvis", pos: [-0.1376, -0.052, 0.0914]}  # <PathPoint> line 1510
      - {body: "femur_r", pos: [-0.0426, -0.053, 0.0293]}  # <PathPoint> line 1514
      - {body: "femur_r", pos: [-0.0156, -0.1016, 0.0419]}  # <PathPoint> line 1518
  - name: "iliopsoas_r"  # <Thelen2003Muscle> line 1566
    max_isometric_force: 2697.344262
    optimal_fiber_length: 0.117
    tendon_slack_length: 0.13
    pennation_angle: 0.13962634
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "pelvis", pos: [-0.0647, 0.0887, 0.0289]}  # <PathPoint> line 1578
      - {body: "pelvis", pos: [-0.0238, -0.057, 0.0759]}  # <PathPoint> line 1582
      - {body: "pelvis", pos: [-0.0288, -0.0805, 0.0816], coordinate: "hip_flexion_r", range: [-1.5708, 0.785398]}  # <ConditionalPathPoint> line 1586
      - {body: "femur_r", pos: [0.0016, -0.0507, 0.0038]}  # <PathPoint> line 1592
      - {body: "femur_r", pos: [-0.0188, -0.0597, 0.0104]}  # <PathPoint> line 1596
  - name: "rect_fem_r"  # <Thelen2003Muscle> line 1644
    max_isometric_force: 2191.74098360656
    optimal_fiber_length: 0.076
    tendon_slack_length: 0.346
    pennation_angle: 0.08726646
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    passive_strain_at_max_force: 1.0
    passive_shape: 9.0
    path:
      - {body: "pelvis", pos: [-0.0295, -0.0311, 0.0968]}  # <PathPoint> line 1656
      - {body: "femur_r", pos: [0.0334, -0.403, 0.0019], coordinate: "knee_angle_r", range: [-2.61799, -1.45997]}  # <ConditionalPathPoint> line 1660
      - {body: "tibia_r", coordinate: "knee_angle_r", x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0155805, 0.0179938, 0.0275081, 0.0296564, 0.0307615, 0.0365695, 0.0422074, 0.0450902, 0.048391, 0.0534299, 0.0617576, 0.0617669, 0.0617762, 0.0633083, 0.066994, 0.0733035, 0.0573481]}, y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0234116, 0.0237613, 0.0251141, 0.0252795, 0.0253146, 0.0249184, 0.0242373, 0.0238447, 0.0234197, 0.0227644, 0.020984, 0.0209814, 0.0209788, 0.0205225, 0.0191754, 0.0159554, -0.0673774]}, z: 0.0014}  # <MovingPathPoint> line 1666
  - name: "vasti_r"  # <Thelen2003Muscle> line 1739
    max_isometric_force: 9593.95082
    optimal_fiber_length: 0.099
    tendon_slack_length: 0.102
    pennation_angle: 0.05235988
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    passive_strain_at_max_force: 1.0
    passive_shape: 9.0
    path:
      - {body: "femur_r", pos: [0.029, -0.1924, 0.031]}  # <PathPoint> line 1751
      - {body: "femur_r", pos: [0.0335, -0.2084, 0.0285]}  # <PathPoint> line 1755
      - {body: "femur_r", pos: [0.0343, -0.403, 0.0055], coordinate: "knee_angle_r", range: [-2.61799, -1.42]}  # <ConditionalPathPoint> line 1759
      - {body: "tibia_r", coordinate: "knee_angle_r", x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0082733, 0.0106866, 0.0202042, 0.022353, 0.0234583, 0.0292715, 0.0349465, 0.037871, 0.0412569, 0.0465287, 0.0554632, 0.0554735, 0.0554837, 0.0571717, 0.061272, 0.0684368, 0.0648818]}, y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.025599, 0.0259487, 0.0273124, 0.0274796, 0.0275151, 0.0271363, 0.0265737, 0.0263073, 0.0261187, 0.0260129, 0.0252923, 0.0252911, 0.0252898, 0.0250526, 0.0242191, 0.0218288, -0.0685706]}, z: 0.0018}  # <MovingPathPoint> line 1765
  - name: "gastroc_r"  # <Thelen2003Muscle> line 1838
    max_isometric_force: 4690.57377
    optimal_fiber_length: 0.051
    tendon_slack_length: 0.384
    pennation_angle: 0.29670597
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.1
    path:
      - {body: "femur_r", pos: [-0.019, -0.3929, -0.0235]}  # <PathPoint> line 1850
      - {body: "femur_r", pos: [-0.03, -0.4022, -0.0258], coordinate: "knee_angle_r", range: [-0.785398, 0.174533]}  # <ConditionalPathPoint> line 1854
      - {body: "calcn_r", pos: [0.0, 0.031, -0.0053]}  # <PathPoint> line 1860
  - name: "soleus_r"  # <Thelen2003Muscle> line 1908
    max_isometric_force: 7924.996721
    optimal_fiber_length: 0.044
    tendon_slack_length: 0.244
    pennation_angle: 0.43633231
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.1
    path:
      - {body: "tibia_r", pos: [-0.0024, -0.1533, 0.0071]}  # <PathPoint> line 1920
      - {body: "calcn_r", pos: [0.0, 0.031, -0.0053]}  # <PathPoint> line 1924
  - name: "tib_ant_r"  # <Thelen2003Muscle> line 1972
    max_isometric_force: 2116.818162
    optimal_fiber_length: 0.068
    tendon_slack_length: 0.238
    pennation_angle: 0.08726646
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "tibia_r", pos: [0.0179, -0.1624, 0.0115]}  # <PathPoint> line 1984
      - {body: "tibia_r", pos: [0.0329, -0.3951, -0.0177]}  # <PathPoint> line 1988
      - {body: "calcn_r", pos: [0.1166, 0.0178, -0.0305]}  # <PathPoint> line 1992
  - name: "hamstrings_l"  # <Thelen2003Muscle> line 2040
    max_isometric_force: 4105.465574
    optimal_fiber_length: 0.069
    tendon_slack_length: 0.349
    pennation_angle: 0.26179939
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    passive_strain_at_max_force: 0.8
    path:
      - {body: "pelvis", pos: [-0.1192, -0.09747, -0.07151]}  # <PathPoint> line 2052
      - {body: "tibia_l", pos: [-0.0348, -0.03519, 0.01891], coordinate: "knee_angle_l", range: [-0.558505, 0.174533]}  # <ConditionalPathPoint> line 2056
      - {body: "tibia_l", pos: [-0.027, -0.04771, 0.01957]}  # <PathPoint> line 2062
  - name: "bifemsh_l"  # <Thelen2003Muscle> line 2112
    max_isometric_force: 557.11475409836
    optimal_fiber_length: 0.11
    tendon_slack_length: 0.117
    pennation_angle: 0.40142573
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "femur_l", pos: [0.005, -0.2111, -0.0234]}  # <PathPoint> line 2124
      - {body: "tibia_l", pos: [-0.0301, -0.036, -0.02943]}  # <PathPoint> line 2128
      - {body: "tibia_l", pos: [-0.0234, -0.0563, -0.0343]}  # <PathPoint> line 2132
  - name: "glut_max_l"  # <Thelen2003Muscle> line 2180
    max_isometric_force: 3337.583607
    optimal_fiber_length: 0.157
    tendon_slack_length: 0.048
    pennation_angle: 0.0
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "pelvis", pos: [-0.1349, 0.0176, -0.0563]}  # <PathPoint> line 2192
      - {body: "pelvis", pos: [-0.1376, -0.052, -0.0914]}  # <PathPoint> line 2196
      - {body: "femur_l", pos: [-0.0426, -0.053, -0.0293]}  # <PathPoint> line 2200
      - {body: "femur_l", pos: [-0.0156, -0.1016, -0.0419]}  # <PathPoint> line 2204
  - name: "iliopsoas_l"  # <Thelen2003Muscle> line 2252
    max_isometric_force: 2697.344262
    optimal_fiber_length: 0.117
    tendon_slack_length: 0.13
    pennation_angle: 0.13962634
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "pelvis", pos: [-0.0647, 0.0887, -0.0289]}  # <PathPoint> line 2264
      - {body: "pelvis", pos: [-0.0238, -0.057, -0.0759]}  # <PathPoint> line 2268
      - {body: "pelvis", pos: [-0.0288, -0.0805, -0.0816], coordinate: "hip_flexion_l", range: [-1.5708, 0.785398]}  # <ConditionalPathPoint> line 2272
      - {body: "femur_l", pos: [0.0016, -0.0507, -0.0038]}  # <PathPoint> line 2278
      - {body: "femur_l", pos: [-0.0188, -0.0597, -0.0104]}  # <PathPoint> line 2282
  - name: "rect_fem_l"  # <Thelen2003Muscle> line 2330
    max_isometric_force: 2191.74098360656
    optimal_fiber_length: 0.076
    tendon_slack_length: 0.346
    pennation_angle: 0.08726646
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    passive_strain_at_max_force: 1.0
    passive_shape: 9.0
    path:
      - {body: "pelvis", pos: [-0.0295, -0.0311, -0.0968]}  # <PathPoint> line 2342
      - {body: "femur_l", pos: [0.0334, -0.403, -0.0019], coordinate: "knee_angle_l", range: [-2.61799, -1.45997]}  # <ConditionalPathPoint> line 2346
      - {body: "tibia_l", coordinate: "knee_angle_l", x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0155805, 0.0179938, 0.0275081, 0.0296564, 0.0307615, 0.0365695, 0.0422074, 0.0450902, 0.048391, 0.0534299, 0.0617576, 0.0617669, 0.0617762, 0.0633083, 0.066994, 0.0733035, 0.0573481]}, y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0234116, 0.0237613, 0.0251141, 0.0252795, 0.0253146, 0.0249184, 0.0242373, 0.0238447, 0.0234197, 0.0227644, 0.020984, 0.0209814, 0.0209788, 0.0205225, 0.0191754, 0.0159554, -0.0673774]}, z: -0.0014}  # <MovingPathPoint> line 2352
  - name: "vasti_l"  # <Thelen2003Muscle> line 2425
    max_isometric_force: 9593.95082
    optimal_fiber_length: 0.099
    tendon_slack_length: 0.102
    pennation_angle: 0.05235988
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    passive_strain_at_max_force: 1.0
    passive_shape: 9.0
    path:
      - {body: "femur_l", pos: [0.029, -0.1924, -0.031]}  # <PathPoint> line 2437
      - {body: "femur_l", pos: [0.0335, -0.2084, -0.0285]}  # <PathPoint> line 2441
      - {body: "femur_l", pos: [0.0343, -0.403, -0.0055], coordinate: "knee_angle_l", range: [-2.61799, -1.42]}  # <ConditionalPathPoint> line 2445
      - {body: "tibia_l", coordinate: "knee_angle_l", x: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.0082733, 0.0106866, 0.0202042, 0.022353, 0.0234583, 0.0292715, 0.0349465, 0.037871, 0.0412569, 0.0465287, 0.0554632, 0.0554735, 0.0554837, 0.0571717, 0.061272, 0.0684368, 0.0648818]}, y: {x: [-2.0944, -1.99997, -1.5708, -1.45752, -1.39626, -1.0472, -0.698132, -0.526391, -0.349066, -0.174533, 0.0, 0.00017453, 0.00034907, 0.0279253, 0.0872665, 0.174533, 2.0944], y: [0.025599, 0.0259487, 0.0273124, 0.0274796, 0.0275151, 0.0271363, 0.0265737, 0.0263073, 0.0261187, 0.0260129, 0.0252923, 0.0252911, 0.0252898, 0.0250526, 0.0242191, 0.0218288, -0.0685706]}, z: -0.0018}  # <MovingPathPoint> line 2451
  - name: "gastroc_l"  # <Thelen2003Muscle> line 2524
    max_isometric_force: 4690.57377
    optimal_fiber_length: 0.051
    tendon_slack_length: 0.384
    pennation_angle: 0.29670597
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.1
    path:
      - {body: "femur_l", pos: [-0.019, -0.3929, 0.0235]}  # <PathPoint> line 2536
      - {body: "femur_l", pos: [-0.03, -0.4022, 0.0258], coordinate: "knee_angle_l", range: [-0.785398, 0.174533]}  # <ConditionalPathPoint> line 2540
      - {body: "calcn_l", pos: [0.0, 0.031, 0.0053]}  # <PathPoint> line 2546
  - name: "soleus_l"  # <Thelen2003Muscle> line 2594
    max_isometric_force: 7924.996721
    optimal_fiber_length: 0.044
    tendon_slack_length: 0.244
    pennation_angle: 0.43633231
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.1
    path:
      - {body: "tibia_l", pos: [-0.0024, -0.1533, -0.0071]}  # <PathPoint> line 2606
      - {body: "calcn_l", pos: [0.0, 0.031, 0.0053]}  # <PathPoint> line 2610
  - name: "tib_ant_l"  # <Thelen2003Muscle> line 2658
    max_isometric_force: 2116.818162
    optimal_fiber_length: 0.068
    tendon_slack_length: 0.238
    pennation_angle: 0.08726646
    max_contraction_velocity: 15.0
    activation_time_constant: 0.01
    deactivation_time_constant: 0.04
    tendon_strain_at_max_force: 0.049
    path:
      - {body: "tibia_l", pos: [0.0179, -0.1624, -0.0115]}  # <PathPoint> line 2670
      - {body: "tibia_l", pos: [0.0329, -0.3951, 0.0177]}  # <PathPoint> line 2674
      - {body: "calcn_l", pos: [0.1166, 0.0178, 0.0305]}  # <PathPoint> line 2678
contact:  # <ContactGeometrySet>, <HuntCrossleyForce> line 2753 (Simbody's law)
  ground_height: 0.0  # <ContactHalfSpace platform> location y
  material: {modulus: 176776.69529663675, dissipation: 1.0, static_friction: 0.8, dynamic_friction: 0.8, viscous_friction: 0.0, transition_velocity: 0.1}  # modulus = (2 k^(-2/3))^(-3/2), k = 500000.0
  spheres:
    - {name: "r_heel", body: "calcn_r", pos: [0.03, 0.02], radius: 0.05}  # <ContactSphere> line 2895
    - {name: "r_toe1", body: "toes_r", pos: [0.02, -0.005], radius: 0.025}  # <ContactSphere> line 2904
    - {name: "r_toe2", body: "toes_r", pos: [0.02, -0.005], radius: 0.025}  # <ContactSphere> line 2913
    - {name: "l_heel", body: "calcn_l", pos: [0.03, 0.02], radius: 0.05}  # <ContactSphere> line 2922
    - {name: "l_toe1", body: "toes_l", pos: [0.02, -0.005], radius: 0.025}  # <ContactSphere> line 2931
    - {name: "l_toe2", body: "toes_l", pos: [0.02, -0.005], radius: 0.025}  # <ContactSphere> line 2940
ligaments:  # <CoordinateLimitForce>: per-degree stiffness and damping and degree limits, in radians here
  - {coordinate: "hip_flexion_r", range: [-0.5235987755982988, 2.0943951023931953], stiffness: 1145.9155902616465, lower_stiffness: 1145.9155902616465, damping: 14.32394487827058, transition: 0.17453292519943295, damping_model: coordinate_limit_force}  # <CoordinateLimitForce HipLimit_r> line 2768
  - {coordinate: "hip_flexion_l", range: [-0.5235987755982988, 2.0943951023931953], stiffness: 1145.9155902616465, lower_stiffness: 1145.9155902616465, damping: 14.32394487827058, transition: 0.17453292519943295, damping_model: coordinate_limit_force}  # <CoordinateLimitForce HipLimit_l> line 2786
  - {coordinate: "knee_angle_r", range: [-2.443460952792061, 0.0], stiffness: 1145.9155902616465, lower_stiffness: 1145.9155902616465, damping: 14.32394487827058, transition: 0.17453292519943295, damping_model: coordinate_limit_force}  # <CoordinateLimitForce KneeLimit_r> line 2804
  - {coordinate: "knee_angle_l", range: [-2.443460952792061, 0.0], stiffness: 1145.9155902616465, lower_stiffness: 1145.9155902616465, damping: 14.32394487827058, transition: 0.17453292519943295, damping_model: coordinate_limit_force}  # <CoordinateLimitForce KneeLimit_l> line 2822
  - {coordinate: "ankle_angle_r", range: [-0.6981317007977318, 0.3490658503988659], stiffness: 1145.9155902616465, lower_stiffness: 1145.9155902616465, damping: 14.32394487827058, transition: 0.17453292519943295, damping_model: coordinate_limit_force}  # <CoordinateLimitForce AnkleLimit_r> line 2840
  - {coordinate: "ankle_angle_l", range: [-0.6981317007977318, 0.3490658503988659], stiffness: 1145.9155902616465, lower_stiffness: 1145.9155902616465, damping: 14.32394487827058, transition: 0.17453292519943295, damping_model: coordinate_limit_force}  # <CoordinateLimitForce AnkleLimit_l> line 2858
head_point: {body: head, pos: [0.0, 0.0]}  # origin of the file's `head` body
