#pragma once
#include <nlohmann/json.hpp>

#include <iosfwd>

#include "executor.hpp"
#include "plan.hpp"

namespace cellmap::engine {

nlohmann::json metric_json(const MetricValue& v);
// The run report: timings, every metric, and provenance (graph hash, plugin versions, input sizes).
nlohmann::json make_report(const Plan& plan, const RunResult& rr, const EngineRegistry& reg,
                           const std::vector<std::filesystem::path>& outputs, int jobs);
// The table printed at the end of a run: one row per node.
void print_table(const RunResult& rr, std::ostream& out);
// `cellmap run --profile`: the nodes that ran by wall time, their share of the run and CPU/wall, and below a node
// its phases (the "phase.<name>_s" metrics of cellmap/phases.hpp).
void print_profile(const RunResult& rr, std::ostream& out);

}  // namespace cellmap::engine
