// Our PCD reader against pcl::io::loadPCDFile on the largest shared cloud, in each binary encoding.
#include <benchmark/benchmark.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "cloud_stats.hpp"
#include "formats.hpp"

namespace fs = std::filesystem;

namespace {

fs::path largest_cloud() {
  fs::path dir = fs::path("tests") / "data" / "clouds" / "pcl-test";
  if (const char* s = std::getenv("CELLMAP_SOURCE_DIR")) dir = fs::path(s) / dir;
  fs::path best;
  std::uintmax_t size = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".pcd" && e.file_size() > size) { size = e.file_size(); best = e.path(); }
  return best;
}

// The same points in each encoding, written by PCL so neither side reads its own files.
const fs::path& file(const std::string& enc) {
  static std::map<std::string, fs::path> files;
  auto it = files.find(enc);
  if (it != files.end()) return it->second;
  pcl::PointCloud<pcl::PointXYZRGBA> c;
  pcl::io::loadPCDFile(largest_cloud().string(), c);
  const fs::path p = fs::temp_directory_path() / ("cellmap_bench_io_" + enc + ".pcd");
  pcl::PCDWriter w;
  if (enc == "binary") w.writeBinary(p.string(), c);
  else w.writeBinaryCompressed(p.string(), c);
  return files[enc] = p;
}

void ours(benchmark::State& st, const std::string& enc) {
  const fs::path p = file(enc);
  std::size_t n = 0;
  for (auto _ : st) {
    auto r = cellmap::io::read_pcd(p);
    n = r.cloud->size();
    benchmark::DoNotOptimize(r.cloud->points.data());
  }
  st.counters["points"] = static_cast<double>(n);
}

void pcl_peer(benchmark::State& st, const std::string& enc) {
  const fs::path p = file(enc);
  std::size_t n = 0;
  for (auto _ : st) {
    pcl::PointCloud<pcl::PointXYZRGBA> c;
    pcl::io::loadPCDFile(p.string(), c);
    n = c.size();
    benchmark::DoNotOptimize(c.points.data());
  }
  st.counters["points"] = static_cast<double>(n);
}

void stats(benchmark::State& st) {
  cellmap::PointCloud c;
  c.points.resize(10'000'000);
  for (std::size_t i = 0; i < c.points.size(); ++i) c.points[i] = Eigen::Vector3f(i * 1e-6f, 1.f, -2.f);
  for (auto _ : st) benchmark::DoNotOptimize(cellmap::io::compute_stats(c, static_cast<int>(st.range(0))));
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(c.size()));
}

}  // namespace

BENCHMARK_CAPTURE(ours, binary, std::string("binary"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pcl_peer, binary, std::string("binary"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(ours, binary_compressed, std::string("binary_compressed"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pcl_peer, binary_compressed, std::string("binary_compressed"))->Unit(benchmark::kMillisecond);
BENCHMARK(stats)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
