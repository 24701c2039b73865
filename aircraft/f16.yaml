# General Dynamics F-16 (JSBSim's stock model): the fighter, stand-in for seed 2's ADMIRE.
name: f16
model: f16
model_dir: models   # corrected copy: flaperon sign (aircraft/models/README.md)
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
