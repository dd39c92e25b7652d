#include "transform.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cellmap/kit/huge_pages.hpp"

namespace cellmap::filters {

Eigen::Isometry3d preset_transform(const std::string& preset) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  if (preset == "y_up_to_z_up") {
    r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    t.linear() = r;
  } else if (preset == "z_up_to_y_up") {
    r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    t.linear() = r;
  } else if (preset != "none") {
    throw Error(fmt::format("unknown frame preset '{}'", preset));
  }
  return t;
}

Eigen::Isometry3d rigid_from_rows(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 16) throw Error(fmt::format("{} needs 16 values, got {}", what, v.size()));
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
  return checked_rigid(m, what);
}

Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

namespace {
// Where a second thread starts to pay (this loop alone, warm, medians of 201 on the 2-core VM): 1k points 2.9 us
// on one thread, 4.2 on two; 4k 8.3 / 7.1; 16k 28.7 / 19.2; 262k 474 / 290.
constexpr std::size_t kParallelPoints = 16384;

template <class Apply>
void map_into(const std::vector<Eigen::Vector3f>& in, std::vector<Eigen::Vector3f>& out, int threads, Apply apply) {
  // Written once into fresh huge pages: copying the input and overwriting it in place doubled the memory traffic
  // and faulted in 4 KB pages (0.28 s for 7.1M points, most of it page faults).
  kit::resize_huge(out, in.size());
  const auto n = static_cast<std::ptrdiff_t>(in.size());
  const int t = in.size() >= kParallelPoints ? std::max(1, threads) : 1;
#pragma omp parallel for num_threads(t) schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) out[i] = apply(in[i]);
}
}  // namespace

PointCloud transform_cloud(const PointCloud& in, const Eigen::Isometry3d& t, int threads) {
  PointCloud out;
  out.frame = in.frame;
  const Eigen::Matrix3d r = t.linear();
  map_into(in.points, out.points, threads,
           [&t](const Eigen::Vector3f& p) -> Eigen::Vector3f { return (t * p.cast<double>()).cast<float>(); });
  map_into(in.normals, out.normals, threads,
           [&r](const Eigen::Vector3f& n) -> Eigen::Vector3f { return (r * n.cast<double>()).cast<float>(); });
  out.colors = in.colors;
  return out;
}

TriangleMesh transform_mesh(const TriangleMesh& in, const Eigen::Isometry3d& t) {
  TriangleMesh out = in;
  const Eigen::Matrix3d r = t.linear();
  for (auto& p : out.vertices) p = (t * p.cast<double>()).cast<float>();
  for (auto& n : out.vertex_normals) n = (r * n.cast<double>()).cast<float>();
  return out;
}

}  // namespace cellmap::filters
