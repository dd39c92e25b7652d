# Voxel edits in the robot's base frame (see `cellmap describe occupancy.read_edits`). None yet.
edits: []
