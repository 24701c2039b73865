# A short campaign to check an installation: the F-16 through the checkout plan's first 8 s
# (level, then an aileron roll), baseline washout on the SIVOR arm, with figures and report.
name: checkout
description: installation check, F-16 checkout plan (8 s), baseline washout on the SIVOR arm
flights:
  - {aircraft: f16, plan: checkout, profile: smooth, seed: 0}
mcas: [baseline]
platform: sivor
base_hz: 120
on_collision: continue
duration_s: 8.0
figures: true
