#include "ray_table.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>

#include "cellmap/error.hpp"

namespace cellmap::sim {
namespace {

std::vector<float> read_floats(const std::filesystem::path& file, std::size_t expected) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw Error(file.string() + ": cannot open");
  const auto bytes = static_cast<std::size_t>(in.tellg());
  if (bytes != expected * 4)
    throw Error(file.string() + ": expected " + std::to_string(expected * 4) + " bytes (" + std::to_string(expected) +
                " float32), got " + std::to_string(bytes));
  std::vector<float> v(expected);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(bytes));
  return v;
}

void finish(RayTable& t) {
  t.max_angle = 0;
  for (const auto& r : t.rays)
    if (r.squaredNorm() > 0) t.max_angle = std::max(t.max_angle, double(std::acos(std::clamp(r.z(), -1.0f, 1.0f))));
}

}  // namespace

RayTable load_ray_table(const std::filesystem::path& folder) {
  RayTable t;
  const auto uv = read_floats(folder / "uv2xy.bin", std::size_t(t.width) * t.height * 2);
  t.rays.resize(std::size_t(t.width) * t.height);
  for (std::size_t i = 0; i < t.rays.size(); ++i) {
    const float x = uv[2 * i], y = uv[2 * i + 1];
    if (!std::isfinite(x) || !std::isfinite(y))
      throw Error((folder / "uv2xy.bin").string() + ": pixel " + std::to_string(i % t.width) + "," +
                  std::to_string(i / t.width) + " is not finite");
    t.rays[i] = Eigen::Vector3f(x, y, 1.0f).normalized();
  }
  const auto ext = folder / "extrinsics.bin";
  if (std::filesystem::exists(ext)) {
    const auto m = read_floats(ext, 16);
    Eigen::Matrix4d M;
    // Stored for row vectors (translation in the last row): the column-vector matrix is its transpose.
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(c, r) = m[r * 4 + c];
    Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    R = svd.matrixU() * svd.matrixV().transpose();  // float32 storage leaves it a hair off orthonormal
    t.rig_to_camera.linear() = R;
    t.rig_to_camera.translation() = M.topRightCorner<3, 1>();
  }
  finish(t);
  return t;
}

RayTable pinhole_ray_table() {
  RayTable t;
  t.rays.resize(std::size_t(t.width) * t.height);
  for (int v = 0; v < t.height; ++v)
    for (int u = 0; u < t.width; ++u)
      t.rays[std::size_t(v) * t.width + u] =
          Eigen::Vector3f((u + 0.5f - 163.84f) / 174.31f, (v + 0.5f - 171.14f) / 181.17f, 1.0f).normalized();
  finish(t);
  return t;
}

}  // namespace cellmap::sim
