#include "report_node.hpp"

#include <fstream>

namespace cellmap::eval {

NodeSpec ReportNode::spec() {
  return NodeSpec("eval.report", "Markdown report of finished runs beside the paper's tables, with SVG pictures")
      .describe("Per run: cloud-to-ground-truth distances next to Tables III/IV, the referencing error, false "
                "positive/negative voxels next to Table V, a distance histogram and per-stage timings (SVG).");
}

void ReportNode::params(ParamBinder& b) {
  b.string_map("runs", runs_).describe("label -> run-report.json of a finished run (relative to the graph)")
      .check([this] { return !runs_.empty(); }, "runs: name at least one run report");
  b.output_path("path", out_, "report.md").describe("the Markdown file; its pictures are written beside it");
  b.string("distance_node", names_.distance, "eval/distance").describe("node id of the eval.cloud_distance in those runs");
  b.string("referencing_node", names_.referencing, "eval/referencing").describe("node id of the eval.referencing");
  b.string("register_node", names_.registration, "pipeline/workspace/register").describe("node id of the robot.register (its reported sigmas)");
  b.string("voxels_node", names_.voxels, "eval/voxels").describe("node id of the eval.voxels on the unpadded map");
  b.string("voxels_padded_node", names_.voxels_padded, "eval/voxels_padded").describe("node id of the eval.voxels on the padded map");
  b.string("group", names_.group, "").describe("label prefix of runs also summarised as mean and sd in Table V (e.g. 'seed'); empty: none");
}

void ReportNode::run(Context& ctx) {
  std::vector<RunSummary> runs;
  for (const auto& [label, path] : runs_) runs.push_back(read_run(label, path));
  auto write = [&](const std::filesystem::path& p, const std::string& text) {
    std::ofstream f(ctx.stage_file(p));
    f << text;
    if (!f) throw Error(p.string() + ": write failed");
  };
  write(out_, report_markdown(runs, names_));
  const auto svgs = report_svgs(runs, names_);
  for (const auto& [name, text] : svgs) write(out_.parent_path() / name, text);
  ctx.metric("runs", static_cast<std::int64_t>(runs.size()));
  ctx.metric("pictures", static_cast<std::int64_t>(svgs.size()));
}

}  // namespace cellmap::eval
