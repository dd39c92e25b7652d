// Cloud-to-cloud distances, ours against CloudCompare's command line, 500k against 500k points, same files.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "cloud_distance.hpp"

namespace fs = std::filesystem;

namespace {

struct Clouds {
  std::vector<Eigen::Vector3f> a, b;
  fs::path dir;
};

// A room-like scene: floor, two walls and a box, scanned twice with different noise and an offset.
const Clouds& clouds() {
  static Clouds c = [] {
    Clouds c;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0, 1);
    std::normal_distribution<float> g(0, 0.005f);
    auto scan = [&](std::size_t n, const Eigen::Vector3f& off) {
      std::vector<Eigen::Vector3f> p(n);
      for (auto& q : p) {
        const int s = int(u(rng) * 4);
        if (s == 0) q = {4 * u(rng), 4 * u(rng), 0};
        else if (s == 1) q = {0, 4 * u(rng), 2.5f * u(rng)};
        else if (s == 2) q = {4 * u(rng), 0, 2.5f * u(rng)};
        else q = {1 + u(rng), 1 + u(rng), 0.8f};
        q += off + Eigen::Vector3f(g(rng), g(rng), g(rng));
      }
      return p;
    };
    c.a = scan(500000, {0.01f, 0.0f, 0.005f});
    c.b = scan(500000, {0, 0, 0});
    c.dir = fs::temp_directory_path() / "cellmap_bench_eval";
    fs::create_directories(c.dir);
    for (const auto& [name, pts] : {std::pair{"a.ply", &c.a}, std::pair{"b.ply", &c.b}}) {
      std::ofstream out(c.dir / name, std::ios::binary);
      out << "ply\nformat binary_little_endian 1.0\nelement vertex " << pts->size()
          << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
      out.write(reinterpret_cast<const char*>(pts->data()), static_cast<std::streamsize>(pts->size() * 12));
    }
    return c;
  }();
  return c;
}

std::vector<Eigen::Vector3f> read_binary_ply(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line) && line != "end_header")
    if (line.rfind("element vertex ", 0) == 0) n = std::stoul(line.substr(15));
  std::vector<Eigen::Vector3f> p(n);
  in.read(reinterpret_cast<char*>(p.data()), static_cast<std::streamsize>(n * 12));
  return p;
}

}  // namespace

static void BM_Ours_C2C_Compute(benchmark::State& state) {
  const auto& c = clouds();
  for (auto _ : state) {
    auto d = cellmap::eval::nearest_distances(c.a, c.b, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_Ours_C2C_Compute)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Whole job as CloudCompare does it: read both files, distances, statistics, write the distances.
static void BM_Ours_C2C_WithIO(benchmark::State& state) {
  const auto& c = clouds();
  for (auto _ : state) {
    const auto a = read_binary_ply(c.dir / "a.ply");
    const auto b = read_binary_ply(c.dir / "b.ply");
    auto d = cellmap::eval::nearest_distances(a, b, 2);
    auto s = cellmap::eval::summarize(d, 0.0, 50, 0.0);
    std::ofstream out(c.dir / "ours.bin", std::ios::binary);
    out.write(reinterpret_cast<const char*>(d.data()), static_cast<std::streamsize>(d.size() * 4));
    benchmark::DoNotOptimize(s.mean);
  }
}
BENCHMARK(BM_Ours_C2C_WithIO)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_CloudCompare_C2C(benchmark::State& state) {
  if (!fs::exists("/usr/bin/CloudCompare")) {
    state.SkipWithError("/usr/bin/CloudCompare is not installed");
    return;
  }
  const auto& c = clouds();
  const std::string cmd = "cd '" + c.dir.string() +
                          "' && QT_QPA_PLATFORM=offscreen /usr/bin/CloudCompare -SILENT -AUTO_SAVE OFF -O a.ply -O b.ply "
                          "-C2C_DIST -SAVE_CLOUDS > cc.log 2>&1";
  for (auto _ : state) {
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("CloudCompare failed");
  }
}
BENCHMARK(BM_CloudCompare_C2C)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
