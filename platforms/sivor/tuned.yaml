# MCA2 of the SIVOR study: the tuned washout (section 3), exactly as printed. The paper gives no new
# damping ratios, so the baseline's are kept.
name: tuned
kind: washout
description: SIVOR classical washout, tuned for fighter maneuvers (the SIVOR study, MCA2)
translational:
  frame: inertial       # classical: f rotated by the cockpit's attitude, g added (body: the paper's text)
  zeta: [1.0, 1.0, 1.0]
  wn_rps: [0.782, 1.723, 1.723]
rotational:
  wn_rps: [1.42, 0.75, 0.8]
tilt:
  zeta: [1.0, 1.0]
  wn_rps: [1.564, 3.446]
  rate_limit_dps: 0.0
  max_tilt_deg: 30.0
rail:
  zeta: 0.7
  wn_rps: 0.11
  travel_m: 3.5
