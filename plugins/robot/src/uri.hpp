#pragma once
#include <filesystem>
#include <map>
#include <string>

namespace cellmap::robot {

struct PackageLookup {
  // Package name -> folder; a relative folder is relative to the working directory (in a graph, the engine
  // resolves it against the graph file's folder first).
  std::map<std::string, std::string> packages;
  bool use_ros_package_path = true;
};

// Resolves a URDF mesh reference: package://NAME/rest (the `packages` map first, then ROS_PACKAGE_PATH),
// file:///abs/path, or a plain path (relative to the URDF's folder). Throws Error naming the URI when a
// package cannot be found. The file itself is not checked here.
std::filesystem::path resolve_uri(const std::string& uri, const std::filesystem::path& urdf_dir,
                                  const PackageLookup& lookup);

}  // namespace cellmap::robot
