#include "replay.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "cellmap/kit/stream_recorder.hpp"
#include "new_cell.hpp"

namespace fs = std::filesystem;

namespace cellmap::runner {

engine::RunRequest replay_request(const ReplayArgs& a) {
  fs::path recording = a.recording;
  // A simulated cell's output folder (graphs/simulate_cell.yaml) holds its recording one level down.
  // The layout is the kit's (the reader's and sim's writer's), so the runner spells no file name of it.
  const auto has_lut = [](const fs::path& f) { return fs::exists(kit::StreamRecorderLayout{f}.lut()); };
  if (!has_lut(recording) && has_lut(recording / "recording")) recording /= "recording";
  engine::RunRequest req;
  req.graph = shipped_graphs_dir() / "hl2ss" / (a.mesh.empty() ? "replay.yaml" : "replay_mesh.yaml");
  req.sets = {{"recording", fs::absolute(recording).string()},
              {"port", std::to_string(a.port)},
              {"mesh_port", std::to_string(a.mesh_port)},
              {"rate", fmt::format("{}", a.rate)},
              {"loops", std::to_string(a.loops)},
              {"linger", fmt::format("{}", a.linger)},
              {"faults", a.faults.empty() ? "none" : fmt::format("{}", fmt::join(a.faults, ","))}};
  if (!a.mesh.empty()) req.sets.emplace_back("mesh", fs::absolute(a.mesh).string());
  return req;
}

}  // namespace cellmap::runner
