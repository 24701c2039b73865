# A functional check of the other maneuvers: an aileron roll, a pitch doublet and a control step
# (the kind of input a transport-delay test puts in), with level flight between them.
name: checkout
description: roll, pitch doublet and control step for checking a pilot and an aircraft
profiles:
  smooth:
    g_onset_gps: 2.0
    roll_rate_dps: 90.0
    roll_accel_dps2: 180.0
    throttle_max: 0.5
    variability: {gain_rel: 0.0, timing_s: 0.0}
maneuvers:
  - {type: level, duration_s: 3}
  - {type: roll, angle_deg: 360}
  - {type: level, duration_s: 5}
  - {type: pitch_doublet, g: 2.0, half_period_s: 1.5, after_s: 2}
  - {type: level, duration_s: 5}
  - {type: step, name: step_elevator, axis: elevator, amplitude: -0.1, delay_s: 1.0, hold_s: 2.0}
  - {type: level, duration_s: 5}
