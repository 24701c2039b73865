# Kabanyachyi & Hrytsan's setting: transport aircraft on gentle maneuvers, the classical washout against cueing
# along separate degrees of freedom with physical and differential thresholds; the report gives
# the perception onset delay per degree of freedom.
name: transport-threshold
description: >-
  Kabanyachyi & Hrytsan: business jet and transport on the transport plan, washout (baseline) vs threshold
  cueing along separate degrees of freedom, with perception onset delays per degree of freedom.
flights:
  - {aircraft: global5000, plan: transport, profile: smooth, seed: 0}
  - {aircraft: b737, plan: transport, profile: smooth, seed: 0}
mcas: [baseline, threshold]
platform: sivor
base_hz: 120
on_collision: continue
figures: true
onsets: true
