// kit::KdTree against Debian's nanoflann (libnanoflann-dev 1.4.2) on the same clouds in the same run: build,
// nearest within a bound (what ICP and cloud distances ask), unbounded nearest, radius and 10-NN queries. Median of 7 runs each, the two
// interleaved so machine load falls on both alike; prints both times and nanoflann / ours (> 1: ours faster).
//   bench_kdtree [tests/data/clouds/pcl-test]
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <nanoflann.hpp>
#include <random>
#include <string>
#include <vector>

#include "cellmap/kit/kdtree.hpp"

namespace {

using Points = std::vector<Eigen::Vector3f>;

struct Adaptor {
  const Points* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*pts)[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using Nano = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3, std::uint32_t>;

constexpr int kLeaf = 12;

// nanoflann's result-set interface for "the nearest point within a bound", the query our tree answers.
struct BoundedNearest {
  float d2;
  std::uint32_t index = 0;
  bool full() const { return true; }
  bool addPoint(float dist, std::uint32_t i) {
    if (dist < d2) d2 = dist, index = i;
    return true;
  }
  float worstDist() const { return d2; }
};

double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void row(const char* what, const std::function<double()>& ours, const std::function<double()>& nano) {
  std::vector<double> a, b;
  for (int r = 0; r < 7; ++r) {
    a.push_back(ours());
    b.push_back(nano());
  }
  std::printf("  %-28s ours %9.2f ms   nanoflann %9.2f ms   nanoflann/ours %.2f\n", what, 1e3 * median(a),
              1e3 * median(b), median(b) / median(a));
}

void run(const std::string& file, float radius) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (pcl::io::loadPCDFile(file, cloud) != 0) {
    std::printf("cannot read %s\n", file.c_str());
    std::exit(1);
  }
  Points pts;
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) pts.emplace_back(p.x, p.y, p.z);
  // Queries: 100k of the points, each moved by up to a radius (as an ICP source near its target).
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  std::uniform_real_distribution<float> jitter(-radius, radius);
  Points q(100000);
  for (auto& x : q) x = pts[pick(rng)] + Eigen::Vector3f(jitter(rng), jitter(rng), jitter(rng));
  std::printf("%s: %zu points, %zu queries, radius %.3f m\n", file.c_str(), pts.size(), q.size(), radius);

  const Adaptor adaptor{&pts};
  const nanoflann::KDTreeSingleIndexAdaptorParams params(kLeaf);
  row("build", [&] { return seconds([&] { cellmap::kit::KdTree t(pts, kLeaf); }); },
      [&] { return seconds([&] { Nano t(3, adaptor, params); }); });

  const cellmap::kit::KdTree ours(pts, kLeaf);
  const Nano nano(3, adaptor, params);
  const float r2 = radius * radius;
  volatile double sink = 0;
  row("nearest within radius", [&] {
        return seconds([&] {
          double s = 0;
          for (const auto& x : q) s += ours.nearest(x, r2).dist2 < r2;
          sink = s;
        });
      },
      [&] {
        return seconds([&] {
          double s = 0;
          for (const auto& x : q) {
            BoundedNearest rs{r2};
            nano.findNeighbors(rs, x.data(), nanoflann::SearchParams());
            s += rs.d2 < r2;
          }
          sink = s;
        });
      });
  row("nearest, no bound", [&] {
        return seconds([&] {
          double s = 0;
          for (const auto& x : q) s += ours.nearest(x).dist2;
          sink = s;
        });
      },
      [&] {
        return seconds([&] {
          double s = 0;
          std::uint32_t i;
          float d2;
          for (const auto& x : q) {
            nanoflann::KNNResultSet<float, std::uint32_t> rs(1);
            rs.init(&i, &d2);
            nano.findNeighbors(rs, x.data(), nanoflann::SearchParams());
            s += d2;
          }
          sink = s;
        });
      });
  row("radius (unsorted)", [&] {
        return seconds([&] {
          std::vector<std::int32_t> out;
          std::size_t s = 0;
          for (const auto& x : q) {
            out.clear();
            ours.radius(x, radius, out);
            s += out.size();
          }
          sink = static_cast<double>(s);
        });
      },
      [&] {
        return seconds([&] {
          std::vector<std::pair<std::uint32_t, float>> out;
          nanoflann::SearchParams sp;
          sp.sorted = false;
          std::size_t s = 0;
          for (const auto& x : q) {
            out.clear();
            s += nano.radiusSearch(x.data(), r2, out, sp);
          }
          sink = static_cast<double>(s);
        });
      });
  row("10 nearest (sorted)", [&] {
        return seconds([&] {
          std::vector<cellmap::kit::KdTree::Hit> out;
          double s = 0;
          for (const auto& x : q) {
            ours.knn(x, 10, out);
            s += out.back().dist2;
          }
          sink = s;
        });
      },
      [&] {
        return seconds([&] {
          std::uint32_t idx[10];
          float d2[10];
          double s = 0;
          for (const auto& x : q) {
            nano.knnSearch(x.data(), 10, idx, d2);
            s += d2[9];
          }
          sink = s;
        });
      });
  (void)sink;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "tests/data/clouds/pcl-test";
  run(dir + "/table_scene_mug_stereo_textured.pcd", 0.01f);
  run(dir + "/office1.pcd", 0.02f);
  return 0;
}
