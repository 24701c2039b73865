# Gentle flight for the business jet and the transport (Kabanyachyi & Hrytsan's setting): turns at airline
# bank angles, a climb and a descent, with level flight between them.
name: transport
description: gentle turns, a climb and a descent for business jets and transports
profiles:
  smooth:
    g_onset_gps: 0.3
    roll_rate_dps: 5.0
    roll_accel_dps2: 5.0
    turn_bank_deg: 20.0
    throttle_max: 1.0
    level_bank_max_deg: 10.0
    climb_vs_mps: 6.0
    variability: {gain_rel: 0.03, timing_s: 0.3}
  aggressive:
    g_onset_gps: 1.0
    roll_rate_dps: 12.0
    roll_accel_dps2: 30.0
    turn_bank_deg: 30.0
    throttle_max: 1.0
    level_bank_max_deg: 15.0
    climb_vs_mps: 12.0
    variability: {gain_rel: 0.03, timing_s: 0.3}
maneuvers:
  - {type: level, duration_s: 10}
  - {type: turn, name: turn90, heading_change_deg: 90}
  - {type: level, duration_s: 10}
  - {type: climb, altitude_change_m: 300}
  - {type: level, duration_s: 10}
  - {type: turn, name: turn180, heading_change_deg: -180}
  - {type: level, duration_s: 10}
  - {type: descent, altitude_change_m: 300}
  - {type: level, duration_s: 10}
