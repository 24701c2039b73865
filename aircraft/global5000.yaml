# Bombardier Global 5000 (JSBSim's stock model): the business jet SIVOR is tuned for.
name: global5000
model: global5000
role: business_jet
description: Business jet from the jsbsim package; flies gentle turns, climbs and descents only.
initial:
  alt_m: 6096.0      # FL200
  vt_mps: 150.0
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
  nz_kp: 0.15
  nz_ki: 0.4
  nz_lag_s: 0.0     # no lag: with 0.1 s this loop oscillates (0.65 g rms error)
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
