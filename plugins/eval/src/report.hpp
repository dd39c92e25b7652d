#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace cellmap::eval {

// One pipeline run, as its run-report.json tells it.
struct RunSummary {
  std::string label;
  std::filesystem::path path;
  nlohmann::json report;
};

struct ReportNames {
  std::string distance = "eval/distance";
  std::string referencing = "eval/referencing";
  std::string registration = "pipeline/workspace/register";
  std::string voxels = "eval/voxels";
  std::string voxels_padded = "eval/voxels_padded";
  std::string group;  // runs whose label starts with it are also summarised as mean and sd (Table V's 12 maps)
};

RunSummary read_run(const std::string& label, const std::filesystem::path& path);

// Markdown that puts each run's figures beside the paper's Tables III, IV and V, with pictures it links to
// (histogram_<label>.svg, timings_<label>.svg, written by write_svgs).
std::string report_markdown(const std::vector<RunSummary>& runs, const ReportNames& names);
// Returns file name -> SVG text.
std::map<std::string, std::string> report_svgs(const std::vector<RunSummary>& runs, const ReportNames& names);

}  // namespace cellmap::eval
