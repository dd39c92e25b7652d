#pragma once
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cellmap/types/metrics.hpp"
#include "plan.hpp"
#include "staging.hpp"

namespace cellmap::engine {

struct NodeResult {
  std::string id;
  std::string type;
  bool ran = false;
  double wall_s = 0;
  double cpu_s = 0;         // process CPU time while the node ran (shared with nodes that overlapped it)
  std::int64_t peak_rss = 0;
  int threads = 1;
  bool overlapped = false;  // another node ran at the same time
  std::vector<std::pair<std::string, MetricValue>> metrics;
  std::vector<std::pair<std::string, std::string>> outputs;  // port, summary
};

struct RunResult {
  bool ok = false;
  bool cancelled = false;
  std::string error;  // one line
  std::vector<NodeResult> nodes;  // in plan order
  double wall_s = 0;
  double cpu_s = 0;
  std::int64_t peak_rss = 0;
};

struct ExecOptions {
  int jobs = 2;
  bool tty = false;  // draw progress bars; otherwise plain progress lines
};

// Set from a signal handler; the running nodes see it through Context::progress/cancelled.
extern std::atomic<bool> g_cancel;

// Runs the plan's nodes as their inputs become ready, independent branches in parallel.
RunResult execute(Plan& plan, const ExecOptions& opt, Staging& staging);

}  // namespace cellmap::engine
