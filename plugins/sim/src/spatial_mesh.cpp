#include "spatial_mesh.hpp"

#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace cellmap::sim {

void compute_vertex_normals(TriangleMesh& m) {
  m.vertex_normals.assign(m.vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    for (auto i : t) m.vertex_normals[i] += n;
  }
  for (auto& n : m.vertex_normals) n = n.norm() > 0 ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::UnitZ();
}

MeshErrorField::MeshErrorField(double rms, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x2545F4914F6CDD1Dull + 99);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  // Each wave adds A^2/2 per axis: K waves give rms^2/3 per axis, rms^2 for the vector.
  amplitude_ = rms * std::sqrt(2.0 / (3.0 * kWaves));
  for (auto& w : waves_) {
    Eigen::Vector3d dir(g(rng), g(rng), g(rng));
    dir.normalize();
    const double wavelength = 0.8 + 1.7 * uni(rng);
    w = {dir * (2 * M_PI / wavelength), 2 * M_PI * uni(rng)};
  }
}

Eigen::Vector3d MeshErrorField::operator()(const Eigen::Vector3d& x) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const auto& w : waves_)
    // Each axis gets its own phase so the three components are uncorrelated.
    for (int a = 0; a < 3; ++a) d[a] += amplitude_ * std::sin(w.k.dot(x) + w.phase + 2.1 * a);
  return d;
}

TriangleMesh spatial_mesh(const Scene& scene, const Bvh& bvh, const std::vector<Eigen::Isometry3d>& cams,
                          const RayTable& rays, const SpatialMeshParams& p, std::uint64_t seed) {
  TriangleMesh coarse;
  for (std::size_t s = 0; s < scene.solids.size(); ++s) tessellate(scene.solids[s], p.edge, coarse, 0);
  for (std::size_t t = 0; t < scene.mesh.triangles.size(); ++t)
    if (scene.triangle_solid[t] < 0) {
      const auto base = static_cast<std::uint32_t>(coarse.vertices.size());
      for (auto i : scene.mesh.triangles[t]) coarse.vertices.push_back(scene.mesh.vertices[i]);
      coarse.triangles.push_back({base, base + 1, base + 2});
    }

  // What the walker saw: triangle centres in view, facing the camera and not hidden.
  std::vector<char> seen(coarse.triangles.size(), 0);
  const double cos_fov = std::cos(rays.max_angle);
  const int stride = std::max(1, p.view_stride);
#pragma omp parallel for schedule(dynamic, 64)
  for (long t = 0; t < static_cast<long>(coarse.triangles.size()); ++t) {
    const auto& tr = coarse.triangles[t];
    const Eigen::Vector3d a = coarse.vertices[tr[0]].cast<double>(), b = coarse.vertices[tr[1]].cast<double>(),
                          c = coarse.vertices[tr[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (int w = 0; w < 3 && !seen[t]; ++w) {
      // The centre and two points towards the corners, so a half-hidden triangle still counts.
      const Eigen::Vector3d q = w == 0 ? Eigen::Vector3d((a + b + c) / 3)
                                       : (w == 1 ? Eigen::Vector3d((2 * a + b + c) / 4) : Eigen::Vector3d((a + 2 * b + c) / 4));
      for (std::size_t f = 0; f < cams.size(); f += stride) {
        const Eigen::Vector3d eye = cams[f].translation();
        Eigen::Vector3d d = q - eye;
        const double dist = d.norm();
        if (dist < 0.3 || dist > p.max_range) continue;
        d /= dist;
        if (n.dot(-d) <= 0.05) continue;
        if (d.dot(cams[f].linear().col(2)) < cos_fov) continue;
        if (bvh.occluded(eye.cast<float>(), d.cast<float>(), static_cast<float>(dist - 0.02))) continue;
        seen[t] = 1;
        break;
      }
    }
  }

  const MeshErrorField displacement(p.error, seed);

  TriangleMesh out;
  std::map<std::tuple<int, int, int>, std::uint32_t> chunk_group;
  std::vector<std::map<std::uint32_t, std::uint32_t>> remap;
  for (std::size_t t = 0; t < coarse.triangles.size(); ++t) {
    if (!seen[t]) continue;
    const auto& tr = coarse.triangles[t];
    const Eigen::Vector3f c = (coarse.vertices[tr[0]] + coarse.vertices[tr[1]] + coarse.vertices[tr[2]]) / 3.0f;
    const auto key = std::make_tuple(int(std::floor(c.x() / p.chunk)), int(std::floor(c.y() / p.chunk)),
                                     int(std::floor(c.z() / p.chunk)));
    auto it = chunk_group.find(key);
    if (it == chunk_group.end()) {
      it = chunk_group.emplace(key, static_cast<std::uint32_t>(out.group_names.size())).first;
      out.group_names.push_back("surface_" + std::to_string(out.group_names.size()));
      remap.emplace_back();
    }
    const std::uint32_t g_id = it->second;
    std::array<std::uint32_t, 3> nt;
    for (int k = 0; k < 3; ++k) {
      auto& m = remap[g_id];
      auto vi = m.find(tr[k]);
      if (vi == m.end()) {
        const Eigen::Vector3d v = coarse.vertices[tr[k]].cast<double>();
        out.vertices.push_back((v + displacement(v)).cast<float>());
        vi = m.emplace(tr[k], static_cast<std::uint32_t>(out.vertices.size() - 1)).first;
      }
      nt[k] = vi->second;
    }
    out.triangles.push_back(nt);
    out.triangle_group.push_back(g_id);
  }
  compute_vertex_normals(out);
  out.frame = "cell";
  return out;
}

}  // namespace cellmap::sim
