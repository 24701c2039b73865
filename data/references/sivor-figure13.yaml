# Figure 13 of "Experimental Evaluation of Classical Washout Filter Configurations for Fighter
# Jet Motion Cueing" (the SIVOR study), transcribed once: RMSE of the threshold-masked error and
# zero-lag Rxy of the pilot's vestibular outputs, aircraft (ADMIRE) against SIVOR.
# Each row is the printed row, in the printed column order:
#   whole MCA1, whole MCA2, M1 MCA1, M1 MCA2, M2 MCA1, M2 MCA2, M3 MCA1, M3 MCA2, M4 MCA1, M4 MCA2
# MCA1 is the baseline washout, MCA2 the tuned one; M1-M4 are the 180 deg turn, the 360 deg
# turn, the loop and the Immelmann. The paper prints no units: the otolith rows are read as
# m/s^2 and the canal rows as deg/s (its thresholds, 0.08 m/s^2 and 3 deg/s, are stated so).
# tests/test_published.py checks this file against the paper's text.
source: Experimental Evaluation of Classical Washout Filter Configurations for Fighter Jet Motion Cueing, Figure 13
columns: [whole, turn180, turn360, loop, immelmann]
plan: fighter             # the campaign flights it compares with: this plan, profile = flight
mcas: [MCA1, MCA2]
# cosim's presets for the paper's MCAs, per reading: as printed, and with a 3 deg/s tilt-rate
# limit (Groen & Bles), which the paper does not print
readings:
  printed: {MCA1: baseline, MCA2: tuned}
  tilt 3 deg/s: {MCA1: baseline-tiltlimit, MCA2: tuned-tiltlimit}
flights:
  smooth:
    otolith_x:
      rmse: [3.576, 3.179, 1.929, 0.674, 2.665, 1.158, 5.259, 5.402, 4.783, 5.109]
      rxy:  [0.819, 0.976, 0.752, 0.830, 0.094, 0.471, 0.863, 0.979, 0.884, 0.989]
    otolith_y:
      rmse: [0.407, 0.357, 0.217, 0.140, 0.249, 0.133, 0.324, 0.371, 0.930, 0.854]
      rxy:  [0.039, -0.147, 0.288, 0.173, -0.014, -0.160, 0.508, 0.162, -0.038, -0.293]
    otolith_z:
      rmse: [1.286, 1.299, 0.446, 0.456, 0.554, 0.567, 1.619, 1.634, 2.916, 2.938]
      rxy:  [-0.076, -0.267, -0.025, -0.201, -0.056, -0.323, -0.048, -0.203, -0.094, 0.330]
    scc_x:
      rmse: [6.251, 6.662, 2.138, 2.542, 2.331, 2.822, 0.651, 0.924, 17.110, 17.910]
      rxy:  [0.426, 0.238, 0.362, 0.212, 0.543, 0.187, 0.715, 0.198, 0.396, 0.241]
    scc_y:
      rmse: [1.475, 1.527, 0.614, 0.653, 0.497, 0.541, 2.413, 2.389, 2.747, 2.955]
      rxy:  [0.238, 0.213, 0.041, -0.038, 0.110, 0.036, 0.285, 0.295, 0.260, 0.179]
    scc_z:
      rmse: [0.361, 0.292, 0.312, 0.321, 0.256, 0.259, 0.141, 0.123, 0.827, 0.554]
      rxy:  [-0.016, 0.012, 0.122, -0.043, 0.068, 0.015, 0.248, 0.489, -0.223, 0.005]
  aggressive:
    otolith_x:
      rmse: [4.437, 4.488, 4.768, 3.404, 3.500, 2.810, 4.614, 5.643, 4.939, 5.215]
      rxy:  [0.850, 0.970, 0.904, 0.949, 0.051, 0.461, 0.933, 0.990, 0.811, 0.968]
    otolith_y:
      rmse: [0.908, 0.880, 1.064, 1.039, 1.151, 0.973, 0.493, 0.486, 1.317, 1.398]
      rxy:  [0.161, 0.027, 0.202, 0.088, 0.268, 0.204, 0.319, 0.243, -0.004, -0.241]
    otolith_z:
      rmse: [2.214, 2.262, 2.172, 2.215, 2.150, 2.210, 1.487, 1.518, 3.789, 3.865]
      rxy:  [0.022, -0.167, 0.095, -0.154, 0.055, -0.155, -0.076, -0.185, 0.016, -0.181]
    scc_x:
      rmse: [9.020, 10.398, 8.903, 11.486, 8.271, 10.732, 3.067, 4.327, 17.351, 18.341]
      rxy:  [0.553, 0.251, 0.672, 0.293, 0.659, 0.206, 0.763, 0.344, 0.412, 0.241]
    scc_y:
      rmse: [2.217, 2.433, 2.944, 3.219, 2.107, 2.412, 2.062, 2.231, 2.399, 2.624]
      rxy:  [0.101, 0.058, -0.026, -0.085, 0.057, 0.003, 0.116, 0.099, 0.267, 0.202]
    scc_z:
      rmse: [0.755, 0.460, 0.796, 0.531, 0.534, 0.392, 0.444, 0.287, 1.427, 0.798]
      rxy:  [-0.055, 0.029, 0.191, 0.137, 0.030, 0.126, -0.128, -0.015, -0.462, -0.067]
