# The baseline washout (the SIVOR study, MCA1) with a 3 deg/s tilt-rate limit (Groen & Bles: tilt stays
# unnoticed below about 3 deg/s): the paper prints no limit; everything else as printed.
name: baseline-tiltlimit
kind: washout
description: baseline washout (the SIVOR study, MCA1) with tilt rate limited to 3 deg/s
translational:          # eq. (3): s^2 / (s^2 + 2 zeta wn s + wn^2), x / y / z
  frame: inertial       # classical: f rotated by the cockpit's attitude, g added (body: the paper's text)
  zeta: [1.0, 1.0, 1.0]
  wn_rps: [2.5, 4.0, 4.0]
rotational:             # eq. (4): s / (s + wn), roll / pitch / yaw
  wn_rps: [1.0, 1.0, 1.0]
tilt:                   # eq. (5) on f_x (pitch tilt) and f_y (roll tilt)
  zeta: [1.0, 1.0]
  wn_rps: [5.0, 8.0]
  rate_limit_dps: 3.0   # Groen & Bles: tilt below about 3 deg/s goes unnoticed
  max_tilt_deg: 30.0
rail:                   # eq. (5), low-frequency share of the longitudinal travel
  zeta: 0.7
  wn_rps: 0.6283
  travel_m: 2.0
