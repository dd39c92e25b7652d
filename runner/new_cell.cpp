#include "new_cell.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <ostream>

#include "cellmap/error.hpp"
#include "cellmap/yaml_reader.hpp"
#include "serve/atomic_write.hpp"

namespace fs = std::filesystem;

namespace cellmap::runner {

namespace {

fs::path exe_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

// "NAME=VALUE" arguments as a YAML flow map; `value` checks one value and gives its YAML text.
template <class F>
std::string assignments_yaml(const std::vector<std::string>& args, const char* flag, const char* form, F value) {
  std::string s = "{";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto eq = args[i].find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == args[i].size())
      throw Error(fmt::format("{} {}: expected {}", flag, args[i], form));
    s += fmt::format("{}{}: {}", i ? ", " : "", yaml_quoted(args[i].substr(0, eq)), value(args[i], args[i].substr(eq + 1)));
  }
  return s + "}";
}

std::string joints_yaml(const std::vector<std::string>& joints) {
  return assignments_yaml(joints, "--joint", "NAME=RADIANS", [](const std::string& arg, const std::string& v) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (*end != '\0' || !std::isfinite(x))
      throw Error(fmt::format("--joint {}: '{}' is not a finite number of radians", arg, v));
    return v;
  });
}

std::string packages_yaml(const std::vector<std::string>& packages) {
  return assignments_yaml(packages, "--package", "NAME=FOLDER", [](const std::string& arg, const std::string& v) {
    const fs::path dir = fs::absolute(v).lexically_normal();
    if (!fs::is_directory(dir)) throw Error(fmt::format("--package {}: {} is not a folder", arg, dir.string()));
    return yaml_quoted(dir.string());
  });
}

std::string seed_yaml(const std::vector<double>& seed) {
  if (seed.empty())
    return "# Where the robot's base stands in the map (z up, metres), as the seed hologram was placed on the\n"
           "# headset or as read off the map. Registration starts here and searches about 30 cm and 30 degrees\n"
           "# around it. FILL IN before the first run: the values below are a placeholder.\n"
           "position: [0, 0, 0]\n"
           "orientation: [0, 0, 0, 1]   # qx qy qz qw\n";
  const double half = seed[3] * M_PI / 360.0;
  return fmt::format(
      "# Where the robot's base stands in the map (z up, metres): registration starts here and searches about\n"
      "# 30 cm and 30 degrees around it. Written by `cellmap new-cell --seed {} {} {} {}` (yaw in degrees).\n"
      "position: [{}, {}, {}]\n"
      "orientation: [0, 0, {}, {}]   # qx qy qz qw\n",
      seed[0], seed[1], seed[2], seed[3], seed[0], seed[1], seed[2], std::sin(half), std::cos(half));
}

}  // namespace

fs::path shipped_graphs_dir() {
  if (const char* env = std::getenv("CELLMAP_GRAPHS")) return env;
  const fs::path installed = exe_dir() / ".." / "share" / "cellmap" / "graphs";
  if (fs::exists(installed / "cell_raw_depth.yaml")) return installed.lexically_normal();
  return CELLMAP_SOURCE_GRAPHS;
}

fs::path write_new_cell(const NewCellOptions& o, std::ostream& out) {
  if (o.recording.empty() == o.mesh.empty()) throw Error("new-cell: give one of --recording DIR or --mesh FILE");
  for (double v : o.seed)
    if (!std::isfinite(v)) throw Error("new-cell: --seed values must be finite numbers");
  const fs::path graphs = shipped_graphs_dir();
  const bool raw = !o.recording.empty();
  const fs::path pipeline = graphs / (raw ? "cell_raw_depth.yaml" : "cell_mesh.yaml");
  if (!fs::exists(pipeline))
    throw Error(fmt::format("new-cell: the shipped pipeline {} is missing (set CELLMAP_GRAPHS to the graphs folder)",
                            pipeline.string()));
  const fs::path dir = o.out;
  const fs::path abs_urdf = fs::absolute(o.urdf).lexically_normal();
  const fs::path abs_input = fs::absolute(raw ? o.recording : o.mesh).lexically_normal();

  const std::string robot = fmt::format(
      "cellmap: 1\n"
      "description: The cell's robot as it stood during the recording, posed and sampled for registration.\n"
      "params:\n"
      "  urdf: {}\n"
      "outputs:\n"
      "  robot: model.robot\n"
      "  cloud: model.cloud\n"
      "nodes:\n"
      "  - id: model\n"
      "    type: robot.model\n"
      "    params:\n"
      "      urdf: \"${{urdf}}\"\n"
      "      joints: {}   # radians; a joint left out stands at 0 (or its nearer limit)\n"
      "      packages: {}   # ROS package -> folder, for package:// mesh URIs\n"
      "      density: 20000\n",
      yaml_quoted(abs_urdf.string()), joints_yaml(o.joints), packages_yaml(o.packages));
  const std::string graph = fmt::format(
      "cellmap: 1\n"
      "description: >\n"
      "  This cell, mapped by the shipped {} pipeline. Fill in seed.yaml, then:\n"
      "  cellmap run cell.yaml --out out/   (zones.yaml and edits.yaml start empty; add yours)\n"
      "params:\n"
      "  {}: {}\n"
      "  urdf: {}\n"
      "# What a graph that includes this cell can wire from (an evaluation, a bigger cell).\n"
      "outputs:\n"
      "  map: cell.map\n"
      "  transform: cell.transform\n"
      "  occupancy: cell.occupancy\n"
      "  unpadded: cell.unpadded\n"
      "  robot: cell.robot\n"
      "nodes:\n"
      "  - id: cell\n"
      "    include: {}\n"
      "    params:\n"
      "      {}: \"${{{}}}\"\n"
      "      urdf: \"${{urdf}}\"\n"
      "      robot: robot.yaml\n"
      "      seed_file: seed.yaml\n"
      "      zones: zones.yaml\n"
      "      edits: edits.yaml\n",
      raw ? "raw-depth" : "mesh-sampled", raw ? "recording" : "mesh", yaml_quoted(abs_input.string()),
      yaml_quoted(abs_urdf.string()), yaml_quoted(pipeline.string()), raw ? "recording" : "mesh",
      raw ? "recording" : "mesh");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cell.yaml", graph},
      {"robot.yaml", robot},
      {"seed.yaml", seed_yaml(o.seed)},
      {"zones.yaml", "# Safety zones in the robot base frame (see `cellmap describe zones.read`). None yet.\n"
                     "frame: base_link\nzones: []\n"},
      {"edits.yaml", "# Voxel edits in the robot base frame (see `cellmap describe occupancy.read_edits`). None yet.\n"
                     "frame: base_link\nedits: []\n"},
  };
  if (fs::exists(dir) && !fs::is_directory(dir)) throw Error(fmt::format("new-cell: {} is not a folder", dir.string()));
  if (!o.force)
    for (const auto& [name, _] : files)
      if (fs::exists(dir / name))
        throw Error(fmt::format("new-cell: {} exists; pass --force to replace the cell's files",
                                (dir / name).string()));
  fs::create_directories(dir);
  // Every file was checked above, so a refusal leaves the folder as it was.
  for (const auto& [name, text] : files) serve::write_atomically(dir / name, text);
  out << fmt::format("new-cell: wrote {}/{{cell,robot,seed,zones,edits}}.yaml ({} mapping)\n", dir.string(),
                     raw ? "raw-depth" : "mesh-sampled");
  return dir / "cell.yaml";
}

}  // namespace cellmap::runner
