#include "cellmap/kit/base_frame.hpp"

namespace cellmap::kit {

std::string file_frame(const YamlReader& r, const YAML::Node& root, const std::optional<std::string>& robot_base,
                       const std::string& what) {
  const YAML::Node f = root["frame"];
  if (!f) {
    if (robot_base) return *robot_base;
    r.fail(root, what + " names no frame: add `frame: LINK`, or wire the robot (robot.model), whose base frame a "
                        "file without one is in");
  }
  const std::string frame = r.str(f, "frame");
  if (robot_base && frame != *robot_base)
    r.fail(f, "frame '" + frame + "' is not the robot's base frame '" + *robot_base + "'");
  return frame;
}

std::string pose_file_base_frame(const std::filesystem::path& path) {
  const YamlReader r{path.string()};
  const YAML::Node root = r.load();
  if (!root.IsMap()) r.fail(root, "not a pose file robot.write_pose wrote (no `frames:`)");
  const YAML::Node frames = r.required(root, "frames", "pose file");
  if (!frames.IsMap()) r.fail(frames, "frames must be a mapping with `map` and `base`");
  return r.str(r.required(frames, "base", "frames"), "frames.base");
}

}  // namespace cellmap::kit
