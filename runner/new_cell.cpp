#include "new_cell.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <ostream>

#include <unistd.h>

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
  const std::string given = fmt::format("{}", fmt::join(seed, " "));
  if (seed.size() == 4) {
    const double half = seed[3] * M_PI / 360.0;
    return fmt::format(
        "# Where the robot's base stands in the map (z up, metres): registration starts here and searches about\n"
        "# 30 cm and 30 degrees around it. Written by `cellmap new-cell --seed {}` (yaw in degrees).\n"
        "position: [{}, {}, {}]\n"
        "orientation: [0, 0, {}, {}]   # qx qy qz qw\n",
        given, seed[0], seed[1], seed[2], std::sin(half), std::cos(half));
  }
  // Roll, pitch and yaw about the map's fixed x, y and z, in that order, as URDF's rpy.
  const double r = seed[3] * M_PI / 360.0, p = seed[4] * M_PI / 360.0, y = seed[5] * M_PI / 360.0;
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p), cy = std::cos(y),
               sy = std::sin(y);
  return fmt::format(
      "# Where the robot's base stands in the map (z up, metres): registration starts here and searches about\n"
      "# 30 cm and 30 degrees around it. Written by `cellmap new-cell --seed {}` (roll, pitch and yaw in degrees,\n"
      "# about the map's fixed x, y and z).\n"
      "position: [{}, {}, {}]\n"
      "orientation: [{}, {}, {}, {}]   # qx qy qz qw\n",
      given, seed[0], seed[1], seed[2], sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
      cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy);
}

}  // namespace

fs::path shipped_graphs_dir() {
  if (const char* env = std::getenv("CELLMAP_GRAPHS")) return env;
  const fs::path installed = exe_dir() / ".." / "share" / "cellmap" / "graphs";
  if (fs::exists(installed / "cell_raw_depth.yaml")) return installed.lexically_normal();
  return CELLMAP_SOURCE_GRAPHS;
}

namespace {

// The shipped pipeline for what the integrator has: a mesh and a recording of one session make the mesh the
// workspace and reference the robot in the recording's depth frames (the mesh carries the robot with its error
// field, the depth frames only the sensor's few-millimetre bias).
struct Pipeline {
  const char* file;
  const char* what;
};
Pipeline pick_pipeline(bool recording, bool mesh) {
  if (recording && mesh) return {"cell_mesh_frames.yaml", "the spatial mesh, the robot referenced in the depth frames"};
  if (recording) return {"cell_raw_depth.yaml", "the raw depth frames"};
  return {"cell_mesh.yaml", "the spatial mesh"};
}

// A file of graphs/new_cell with each {{name}} replaced by its value; a line whose placeholder has an empty value
// is left out. A placeholder this code does not fill is an error naming the template's line.
std::string fill_template(const fs::path& file, const std::map<std::string, std::string>& values) {
  std::ifstream in(file);
  if (!in)
    throw Error(fmt::format("new-cell: cannot read {} (set CELLMAP_GRAPHS to the shipped graphs folder)", file.string()));
  std::string out, line;
  for (int n = 1; std::getline(in, line); ++n) {
    bool keep = true;
    for (std::size_t at = line.find("{{"); at != std::string::npos; at = line.find("{{", at)) {
      const std::size_t end = line.find("}}", at);
      const auto v = end == std::string::npos ? values.end() : values.find(line.substr(at + 2, end - at - 2));
      if (v == values.end()) throw Error(fmt::format("{}:{}: a placeholder new-cell does not fill", file.string(), n));
      keep = keep && !v->second.empty();
      line.replace(at, end + 2 - at, v->second);
      at += v->second.size();
    }
    if (keep) out += line + '\n';
  }
  return out;
}

std::string quoted_path(const std::string& path) {
  return path.empty() ? "" : yaml_quoted(fs::absolute(path).lexically_normal().string());
}

}  // namespace

