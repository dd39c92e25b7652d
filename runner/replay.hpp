// `cellmap replay`: a recording served over hl2ss's protocol on 127.0.0.1 (the hl2ss plugin's replay graph).
#pragma once
#include <string>
#include <vector>

#include "cellmap/engine/engine.hpp"

namespace cellmap::runner {

struct ReplayArgs {
  std::string recording;  // a StreamRecorder folder, or a simulated cell's output holding one in recording/
  std::string mesh;       // optional: served on the spatial-mapping port
  int port = 3805;
  int mesh_port = 3813;
  double rate = 0;
  int loops = 1;
  double linger = 2;
  std::vector<std::string> faults;
};

// The shipped graph (graphs/hl2ss/replay.yaml, or replay_mesh.yaml with a mesh) with the arguments as --set.
engine::RunRequest replay_request(const ReplayArgs& a);

}  // namespace cellmap::runner
