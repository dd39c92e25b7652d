#include "report_node.hpp"

#include <fstream>

namespace cellmap::eval {

NodeSpec ReportNode::spec() {
  using P = ParamSpec;
  return NodeSpec("eval.report", "Markdown report of finished runs beside the paper's tables, with SVG pictures")
      .param(P::string_map("runs").describe("label -> run-report.json of a finished run (relative to the graph)"))
      .param(P::output_path("path", "report.md").describe("the Markdown file; its pictures are written beside it"))
      .param(P::string("distance_node", "eval/distance").describe("node id of the eval.cloud_distance in those runs"))
      .param(P::string("referencing_node", "eval/referencing").describe("node id of the eval.referencing"))
      .param(P::string("voxels_node", "eval/voxels").describe("node id of the eval.voxels on the unpadded map"))
      .param(P::string("voxels_padded_node", "eval/voxels_padded").describe("node id of the eval.voxels on the padded map"))
      .param(P::string("group", "").describe("label prefix of runs also summarised as mean and sd in Table V (e.g. 'seed'); empty: none"))
      .describe("Per run: cloud-to-ground-truth distances next to Tables III/IV, the referencing error, false "
                "positive/negative voxels next to Table V, a distance histogram and per-stage timings (SVG).");
}

ReportNode::ReportNode(const Params& p)
    : runs_(p.get<std::map<std::string, std::string>>("runs")), out_(p.get<std::filesystem::path>("path")) {
  if (runs_.empty()) throw ParamError("runs", "runs: name at least one run report");
  names_.distance = p.get<std::string>("distance_node");
  names_.referencing = p.get<std::string>("referencing_node");
  names_.voxels = p.get<std::string>("voxels_node");
  names_.voxels_padded = p.get<std::string>("voxels_padded_node");
  names_.group = p.get<std::string>("group");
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
