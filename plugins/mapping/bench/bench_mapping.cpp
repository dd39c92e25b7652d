// Sampler against pcl_mesh_sampling (whole process, as a user runs it) and Open3D's SamplePointsUniformly
// (in process, same mesh), and fuser throughput on 320x288 long-throw frames with the real ray table.
// Run from the repository root: build-mapping/bin/bench_mapping
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "depth_fusion.hpp"
#include "image_io.hpp"
#include "mesh_sampling.hpp"
#include "ray_tables.hpp"
#include "stream_recorder.hpp"
#include "cellmap/kit/tar.hpp"

#ifdef MAPPING_HAVE_OPEN3D
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#endif

namespace fs = std::filesystem;
using namespace cellmap;
using namespace cellmap::mapping;

namespace {

constexpr std::size_t kSamples = 1000000;

fs::path scratch() {
  static const fs::path p = [] {
    auto d = fs::temp_directory_path() / "bench_mapping";
    fs::create_directories(d);
    return d;
  }();
  return p;
}

// A rolling 10 m x 10 m "room floor" of 708 x 708 vertices: 1,000,000 triangles of uneven area, the last 302 of
// them degenerate (all three corners on vertex 0).
const TriangleMesh& mesh() {
  static const TriangleMesh m = [] {
    TriangleMesh t;
    const int n = 708;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float x = 10.0f * i / (n - 1) + 0.004f * std::sin(7.0f * j), y = 10.0f * j / (n - 1);
        t.vertices.emplace_back(x, y, 0.3f * std::sin(0.7f * x) * std::cos(1.3f * y));
      }
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        const auto a = static_cast<std::uint32_t>(j * n + i);
        t.triangles.push_back({a, a + 1, a + n + 1});
        t.triangles.push_back({a, a + n + 1, a + n});
      }
    t.triangles.resize(1000000);
    return t;
  }();
  return m;
}

fs::path mesh_ply() {
  static const fs::path p = [] {
    const fs::path f = scratch() / "mesh_1M.ply";
    const auto& m = mesh();
    std::ofstream out(f, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << m.vertices.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : m.vertices) out.write(reinterpret_cast<const char*>(v.data()), 12);
    for (const auto& t : m.triangles) {
      const unsigned char three = 3;
      const std::int32_t idx[3] = {static_cast<std::int32_t>(t[0]), static_cast<std::int32_t>(t[1]),
                                   static_cast<std::int32_t>(t[2])};
      out.write(reinterpret_cast<const char*>(&three), 1);
      out.write(reinterpret_cast<const char*>(idx), 12);
    }
    return f;
  }();
  return p;
}

