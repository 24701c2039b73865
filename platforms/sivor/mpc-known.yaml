# Model-predictive cueing (cosim/cueing/mpc.py) on every degree of freedom: surge/pitch with the
# rail, sway/roll, heave, yaw. The box lies inside the platform's motion envelope: every corner
# (rail at either end too) is reached from neutral the way the envelope gets there, the wrist off
# its singularity, 0.20 m clear of everything (tests/test_mpc.py). Each axis is 0.67-0.75 of the
# box the neutral search asks to fit (x 0.3, y 0.6, z 0.3 m, roll 30, pitch 20, yaw 10 deg;
# scripts/neutral_search.py), of which the shipped neutral holds 73 % on every axis at once;
# speeds and accelerations stay inside what the joints allow there.
name: mpc-known
kind: mpc
description: MPC as mpc.yaml, told the scripted flight's future (flown beforehand)
horizon_s: 2.0
solve_every_s: 0.1
future: known           # the scripted flight flown beforehand: the MPC sees its future
w_otolith: 1.0          # per (m/s^2)^2 of perceived specific force error
w_canal: 20.0           # per (rad/s)^2 of perceived rate error
error_decay_s: 1.0     # perceived errors ahead weigh exp(-t / this): the held future is a guess
rail: {p_m: 2.5, v_mps: 2.0, a_mps2: 6.0, w_p: 0.01, w_v: 0.05, w_a: 0.001}
x:    {p_m: 0.2, v_mps: 0.8, a_mps2: 6.0, w_p: 0.5, w_v: 0.2, w_a: 0.001}
y:    {p_m: 0.45, v_mps: 0.8, a_mps2: 4.0, w_p: 0.1, w_v: 0.1, w_a: 0.001}
z:    {p_m: 0.2, v_mps: 0.8, a_mps2: 4.0, w_p: 0.2, w_v: 0.1, w_a: 0.001}
roll:  {p_deg: 22.0, v_dps: 60.0, a_dps2: 200.0, w_p: 0.05, w_v: 0.0, w_a: 0.001}
pitch: {p_deg: 15.0, v_dps: 40.0, a_dps2: 150.0, w_p: 0.05, w_v: 0.0, w_a: 0.001}
yaw:   {p_deg: 7.0, v_dps: 20.0, a_dps2: 60.0, w_p: 0.2, w_v: 0.0, w_a: 0.001}
