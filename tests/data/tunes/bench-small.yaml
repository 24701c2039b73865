# The bench test's short tune: two parameters of the baseline washout on the bench's campaign
# pair, so its first population is scipy's smallest (5 candidates) and the start.
name: bench-small
campaign: ../campaigns/bench-pair.yaml
preset: baseline
parameters:
  - {key: translational.wn_rps.0, lower: 1.0, upper: 6.0}
  - {key: tilt.wn_rps.0, lower: 1.0, upper: 8.0}
optimizer: {method: differential_evolution, popsize: 1, maxiter: 3, seed: 0}
