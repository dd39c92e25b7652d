// `cellmap new-cell`: an integrator's first step, a folder holding a graph for their cell and the files it reads.
#pragma once
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace cellmap::runner {

struct NewCellOptions {
  std::string urdf;
  std::string recording;                  // a StreamRecorder folder: raw-depth mapping
  std::string mesh;                       // a Device Portal spatial-mapping mesh: mesh-sampled mapping; with a
                                          // recording of the same session, the mesh referenced with its depth frames
  std::string base;                       // the link the robot stands on; empty: the robot model's choice
  std::vector<std::string> joints;        // name=radians
  std::vector<std::string> packages;      // name=folder, for package:// mesh URIs
  std::vector<double> seed;               // x y z yaw, or x y z roll pitch yaw (degrees), in the map (z up)
  std::string out;
  bool force = false;
};

// Where the shipped graphs are: $CELLMAP_GRAPHS, the install's share/cellmap/graphs, or the source tree's.
std::filesystem::path shipped_graphs_dir();

// Writes the cell folder (graph, robot sub-graph, seed, empty zones and edits; the pipeline for what it is given), each file atomically; refuses to
// replace an existing file without `force`. Before any file is written, `load_robot` (when given) is handed the
// robot sub-graph, written to a folder of its own, and the path it will have in the cell (for its messages), and
// returns false when that robot does not load (having said why): then nothing is written. Returns the graph's
// path; throws cellmap::Error on bad input.
using LoadRobot = std::function<bool(const std::filesystem::path& trial, const std::filesystem::path& in_cell)>;
std::filesystem::path write_new_cell(const NewCellOptions& o, std::ostream& out, const LoadRobot& load_robot = {});

}  // namespace cellmap::runner
