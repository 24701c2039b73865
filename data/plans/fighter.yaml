# The SIVOR study's flight plan (section 2.1, Figure 3): a 180 deg turn, a 360 deg turn, a loop and an
# Immelmann, with about 10 s of level flight between them; flown smooth (controlled, no
# afterburner) and aggressive (abrupt inputs, only completing the task).
name: fighter
description: the SIVOR study's fighter plan (turn180, turn360, loop, immelmann)
profiles:
  smooth:
    g_onset_gps: 1.5
    roll_rate_dps: 60.0
    roll_accel_dps2: 120.0    # full roll rate after 0.5 s
    turn_bank_deg: 60.0       # 2 g level turn
    loop_g: 4.0
    immelmann_g: 4.0
    throttle_max: 0.5         # military power: no afterburner
    pull_throttle: 0.5        # loops at military power
    variability: {gain_rel: 0.03, timing_s: 0.3}
  aggressive:
    g_onset_gps: 6.0
    roll_rate_dps: 180.0
    roll_accel_dps2: 900.0    # full roll rate after 0.2 s
    turn_bank_deg: 75.0       # 3.9 g level turn
    loop_g: 6.0
    immelmann_g: 6.0
    throttle_max: 1.0         # full afterburner
    pull_throttle: 1.0
    variability: {gain_rel: 0.03, timing_s: 0.3}
maneuvers:
  - {type: level, duration_s: 10}
  - {type: turn, name: turn180, heading_change_deg: 180}
  - {type: level, duration_s: 10}
  - {type: turn, name: turn360, heading_change_deg: 360}
  - {type: level, duration_s: 10}
  - {type: loop, name: loop}
  - {type: level, duration_s: 10}
  - {type: immelmann, name: immelmann}
  - {type: level, duration_s: 10}
