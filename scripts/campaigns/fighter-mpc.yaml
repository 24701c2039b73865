# Seed 2's flights with the two washouts and the model-predictive cueing side by side
# (issue #9: MPC is not yet better than the tuned washout on this platform; see the README).
name: fighter-mpc
description: >-
  F-16 fighter plan, smooth and aggressive: washout baseline (MCA1), tuned (MCA2) and MPC on
  the KR 1000 titan-class arm on a rail.
flights:
  - {aircraft: f16, plan: fighter, profile: smooth, seed: 0}
  - {aircraft: f16, plan: fighter, profile: aggressive, seed: 0}
mcas: [baseline, tuned, mpc]
platform: sivor
base_hz: 120
on_collision: continue
figures: true