void BM_Sampler(benchmark::State& st) {
  const auto& m = mesh();
  SampleOptions o;
  o.count = kSamples;
  o.seed = 1;
  for (auto _ : st) {
    PointCloud c = sample_mesh(m, o, static_cast<int>(st.range(0)), "bench");
    benchmark::DoNotOptimize(c.points.data());
  }
  st.SetItemsProcessed(st.iterations() * kSamples);
}
BENCHMARK(BM_Sampler)->Name("sampler/ours/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef MAPPING_HAVE_OPEN3D
void BM_Open3D(benchmark::State& st) {
  const auto& m = mesh();
  open3d::geometry::TriangleMesh o3;
  for (const auto& v : m.vertices) o3.vertices_.emplace_back(v.cast<double>());
  for (const auto& t : m.triangles) o3.triangles_.emplace_back(t[0], t[1], t[2]);
  for (auto _ : st) {
    auto c = o3.SamplePointsUniformly(kSamples);
    benchmark::DoNotOptimize(c->points_.data());
  }
  st.SetItemsProcessed(st.iterations() * kSamples);
}
BENCHMARK(BM_Open3D)->Name("sampler/open3d_SamplePointsUniformly")->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

// The whole process, as a user runs it; -leaf_size so small that PCL's VoxelGrid declines to filter.
void BM_PclMeshSampling(benchmark::State& st) {
  const std::string cmd = fmt::format(
      "pcl_mesh_sampling '{}' '{}' -n_samples {} -leaf_size 0.00001 -no_vis_result >/dev/null 2>&1",
      mesh_ply().string(), (scratch() / "pcl_out.pcd").string(), kSamples);
  for (auto _ : st)
    if (std::system(cmd.c_str()) != 0) st.SkipWithError("pcl_mesh_sampling failed");
  st.SetItemsProcessed(st.iterations() * kSamples);
}
BENCHMARK(BM_PclMeshSampling)->Name("sampler/pcl_mesh_sampling_process")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// 320x288 frames with the real long-throw ray table, 85% of pixels inside the 1-3.3 m cut-off.
constexpr int W = 320, H = 288, kFrames = 64;

std::vector<std::vector<std::uint16_t>> depth_frames() {
  std::vector<std::vector<std::uint16_t>> f(kFrames, std::vector<std::uint16_t>(W * H));
  for (int k = 0; k < kFrames; ++k)
    for (int i = 0; i < W * H; ++i) f[k][i] = static_cast<std::uint16_t>(i % 13 == 0 ? 0 : 900 + (i * 31 + k * 97) % 2600);
  return f;
}

DepthSequence memory_sequence() {
  static const auto frames = depth_frames();
  const auto cal = read_hl2ss_calibration("tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow", W, H);
  DepthSequence s;
  s.width = W;
  s.height = H;
  s.rays = cal.rays;
  s.depth_scale = cal.depth_scale;
  for (int k = 0; k < kFrames; ++k) {
    DepthSequence::Frame fr;
    fr.camera_to_world.translation() = Eigen::Vector3d(0.01 * k, 0, 0);
    fr.source = fmt::format("frame {}", k);
    s.frames.push_back(fr);
  }
  s.load = [](std::size_t i, DepthImage& out) { out.depth = frames[i]; out.brightness.clear(); };
  return s;
}

void report_fusion(benchmark::State& st, std::size_t points) {
  st.counters["points_per_s"] = benchmark::Counter(static_cast<double>(points) * st.iterations(), benchmark::Counter::kIsRate);
  st.counters["pixels_per_s"] = benchmark::Counter(static_cast<double>(W) * H * kFrames * st.iterations(), benchmark::Counter::kIsRate);
}

void BM_FuseMemory(benchmark::State& st) {
  const DepthSequence s = memory_sequence();
  std::size_t points = 0;
  for (auto _ : st) points = fuse_depth(s, FusionOptions{}, static_cast<int>(st.range(0))).cloud->size();
  report_fusion(st, points);
}
BENCHMARK(BM_FuseMemory)->Name("fuser/frames_in_memory/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Through the StreamRecorder reader: tar index, PGM decode and all.
void BM_FuseStreamRecorderTar(benchmark::State& st) {
  const fs::path dir = scratch() / "recording";
  fs::create_directories(dir);
  const auto seq = memory_sequence();
  const kit::StreamRecorderLayout files{dir};
  kit::write_stream_recorder_lut(files.lut(), seq.rays);
  std::ofstream(files.extrinsics()) << kit::stream_recorder_matrix(Eigen::Matrix4d::Identity()) << "\n";
  std::ofstream poses(files.rig2world());
  std::vector<std::pair<std::string, std::vector<unsigned char>>> members;
  const auto frames = depth_frames();
  for (int k = 0; k < kFrames; ++k) {
    poses << 1000 + k << ",1,0,0," << 0.01 * k << ",0,1,0,0,0,0,1,0,0,0,0,1\n";
    members.push_back({kit::StreamRecorderLayout::depth_name(1000 + k), encode_pgm16(W, H, frames[k])});
  }
  poses.close();
  kit::write_tar(files.tar(), members);
  StreamRecorderOptions o;
  o.folder = dir;
  std::size_t points = 0;
  for (auto _ : st) points = fuse_depth(*read_stream_recorder(o), FusionOptions{}, static_cast<int>(st.range(0))).cloud->size();
  report_fusion(st, points);
}
BENCHMARK(BM_FuseStreamRecorderTar)->Name("fuser/stream_recorder_tar/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Keeps the medians so the run can end with the ratios.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ms;
  std::map<std::string, double> pts;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      const std::string name = r.run_name.str();
      ms[name] = r.GetAdjustedRealTime();
      auto it = r.counters.find("points_per_s");
      if (it != r.counters.end()) pts[name] = it->second.value;
    }
  }
};

