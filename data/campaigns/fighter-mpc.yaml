# The SIVOR study's flights with the two washouts, the model-predictive cueing, and the MPC told the
# scripted flight's future (mpc-known), side by side.
name: fighter-mpc
description: >-
  F-16 fighter plan, smooth and aggressive: washout baseline (MCA1), tuned (MCA2), MPC and MPC
  with the known future on the KR 1000 titan-class arm on a rail.
flights:
  - {aircraft: f16, plan: fighter, profile: smooth, seed: 0}
  - {aircraft: f16, plan: fighter, profile: aggressive, seed: 0}
mcas: [baseline, tuned, mpc, mpc-known]
platform: sivor
base_hz: 120
on_collision: continue
figures: true
