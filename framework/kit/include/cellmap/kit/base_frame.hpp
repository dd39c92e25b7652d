#pragma once
// The robot's base frame as the files a user writes name it: a zone or voxel-edit file's `frame:` (checked
// against the robot's base) and a registered pose file's `frames: {base: ...}` (for a map read back from a .bt,
// which carries no frame). Errors are "file:line:col: what" (the SDK's YamlReader).
#include <filesystem>
#include <optional>
#include <string>

#include "cellmap/yaml_reader.hpp"

namespace cellmap::kit {

// The frame of a file whose top-level map is `root`: its `frame:`, which must be `robot_base` when that is
// known; a file that names no frame means the robot's base, so one without a frame needs `robot_base`.
// `what` names the file's kind in messages ("zone file", "edit file").
std::string file_frame(const YamlReader& r, const YAML::Node& root, const std::optional<std::string>& robot_base,
                       const std::string& what);

// frames.base of a pose file robot.write_pose wrote (robot_pose.yaml or .json).
std::string pose_file_base_frame(const std::filesystem::path& path);

}  // namespace cellmap::kit
