# The reflex controller of Ong, Geijtenbeek, Hicks & Delp 2019 as published:
# scenarios/ong2019/published/import/GaitController.scone (SCONE GaitStateController),
# written by `gaitsim convert scenarios/ong2019/published/Unimpaired_model.scone`. 74 free
# parameters: 4 state-machine thresholds, 27 feed-forward constants (9 muscles x 3 state
# groups), and the length, velocity, force and pelvis-tilt reflexes (docs/controller.md).
# The scenario's 16 initial-state offsets make the paper's 90.
symmetric: true
foot_body: upper_body_grandchild  # SCONE 2018 OpenSim 3 legs: the femur's grandchild, the talus
landing_threshold: "0~0.05<-0.5,0.5>"
stance_load_threshold: "0.1~0.1<0.001,0.5>"
swing_load_threshold: "0.1~0.1<0.001,0.5>"
late_stance_threshold: "-0.1~0.05<-0.5,0.5>"
leg_load_sensor_delay: 0
conditional:
  - states: "EarlyStance LateStance"
    reflexes:
      - target: "*"  # FeedForwardController: every muscle of the leg
        C0: "0.05~0.01<0.01,1>"
  - states: "Liftoff"
    reflexes:
      - target: "*"  # FeedForwardController: every muscle of the leg
        C0: "0.05~0.01<0.01,1>"
  - states: "Swing Landing"
    reflexes:
      - target: "*"  # FeedForwardController: every muscle of the leg
        C0: "0.05~0.01<0.01,1>"
  - states: "EarlyStance LateStance Liftoff"
    reflexes:
      - target: "tib_ant"
        delay: 0.02
        min_control_value: 0.0
        KL: "0.8~0.2<0,10>"
        L0: "0.8~0.1<0.5,1>"
  - states: "Swing"
    reflexes:
      - target: "tib_ant"
        delay: 0.02
        min_control_value: 0.0
        KL: "2.5~0.2<0,10>"
        L0: "0.8~0.1<0.5,1>"
  - states: "Landing"
    reflexes:
      - target: "tib_ant"
        delay: 0.02
        min_control_value: 0.0
        KL: "0.4~0.2<0,10>"
        L0: "0.8~0.1<0.5,1>"
  - states: "EarlyStance LateStance Liftoff Swing Landing"
    reflexes:
      - target: "tib_ant"
        source: "soleus"
        delay: 0.04
        KF: "-1~0.2<-10,0>"
  - states: "EarlyStance LateStance"
    reflexes:
      - target: "hamstrings"
        delay: 0.005
        KL: "0.4~0.2<0,10>"
        L0: "1~0.1<0.5,1.1>"
        KV: "0.2~0.2<0,10>"
      - target: "glut_max"
        delay: 0.005
        KL: "0.5~0.2<0,10>"
        L0: "1~0.1<0.5,1.1>"
        KV: "0.2~0.2<0,10>"
      - target: "vasti"
        delay: 0.01
        KL: "0.6~0.2<0,10>"
        L0: "0.8~0.1<0.5,0.85>"
        KV: "0.2~0.2<0,10>"
  - states: "LateStance Liftoff"
    reflexes:
      - target: "soleus"
        delay: 0.02
        KF: "1~0.2<0,10>"
      - target: "gastroc"
        delay: 0.02
        KF: "1~0.2<0,10>"
  - states: "EarlyStance LateStance"
    reflexes:
      - target: "hamstrings"
        source: "pelvis_tilt"
        delay: 0.005
        P0: "0~0.1<-0.5,0.5>"
        KP: "0.8~0.1<-10,10>"
        KV: "0.5~0.1<-10,10>"
      - target: "glut_max"
        source: "pelvis_tilt"
        delay: 0.005
        P0: "0~0.1<-0.5,0.5>"
        KP: "0.2~0.1<-10,10>"
        KV: "0.7~0.1<-10,10>"
      - target: "iliopsoas"
        source: "pelvis_tilt"
        delay: 0.005
        P0: "0~0.1<-0.5,0.5>"
        KP: "-1~0.1<-10,10>"
        KV: "-1~0.1<-10,10>"
  - states: "Liftoff"
    reflexes:
      - target: "iliopsoas"
        delay: 0.005
        min_control_value: 0.0
        KL: "1~0.2<0,10>"
        L0: "0.8~0.1<0.5,1.1>"
      - target: "rect_fem"
        delay: 0.005
        min_control_value: 0.0
        KL: "1.2~0.2<0,10>"
        L0: "0.9~0.1<0.5,1.1>"
  - states: "Swing"
    reflexes:
      - target: "bifemsh"
        delay: 0.01
        min_control_value: 0.0
        KL: "1.5~0.2<0,10>"
        L0: "1~0.1<0.5,1.1>"
  - states: "Swing"
    reflexes:
      - target: "iliopsoas"
        delay: 0.005
        min_control_value: 0.0
        KL: "1.5~0.2<0,10>"
        L0: "0.8~0.1<0.5,1.1>"
  - states: "Landing"
    reflexes:
      - target: "iliopsoas"
        delay: 0.005
        min_control_value: 0.0
        KL: "1.5~0.2<0,10>"
        L0: "0.8~0.1<0.5,1.1>"
  - states: "Landing"
    reflexes:
      - target: "hamstrings"
        delay: 0.005
        KL: "0.4~0.2<0,10>"
        L0: "1~0.1<0.5,1.1>"
      - target: "glut_max"
        delay: 0.005
        KL: "0.5~0.2<0,10>"
        L0: "1~0.1<0.5,1.1>"
      - target: "vasti"
        delay: 0.01
        KL: "0.6~0.2<0,10>"
        L0: "0.8~0.1<0.5,0.85>"
