# Safety zones in the robot's base frame (see `cellmap describe zones.read`). None yet.
zones: []
