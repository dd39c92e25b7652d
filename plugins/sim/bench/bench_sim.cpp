#include <benchmark/benchmark.h>

#include "cell_description.hpp"
#include "simulate.hpp"

// The whole session at the default 90 frames on 2 threads: the demo's generation step.
static void BM_SimulateCell90Frames(benchmark::State& state) {
  const auto cell = cellmap::sim::load_cell(CELLMAP_DEMO_CELL);  // graphs/cells/demo_cell.yaml
  cellmap::sim::SimParams p;
  p.calibration = "tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow";
  for (auto _ : state) {
    auto r = cellmap::sim::simulate(cell, nullptr, p, 2);
    benchmark::DoNotOptimize(r.valid);
    state.counters["render_s"] = r.render_seconds;
  }
}
BENCHMARK(BM_SimulateCell90Frames)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
