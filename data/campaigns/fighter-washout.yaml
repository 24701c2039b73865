# The SIVOR study's experiment: the F-16 flies the fighter plan smooth and aggressive; the SIVOR classical
# washout with the baseline (MCA1) and tuned (MCA2) parameters cues it on the arm, as printed and
# with a 3 deg/s tilt-rate limit (the paper prints none); and, as
# the paper calls for, model-predictive cueing (MPC) beside them. The report sets the paper's
# Figure 13 beside each reading.
name: fighter-washout
description: >-
  The SIVOR study: F-16 fighter plan (180 and 360 deg turns, loop, Immelmann), smooth and
  aggressive, classical washout baseline vs tuned (as printed and with a 3 deg/s tilt-rate
  limit), and model-predictive cueing, on the KR 1000 titan-class arm on a rail.
flights:
  - {aircraft: f16, plan: fighter, profile: smooth, seed: 0}
  - {aircraft: f16, plan: fighter, profile: aggressive, seed: 0}
mcas: [baseline, tuned, baseline-tiltlimit, tuned-tiltlimit, mpc]
platform: sivor
base_hz: 120
# the paper reviewed every run for collisions afterwards rather than halting: record and go on
on_collision: continue
figures: true
