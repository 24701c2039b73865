# Model-predictive cueing (cosim/cueing/mpc.py) on the longitudinal and lateral channels, the
# baseline washout's heave and rotational channels. x is limited to the arm's share of the
# travel (README: margins); the aircraft's future is not known (held constant).
name: mpc
kind: mpc
description: MPC on x/pitch-tilt and y/roll-tilt with the vestibular model inside, OSQP
horizon_s: 2.0
solve_every_s: 0.1
x:                      # the rail carries the longitudinal travel's low frequencies
  p_m: 0.75
  v_mps: 2.0
  a_mps2: 5.0
  tilt_deg: 25.0
  tilt_rate_dps: 6.0
y:
  p_m: 1.5
  v_mps: 1.5
  a_mps2: 4.0
  tilt_deg: 25.0
  tilt_rate_dps: 6.0
weights:
  otolith: 1.0
  canal: 0.05
  p: 0.02
  v: 0.02
  tilt: 0.0
  a: 0.0001
  tilt_rate: 0.05
washout:
  name: baseline
  translational: {zeta: [1.0, 1.0, 1.0], wn_rps: [2.5, 4.0, 4.0]}
  rotational: {wn_rps: [1.0, 1.0, 1.0]}
  tilt: {zeta: [1.0, 1.0], wn_rps: [1.564, 3.446], rate_limit_dps: 0.0, max_tilt_deg: 30.0}
  rail: {zeta: 0.7, wn_rps: 0.6283, travel_m: 3.5}
