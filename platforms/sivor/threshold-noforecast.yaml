# Kabanyachyi & Hrytsan's threshold cueing with the forecast off (the perception function itself, not its
# Table 1 forecast), in front of the baseline washout: what the forecast buys, by comparison.
name: threshold-noforecast
kind: threshold
description: Kabanyachyi & Hrytsan threshold cueing without the forecast (perception function itself), for comparison
gate:
  intensity_gain: 1.0
  return_s: 2.0
  realign_s: 5.0
  forecast: false
washout:
  name: baseline
  translational: {zeta: [1.0, 1.0, 1.0], wn_rps: [2.5, 4.0, 4.0]}
  rotational: {wn_rps: [1.0, 1.0, 1.0]}
  tilt: {zeta: [1.0, 1.0], wn_rps: [5.0, 8.0], rate_limit_dps: 0.0, max_tilt_deg: 30.0}
  rail: {zeta: 0.7, wn_rps: 0.6283, travel_m: 2.0}
