# The bench test's throughput campaign: two runs, so one worker and two both have work to time.
name: bench-pair
description: Two washout runs of the fighter flight, for timing campaign throughput in a test.
flights:
  - {aircraft: f16, plan: fighter, profile: smooth, seed: 0}
mcas: [baseline, tuned]
platform: sivor
base_hz: 120
on_collision: continue
figures: false