// Uniformity, once and untimed: our points per triangle against area (chi-square over groups of 100 triangles;
// z near 0 is what independent draws give), and our cloud against Open3D's over a 50 x 50 grid on the floor
// (two-sample chi-square). Open3D gives triangle i round(N F(i)) - round(N F(i-1)) points (F the cumulative
// area), a fixed share rather than independent draws, so its counts vary less than independent samples and the
// two-sample z comes out well below 0: the same density, with less spread in Open3D's.
void report_uniformity() {
  const auto& m = mesh();
  SampleOptions o;
  o.count = kSamples;
  o.seed = 5;
  std::vector<std::uint32_t> tri_of;
  const PointCloud ours = sample_mesh(m, o, 2, "bench", &tri_of);
  const auto area = triangle_areas(m, 2, "bench");
  const std::size_t groups = area.size() / 100;
  std::vector<double> seen(groups, 0), expected(groups, 0);
  double total = 0;
  for (double a : area) total += a;
  for (std::size_t t = 0; t < area.size(); ++t) expected[t / 100] += kSamples * area[t] / total;
  for (auto t : tri_of) seen[t / 100] += 1;
  double chi2 = 0, dof = -1;
  for (std::size_t g = 0; g < groups; ++g)
    if (expected[g] > 0) chi2 += (seen[g] - expected[g]) * (seen[g] - expected[g]) / expected[g], dof += 1;
  std::printf("uniformity: ours, points per 100 triangles vs area: chi2 %.0f on %.0f dof (z = %+.2f)\n", chi2, dof,
              (chi2 - dof) / std::sqrt(2 * dof));
#ifdef MAPPING_HAVE_OPEN3D
  open3d::geometry::TriangleMesh o3;
  for (const auto& v : m.vertices) o3.vertices_.emplace_back(v.cast<double>());
  for (const auto& t : m.triangles) o3.triangles_.emplace_back(t[0], t[1], t[2]);
  const auto theirs = o3.SamplePointsUniformly(kSamples);
  constexpr int kCells = 50;
  std::vector<double> a(kCells * kCells, 0), b(kCells * kCells, 0);
  auto cell = [](double x, double y) {
    const int i = std::clamp(static_cast<int>(x / 10.0 * kCells), 0, kCells - 1);
    const int j = std::clamp(static_cast<int>(y / 10.0 * kCells), 0, kCells - 1);
    return j * kCells + i;
  };
  for (const auto& p : ours.points) a[cell(p.x(), p.y())] += 1;
  for (const auto& p : theirs->points_) b[cell(p.x(), p.y())] += 1;
  double two = 0;
  int used = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] + b[k] > 0) two += (a[k] - b[k]) * (a[k] - b[k]) / (a[k] + b[k]), ++used;
  std::printf("uniformity: ours vs Open3D over a %dx%d grid: two-sample chi2 %.0f on %d dof (z = %+.2f)\n", kCells,
              kCells, two, used - 1, (two - (used - 1)) / std::sqrt(2.0 * (used - 1)));
#endif
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  MedianReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  auto get = [&](const std::string& n) { auto it = rep.ms.find(n); return it == rep.ms.end() ? NAN : it->second; };
  const double ours1 = get("sampler/ours/threads/1/real_time"), ours2 = get("sampler/ours/threads/2/real_time");
  const double o3d = get("sampler/open3d_SamplePointsUniformly/real_time");
  const double pcl = get("sampler/pcl_mesh_sampling_process/iterations:1/real_time");
  std::printf("\nmedians (ms): ours 1 thread %.1f, ours 2 threads %.1f, Open3D %.1f, pcl_mesh_sampling process %.1f\n",
              ours1, ours2, o3d, pcl);
  std::printf("ratios: Open3D / ours(2) = %.1fx, pcl_mesh_sampling / ours(2) = %.1fx, faster peer / ours(2) = %.1fx\n",
              o3d / ours2, pcl / ours2, std::fmin(o3d, pcl) / ours2);
  for (const auto& [n, v] : rep.pts) std::printf("%s: %.1f M points/s\n", n.c_str(), v / 1e6);
  if (!std::isnan(ours2)) report_uniformity();
  benchmark::Shutdown();
  return 0;
}
