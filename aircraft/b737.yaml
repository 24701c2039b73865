# Boeing 737 (JSBSim's stock model): the transport aircraft, stand-in for Kabanyachyi & Hrytsan's An-74.
name: b737
model: "737"
model_dir: models   # copy without input sockets (aircraft/models/README.md)
role: transport
description: >-
  Twin-jet transport from the jsbsim package, standing in for the An-74TK-200 of Kabanyachyi & Hrytsan
  (no An-74 model is public); trims in level flight and in turns.
initial:
  alt_m: 6096.0
  vt_mps: 160.0
  heading_deg: 0.0
  lat_deg: 0.0
  lon_deg: 0.0
trim: full
limits:
  nz_max_g: 2.0
  nz_min_g: 0.0
  alpha_max_deg: 12.0
  bank_max_deg: 30.0
maneuvers: [level, turn, climb, descent, step, pitch_doublet]
pilot:              # scripted-pilot gains (cosim/pilots/laws.py, PilotGains)
  q_ff: 0.0         # a conventional elevator: no rate-command FCS to feed
  nz_kp: 0.05
  nz_ki: 0.4
  nz_lag_s: 0.1
  q_kd: 0.0
  p_ff: 0.3
  p_kp: 1.5
  bank_kp: 2.0
  beta_kp: 0.0
  beta_ki: 0.0
  speed_kp: 0.05
  speed_ki: 0.01
  elevator_min: -1.0
  elevator_max: 1.0
  alt_kp: 0.1
  vs_kp: 0.03
  heading_kp: 1.0
