# Tune the SIVOR baseline washout's surge, tilt and rail on the SIVOR study's fighter flights: minimize the
# whole-flight masked RMSE (relative to the baseline's) with no collision and no workspace limit
# hit. `cosim tune fighter-baseline --out runs/tune` (23.5 min on 2 cores
# at these settings; --executor ray spreads it over a cluster).
name: fighter-baseline-tuned
campaign: ../campaigns/fighter-washout.yaml
preset: baseline
parameters:
  - {key: translational.wn_rps.0, lower: 1.0, upper: 6.0}
  - {key: translational.wn_rps.1, lower: 1.5, upper: 8.0}
  - {key: tilt.wn_rps.0, lower: 1.0, upper: 8.0}
  - {key: tilt.wn_rps.1, lower: 1.0, upper: 10.0}
  - {key: rotational.wn_rps.0, lower: 0.5, upper: 4.0}
  - {key: rail.wn_rps, lower: 0.2, upper: 2.0}
optimizer: {method: differential_evolution, popsize: 3, maxiter: 4, seed: 0}
