#include "write_pose_node.hpp"

#include <fstream>

#include "pose_writer.hpp"

namespace cellmap::robot {

NodeSpec WritePoseNode::spec() {
  return NodeSpec("robot.write_pose", "Writes the registered robot base pose and the map -> base transform")
      .describe(
          "YAML and JSON with the same content: `frames` (map, base), `pose` (the base in the map: 4x4 `matrix`, "
          "`position`, `orientation` x y z w, `rpy` in URDF's convention; robot.seed reads it back), "
          "`map_to_base` (its inverse, same fields), `urdf_origin` (an <origin> line to paste into a joint from "
          "the map to the base) and `registration` (robot.register's quality: covariance, sigma, fitness, rmse, "
          "score, rival score, margin, doubtful). Both files appear only when the whole run succeeds.")
      .input(kTransform, "map -> base as robot.register outputs it (source_frame = the map)")
      .input(kQuality, "robot.register's `quality`")
;
}

void WritePoseNode::params(ParamBinder& b) {
  b.output_path("path", yaml_, "robot_pose.yaml").describe("YAML file");
  b.output_path("json", json_, "robot_pose.json").describe("JSON file")
      .check([this] { return yaml_ != json_; }, "the JSON and the YAML file are the same path");
}

void WritePoseNode::run(Context& ctx) {
  const auto t = ctx.input(kTransform);
  PoseRecord rec;
  rec.base_in_map = t->transform.inverse();
  rec.map_frame = t->source_frame;
  rec.base_frame = t->target_frame;
  if (const auto q = ctx.input(kQuality)) rec.quality = q->values;
  for (const auto& [path, text] : {std::pair{yaml_, pose_yaml(rec)}, std::pair{json_, pose_json(rec)}}) {
    const std::filesystem::path tmp = ctx.stage_file(path);
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(path.string() + ": cannot write");
  }
  const Eigen::Vector3d p = rec.base_in_map.translation();
  ctx.metric("x", p.x());
  ctx.metric("y", p.y());
  ctx.metric("z", p.z());
}

}  // namespace cellmap::robot
