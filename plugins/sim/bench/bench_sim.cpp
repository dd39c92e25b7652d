#include <benchmark/benchmark.h>

#include "cell_description.hpp"
#include "simulate.hpp"

namespace {
const char* kCell = R"(name: bench
floor: {size: [5, 5], center: [0.5, 0]}
walls: {height: 2.5, sides: [x_max, y_max]}
tables:
  - {name: table, position: [0.9, 0, 0], size: [1.2, 0.8, 0.75]}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.6, 0.2, 0], on: table, yaw: 20}
  - {name: can, type: cylinder, radius: 0.06, height: 0.25, position: [1.2, -0.2, 0], on: table}
  - {name: bar, type: bar, from: [0.5, -0.3, 0.02], to: [1.3, 0.3, 0.3], width: 0.03, on: table}
robot: {position: [0, 0, 0]}
)";
}

// The whole session at the default 90 frames on 2 threads: the demo's generation step.
static void BM_SimulateCell90Frames(benchmark::State& state) {
  const auto cell = cellmap::sim::parse_cell(kCell, "bench.yaml");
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
