#pragma once
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "cellmap/context.hpp"

namespace cellmap {

// Where a slow node's time goes: the node marks where each phase begins, and report() hands every phase's wall
// time to the run report as a metric "phase.<name>_s", which `cellmap run --profile` shows under the node. An
// algorithm function takes a Phases* (null: not timed) so that it needs no Context.
class Phases {
 public:
  // Ends the running phase, if any, and starts `name`; a name given again adds to its earlier time.
  void begin(const char* name) {
    stop();
    running_ = name;
    t0_ = std::chrono::steady_clock::now();
  }
  void stop() {
    if (running_.empty()) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    bool found = false;
    for (auto& [n, t] : times_)
      if (n == running_) { t += s; found = true; }
    if (!found) times_.emplace_back(running_, s);
    running_.clear();
  }
  void report(Context& ctx) {
    stop();
    for (const auto& [n, t] : times_) ctx.metric("phase." + n + "_s", t);
  }
  const std::vector<std::pair<std::string, double>>& times() const { return times_; }

 private:
  std::string running_;
  std::chrono::steady_clock::time_point t0_;
  std::vector<std::pair<std::string, double>> times_;
};

// Begins a phase when the node is timed.
inline void begin_phase(Phases* p, const char* name) {
  if (p) p->begin(name);
}

}  // namespace cellmap
