# A full flight simulator's motion system: a six-actuator Stewart platform (hexapod) of the
# 60-inch-stroke class under an airline-type cockpit, like the An-74TK-200 full flight simulator
# on which Kabanyachyi & Hrytsan developed motion cueing along separate degrees of freedom.
# World frame: x forward, y left, z up, the floor at z = 0 (the simulator frame is x forward,
# y right, z down). No vendor data sheet gives this machine joint by joint: the geometry below
# is cosim's, chosen so that the single-axis envelope is that of the class (actuator stroke
# 60 in = 1.524 m; surge and sway about +-1.2 m, heave about +-0.8 m, roll and pitch about +-25 deg,
# yaw beyond +-30 deg; docs/design.md prints the margins computed from it). Speeds and
# accelerations are of the class (about 0.8 m/s and 0.6 g per actuator), stated here as ours.
name: ffs
kind: hexapod                 # a Stewart platform (cosim/platforms/hexapod.py)
description: 60-inch-stroke class six-actuator hexapod with an airline cockpit (full flight simulator)
sources:
  - "class figures: 60-inch (1.524 m) actuator stroke, the usual FFS envelope of surge/sway/heave about +-1 m and roll/pitch +-25 deg, yaw +-30 deg"
  - "geometry: cosim's design to those figures (base and upper joint circles, leg lengths); no public joint-by-joint data sheet used"
base:                         # base joints: three pairs on a circle, on pedestals
  radius_m: 2.0
  half_angle_deg: 10.0        # each pair's joints this far either side of the pair's centre
  phase_deg: 0.0              # pair centres at 0, 120, 240 deg (the upper pairs at 60, 180, 300)
  height_m: 0.30              # floor -> base joint centres
upper:                        # upper joints, upper-platform axes (origin at the circle's centre)
  radius_m: 1.6
  half_angle_deg: 10.0
  phase_deg: 0.0
  height_m: -0.20             # the joints hang this far below the upper platform's origin
actuator:                     # six identical legs, joint centre to joint centre
  min_length_m: 2.20          # fully retracted
  stroke_m: 1.524             # 60 in
  speed_mps: 0.8
  accel_mps2: 6.0
  stroke_margin_m: 0.05       # the envelope keeps each leg this far from both ends (cushions)
  base_joint_max_deg: 40.0    # a leg's angle from its neutral direction at either joint
  upper_joint_max_deg: 40.0
  cylinder_radius_m: 0.11
  rod_radius_m: 0.06
  joint_allowance_m: 0.20     # joint hardware at each end, not a collision shape
cockpit:                      # upper-platform axes
  size_m: [3.6, 3.0, 2.6]     # the cab with its visual system: length, width, height
  centre_m: [0.3, 0.0, 1.6]   # the box's centre: its floor 0.3 m above the platform's origin
  eye_m: [1.2, 0.5, 1.5]      # the captain's eye (left seat)
park:
  leg_length_m: 2.27          # every leg near its retracted end: the cab down for boarding
safety:
  on_collision: halt
  clearance_query_m: 1.0
  park_to_neutral_s: 8.0
  protection_margin_m: 0.10   # halt once braking from now would end closer (0: at contact)
  envelope_clearance_m: 0.20  # every target pose clears every obstacle (legs, cab, floor) by this
  wrist_margin_deg: 0.0       # (an arm's setting; a hexapod has no wrist)
  clearance_every_frame: false # measure the clearance only where its bound could matter
pipeline:                     # transport-delay stages, pilot's control -> felt motion
  input_sampling_ms: 8.333    # the host reads the controls once a frame (120 Hz)
  host_frame_ms: 8.333        # and outputs the frame's result one frame later
  link_ms: 5.0                # host -> motion computer (rounded up to whole frames)
  motion_computer_ms: 4.0     # the motion computer's frame and processing
  servo_bandwidth_hz: 8.0     # actuator servo response (ours: electric FFS actuators, 8-10 Hz)
  servo_damping: 1.0          # critically damped: never overshoots its command
