# The seed hologram's pose as the headset exported it: the robot base, roughly, in the map (z up).
position: [0.69, 1.54, -1.6]
orientation: [0, 0, 0.7716, 0.6361]   # qx qy qz qw: yaw 101 degrees (the truth is 90)
