#pragma once
// Small real nodes that the engine's own tests and the overhead benchmark register in-process, so the engine is
// tested without depending on any plugin.
#include <atomic>
#include <filesystem>
#include <fstream>

#include "cellmap/sdk.hpp"
#include "registry.hpp"

namespace cellmap::testing {

// Makes n points on a line, x = i * step.
class Line final : public Node {
 public:
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static NodeSpec spec();
  explicit Line(const Params& p);
  void run(Context& ctx) override;
  std::int64_t n;
  double step;
};

// Passes its cloud through (same pointer) and reports the sum of x: the "same code" the overhead benchmark
// also calls directly.
class SumX final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};
  static NodeSpec spec();
  explicit SumX(const Params&) {}
  void run(Context& ctx) override;
};
double sum_x(const PointCloud& c);

// Writes the point count to a file through the staging area, optionally failing after it.
class WriteCount final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static NodeSpec spec();
  explicit WriteCount(const Params& p);
  void run(Context& ctx) override;
  std::filesystem::path path;
  bool fail;
};

// Waits until `peers` nodes of this kind are running at once (or times out): proves branches run in parallel.
class Rendezvous final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};
  static NodeSpec spec();
  explicit Rendezvous(const Params& p);
  void run(Context& ctx) override;
  static std::atomic<int> arrived;
  int peers;
  int timeout_ms;
};

// Reads only `a` unless `use_b`: for the "set but never read" rule.
class Conditional final : public Node {
 public:
  static NodeSpec spec();
  explicit Conditional(const Params& p);
  void run(Context& ctx) override;
};

void register_test_nodes(engine::EngineRegistry& r);

}  // namespace cellmap::testing
