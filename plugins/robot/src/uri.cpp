#include "uri.hpp"

#include <cstdlib>
#include <optional>
#include <sstream>

#include "cellmap/error.hpp"

namespace cellmap::robot {
namespace fs = std::filesystem;

namespace {
bool starts_with(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

std::optional<fs::path> from_ros_package_path(const std::string& name) {
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return std::nullopt;
  std::stringstream ss(env);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    // Either the entry is a workspace holding the package, or the package folder itself.
    if (fs::is_directory(fs::path(dir) / name)) return fs::path(dir) / name;
    if (fs::path(dir).filename() == name && fs::is_directory(dir)) return fs::path(dir);
  }
  return std::nullopt;
}
}  // namespace

fs::path resolve_uri(const std::string& uri, const fs::path& urdf_dir, const PackageLookup& lookup) {
  if (starts_with(uri, "package://")) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inner = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    if (name.empty()) throw Error("mesh URI '" + uri + "' has no package name");
    if (auto it = lookup.packages.find(name); it != lookup.packages.end()) {
      // A relative folder is taken as given (relative to the working directory): the engine has already
      // resolved a graph's string-map values against the graph file's folder.
      return (fs::path(it->second) / inner).lexically_normal();
    }
    if (lookup.use_ros_package_path)
      if (auto root = from_ros_package_path(name)) return (*root / inner).lexically_normal();
    throw Error("mesh URI '" + uri + "': package '" + name +
                "' is not in the `packages` parameter" +
                (lookup.use_ros_package_path ? " nor on ROS_PACKAGE_PATH" : ""));
  }
  if (starts_with(uri, "file://")) {
    fs::path p(uri.substr(7));
    return (p.is_relative() ? urdf_dir / p : p).lexically_normal();
  }
  if (uri.find("://") != std::string::npos)
    throw Error("mesh URI '" + uri + "': only package://, file:// and plain paths are supported");
  fs::path p(uri);
  return (p.is_relative() ? urdf_dir / p : p).lexically_normal();
}

}  // namespace cellmap::robot
