# For comparison: the translational channel fed with the body-axis acceleration (see
# cosim/cueing/washout.py, step 2); everything else as the preset it is named after.
name: tuned-body
kind: washout
description: SIVOR classical washout, tuned for fighter maneuvers (the SIVOR study, MCA2), body-axis translational input
translational:
  frame: body           # a = f + g in the aircraft's body axes, as the SIVOR study's text reads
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
