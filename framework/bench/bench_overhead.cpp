// What the engine costs: a chain of 10 pass-through nodes over a 10-million-point cloud, run as a graph,
// against calling the same code directly. Prints both medians and the overhead in percent.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <spdlog/spdlog.h>

#include "executor.hpp"
#include "graph.hpp"
#include "plan.hpp"
#include "test_nodes.hpp"

namespace fs = std::filesystem;
using namespace cellmap;

namespace {

constexpr std::int64_t kPoints = 10'000'000;
constexpr int kChain = 10;

// The cloud is made once, outside the timed region, so both sides time only the ten passes and the engine.
std::int64_t g_points = kPoints;  // BM_EngineOnly runs the same chain over one point

std::shared_ptr<const PointCloud> make_cloud(std::int64_t n) {
  auto c = std::make_shared<PointCloud>();
  c->points.resize(n);
  for (std::int64_t i = 0; i < n; ++i) c->points[i] = Eigen::Vector3f(float(i * 1e-6), 0, 0);
  return c;
}

std::shared_ptr<const PointCloud> shared_cloud() {
  static const auto big = make_cloud(kPoints);
  static const auto tiny = make_cloud(1);
  return g_points == 1 ? tiny : big;
}

class SharedCloud final : public Node {
 public:
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static NodeSpec spec() { return NodeSpec("bench.shared_cloud", "a prebuilt cloud").output(kCloud, "it"); }
  explicit SharedCloud(const Params&) {}
  void run(Context& ctx) override { ctx.output(kCloud, shared_cloud()); }
};

fs::path write_graph() {
  const fs::path p = fs::temp_directory_path() / "cellmap-bench-overhead.yaml";
  std::ofstream f(p);
  f << "nodes:\n  - id: n0\n    type: bench.shared_cloud\n";
  for (int i = 1; i <= kChain; ++i)
    f << "  - id: n" << i << "\n    type: test.sum_x\n    inputs: {cloud: n" << i - 1 << ".cloud}\n";
  return p;
}

void BM_Direct(benchmark::State& state) {
  const auto c = shared_cloud();
  for (auto _ : state) {
    double s = 0;
    for (int i = 0; i < kChain; ++i) s += testing::sum_x(*c);
    benchmark::DoNotOptimize(s);
  }
}

void BM_Graph(benchmark::State& state) {
  g_points = state.range(0);
  const fs::path graph = write_graph();
  engine::EngineRegistry reg;
  testing::register_test_nodes(reg);
  reg.add<SharedCloud>();
  shared_cloud();
  for (auto _ : state) {
    engine::Diagnostics d;
    auto plan = engine::make_plan(engine::load_graph(graph, {}, d), reg, {fs::temp_directory_path(), true}, d);
    if (!d.empty()) state.SkipWithError(d.lines().front().c_str());
    engine::Staging st(fs::temp_directory_path());
    auto rr = engine::execute(*plan, {1, false}, st);
    if (!rr.ok) state.SkipWithError(rr.error.c_str());
  }
}

// The same calls on a thread of their own, as the engine's worker runs them.
void BM_DirectThread(benchmark::State& state) {
  const auto c = shared_cloud();
  for (auto _ : state) {
    double s = 0;
    std::thread t([&] { for (int i = 0; i < kChain; ++i) s += testing::sum_x(*c); });
    t.join();
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_DirectThread)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_Direct)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
BENCHMARK(BM_Graph)->Arg(kPoints)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);
// The engine's own cost, whatever the cloud's size: values are shared, never copied.
BENCHMARK(BM_Graph)->Name("BM_EngineOnly")->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true);

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.aggregate_name == "median") median[r.run_name.function_name] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  spdlog::set_level(spdlog::level::warn);
  MedianReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  for (const auto& [k, v] : rep.median) std::printf("median %s: %.3f ms\n", k.c_str(), v);
  if (rep.median.count("BM_Direct") && rep.median.count("BM_DirectThread") && rep.median.count("BM_Graph") &&
      rep.median.count("BM_EngineOnly")) {
    const double d = rep.median["BM_Direct"], t = rep.median["BM_DirectThread"], g = rep.median["BM_Graph"],
                 e = rep.median["BM_EngineOnly"];
    std::printf("\n%d pass-through nodes over %lld points (medians): direct %.1f ms, direct on a thread %.1f ms, "
                "graph %.1f ms: %+.2f%% against direct, %+.2f%% against the thread;\n"
                "the engine's own cost (the same graph over one point) %.3f ms = %.2f%% of the direct time\n",
                kChain, static_cast<long long>(kPoints), d, t, g, 100.0 * (g - d) / d, 100.0 * (g - t) / t, e,
                100.0 * e / d);
  }
}