fs::path write_new_cell(const NewCellOptions& o, std::ostream& out, const LoadRobot& load_robot) {
  if (o.recording.empty() && o.mesh.empty()) throw Error("new-cell: give --recording DIR, --mesh FILE or both");
  if (!o.seed.empty() && o.seed.size() != 4 && o.seed.size() != 6)
    throw Error(fmt::format("new-cell: --seed takes X Y Z YAW or X Y Z ROLL PITCH YAW, not {} values", o.seed.size()));
  for (double v : o.seed)
    if (!std::isfinite(v)) throw Error("new-cell: --seed values must be finite numbers");
  const Pipeline pipe = pick_pipeline(!o.recording.empty(), !o.mesh.empty());
  const fs::path pipeline = shipped_graphs_dir() / pipe.file;
  if (!fs::exists(pipeline))
    throw Error(fmt::format("new-cell: the shipped pipeline {} is missing (set CELLMAP_GRAPHS to the graphs folder)",
                            pipeline.string()));
  const fs::path dir = o.out;
  const fs::path abs_urdf = fs::absolute(o.urdf).lexically_normal();
  // The zone and edit files name no frame: they are in the robot's base frame, whatever the robot's model makes it.
  const fs::path templates = shipped_graphs_dir() / "new_cell";
  const std::string urdf = yaml_quoted(abs_urdf.string());
  const std::string robot = fill_template(templates / "robot.yaml.in",
                                          {{"urdf", urdf}, {"joints", joints_yaml(o.joints)},
                                           {"packages", packages_yaml(o.packages)},
                                           {"base", o.base.empty() ? "" : yaml_quoted(o.base)}});
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cell.yaml", fill_template(templates / "cell.yaml.in",
                                  {{"what", pipe.what}, {"pipeline", yaml_quoted(pipeline.string())}, {"urdf", urdf},
                                   {"recording", quoted_path(o.recording)}, {"mesh", quoted_path(o.mesh)},
                                   {"recording_param", o.recording.empty() ? "" : "\"${recording}\""},
                                   {"mesh_param", o.mesh.empty() ? "" : "\"${mesh}\""}})},
      {"robot.yaml", robot},
      {"seed.yaml", seed_yaml(o.seed)},
      {"zones.yaml", fill_template(templates / "zones.yaml", {})},
      {"edits.yaml", fill_template(templates / "edits.yaml", {})},
  };
  if (fs::exists(dir) && !fs::is_directory(dir)) throw Error(fmt::format("new-cell: {} is not a folder", dir.string()));
  if (!o.force)
    for (const auto& [name, _] : files)
      if (fs::exists(dir / name))
        throw Error(fmt::format("new-cell: {} exists; pass --force to replace the cell's files",
                                (dir / name).string()));
  // The URDF read now (a missing mesh, a xacro, a joint it does not have), not at the cell's first run, after the
  // seed was filled in. The sub-graph names every path absolutely, so it runs from a folder of its own.
  if (load_robot) {
    struct Trial {  // removed however the load ends
      fs::path dir = fs::temp_directory_path() / fmt::format("cellmap-new-cell-{}", ::getpid());
      ~Trial() {
        std::error_code ec;
        fs::remove_all(dir, ec);
      }
    } trial;
    fs::create_directories(trial.dir);
    serve::write_atomically(trial.dir / "robot.yaml", robot);
    if (!load_robot(trial.dir / "robot.yaml", dir / "robot.yaml"))
      throw Error("new-cell: the robot does not load (above), so no cell was written");
  }
  fs::create_directories(dir);
  // Every file was checked above, so a refusal leaves the folder as it was.
  for (const auto& [name, text] : files) serve::write_atomically(dir / name, text);
  out << fmt::format("new-cell: wrote {}/{{cell,robot,seed,zones,edits}}.yaml (mapped from {}: {})\n", dir.string(),
                     pipe.what, pipe.file);
  return dir / "cell.yaml";
}

}  // namespace cellmap::runner
