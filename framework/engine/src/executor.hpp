#pragma once
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cellmap/engine/engine.hpp"
#include "cellmap/engine/node_cache.hpp"
#include "cellmap/types/metrics.hpp"
#include "plan.hpp"
#include "staging.hpp"

namespace cellmap::engine {

struct NodeResult {
  std::string id;
  std::string type;
  bool ran = false;
  bool cached = false;      // its values came from the NodeCache; it did not run
  bool live = false;        // its values were given (a live run's snapshot, RunHooks::given); it did not run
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
  // Values of the nodes that ran, for the caller to put in the cache once the run's files are committed.
  std::vector<std::pair<std::size_t, NodeCache::Entry>> fresh;
};

struct ExecOptions {
  int jobs = 2;
  bool tty = false;  // draw progress bars; otherwise plain progress lines
  const NodeCache* cache = nullptr;            // with keys: a hit publishes the remembered values
  const std::vector<std::string>* keys = nullptr;
  const std::map<std::size_t, const GivenNode*>* given = nullptr;  // by plan index: published, never run
  const std::atomic<bool>* abandon = nullptr;  // RunHooks::abandon
  // Called on the node's thread with everything it published, before any of it is released.
  std::function<void(std::size_t node, const std::map<std::string, DataPtr>& outputs, const NodeResult& result)>
      on_outputs;
};

// Set from a signal handler; the running nodes see it through Context::progress/cancelled.
extern std::atomic<bool> g_cancel;

// Runs the plan's nodes as their inputs become ready, independent branches in parallel.
RunResult execute(Plan& plan, const ExecOptions& opt, Staging& staging);

}  // namespace cellmap::engine
