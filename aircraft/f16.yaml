# General Dynamics F-16 (JSBSim's stock model): the fighter, stand-in for the SIVOR study's ADMIRE.
name: f16
model: f16
model_dir: models   # corrected copy: flaperon sign (aircraft/models/README.md)
yaw_damper_property: fcs/yaw-rate-norm
role: fighter
description: >-
  F-16 from the jsbsim package. Elevator is a g / pitch-rate command (negative = pull),
  aileron a roll-rate command; throttle above 0.5 is afterburner.
initial:
  alt_m: 3048.0      # 10 000 ft
  vt_mps: 243.84     # 800 ft/s
  heading_deg: 0.0
  lat_deg: 0.0
  lon_deg: 0.0
trim: full
afterburner_above: 0.5
limits:
  nz_max_g: 7.0
  nz_min_g: -1.0
  alpha_max_deg: 25.0
  bank_max_deg: 180.0
maneuvers: [level, turn, loop, immelmann, roll, pitch_doublet, step, climb, descent]
pilot:              # scripted-pilot gains (cosim/pilots/laws.py, PilotGains)
  q_ff: 2.0         # the FCS is a pitch-rate command (6.2 per rad/s inside), fed partly
  nz_kp: 1.0
  nz_lag_s: 0.05    # the pilot senses nz with a lag; without it the loop limit-cycles at 60 Hz
  nz_ki: 1.0
  p_ff: 0.31821     # aileron is a roll-rate command: full stick = 3.14 rad/s
  p_kp: 0.0
  bank_kp: 2.0
  cancel_yaw_damper: true   # the damper (rudder + 100 r) would fight steady turns
  beta_kp: 0.0
  beta_ki: 0.0
  speed_kp: 0.05
  speed_ki: 0.01
  elevator_min: -1.0
  elevator_max: 0.44
  alt_kp: 0.2
  vs_kp: 0.03
  heading_kp: 1.0
