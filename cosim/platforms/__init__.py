"""Motion platforms: kinematics, limits, the PyBullet adapter, and the felt motion."""
