# The tuned washout with a 3 deg/s tilt-rate limit (Groen & Bles: tilt stays unnoticed below
# about 3 deg/s): not in the SIVOR study, to show what the limit changes.
name: tuned-tiltlimit
kind: washout
description: tuned washout with tilt rate limited to 3 deg/s
translational:
  frame: inertial       # classical: f rotated by the cockpit's attitude, g added (body: the paper's text)
  zeta: [1.0, 1.0, 1.0]
  wn_rps: [0.782, 1.723, 1.723]
rotational:
  wn_rps: [1.42, 0.75, 0.8]
tilt:
  zeta: [1.0, 1.0]
  wn_rps: [1.564, 3.446]
  rate_limit_dps: 3.0
  max_tilt_deg: 30.0
rail:
  zeta: 0.7
  wn_rps: 0.11
  travel_m: 3.5
