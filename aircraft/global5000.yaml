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
