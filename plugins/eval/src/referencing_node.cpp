#include "referencing_node.hpp"

#include "cellmap/kit/pose_yaml.hpp"
#include "referencing.hpp"

namespace cellmap::eval {

NodeSpec ReferencingNode::spec() {
  NodeSpec s("eval.referencing", "Error of a referencing transform against the true one, in mm and degrees");
  s.input(kTransform, "the estimate (e.g. robot.register's map -> robot base)")
      .input(kTruth, "the true transform (sim.cell `transform`)")
      .output(kMetrics, "the errors, for a report node");
  return s;
}

void ReferencingNode::params(ParamBinder& b) {
  b.input_path("truth_file", truth_file_).make_optional().describe("pose YAML with a 4x4 `matrix` (sim.cell's gt_pose); instead of the `truth` input");
  b.boolean("invert", invert_, false).describe("the estimate maps the other way (target -> source): invert it first");
  b.choice("truth_preset", y_up_, "none", {{"none", false}, {"y_up_to_z_up", true}})
      .describe("frame change applied to the truth's target frame first: y_up_to_z_up compares a HoloLens "
                "world (y up) truth with a map made z-up by filter.transform's preset of the same name");
}

void ReferencingNode::run(Context& ctx) {
  const auto est = ctx.input(kTransform);
  const auto truth = ctx.input(kTruth);
  if (truth && truth_file_) throw Error("eval.referencing: give the truth either as the `truth` input or as truth_file, not both");
  if (!truth && !truth_file_) throw Error("eval.referencing: no truth: wire `truth` or set truth_file");
  Eigen::Isometry3d T = truth ? truth->transform : kit::read_pose_file(*truth_file_);
  if (y_up_) {
    // (x, y, z) -> (x, -z, y), as filter.transform's y_up_to_z_up.
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    T = P * T;
  }
  const Eigen::Isometry3d E = invert_ ? est->transform.inverse() : est->transform;
  const TransformError e = transform_error(E, T);
  auto report = std::make_shared<MetricReport>();
  auto put = [&](const std::string& n, double v) {
    ctx.metric(n, v);
    report->values.emplace_back(n, MetricValue(v));
  };
  put("translation_mm", e.translation_mm);
  put("rotation_deg", e.rotation_deg);
  put("dx_mm", e.translation_xyz_mm.x());
  put("dy_mm", e.translation_xyz_mm.y());
  put("dz_mm", e.translation_xyz_mm.z());
  ctx.output(kMetrics, report);
}

}  // namespace cellmap::eval
