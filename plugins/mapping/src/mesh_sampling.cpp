#include "mesh_sampling.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "cellmap/error.hpp"
#include "rng.hpp"

namespace cellmap::mapping {

AliasTable build_alias_table(const std::vector<double>& weights) {
  AliasTable t;
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (weights[i] > 0) {
      t.entry.push_back(static_cast<std::uint32_t>(i));
      t.total += weights[i];
    }
  const std::size_t n = t.entry.size();
  t.threshold.assign(n, 0);
  t.alias.assign(n, 0);
  if (n == 0) return t;
  std::vector<double> scaled(n);
  std::vector<std::uint32_t> small, large;
  small.reserve(n);
  large.reserve(n);
  for (std::size_t s = 0; s < n; ++s) {
    scaled[s] = weights[t.entry[s]] * static_cast<double>(n) / t.total;
    (scaled[s] < 1.0 ? small : large).push_back(static_cast<std::uint32_t>(s));
  }
  const double two32 = 4294967296.0;
  auto to_threshold = [&](double p) {
    const double v = std::floor(p * two32);
    return v >= two32 - 1 ? std::numeric_limits<std::uint32_t>::max() : static_cast<std::uint32_t>(v);
  };
  while (!small.empty() && !large.empty()) {
    const std::uint32_t s = small.back();
    small.pop_back();
    const std::uint32_t l = large.back();
    t.threshold[s] = to_threshold(scaled[s]);
    t.alias[s] = l;
    scaled[l] -= 1.0 - scaled[s];
    if (scaled[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left has probability one up to rounding; aliasing it to itself keeps it exact.
  for (auto v : small) { t.threshold[v] = std::numeric_limits<std::uint32_t>::max(); t.alias[v] = v; }
  for (auto v : large) { t.threshold[v] = std::numeric_limits<std::uint32_t>::max(); t.alias[v] = v; }
  return t;
}

std::vector<double> triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what) {
  const std::int64_t n = static_cast<std::int64_t>(mesh.triangles.size());
  std::vector<double> area(n);
  std::int64_t bad = -1;
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const double v = 0.5 * (b - a).cross(c - a).norm();
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!std::isfinite(v) || !std::isfinite(longest)) {
#pragma omp critical(mapping_bad_triangle)
      if (bad < 0 || i < bad) bad = i;
      area[i] = 0;
    } else {
      // Float vertices of a collinear triangle are off the line by the float spacing at their coordinates, which
      // leaves a residue of area: a triangle no taller than a few float steps there has no area.
      const double span = std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), c.cwiseAbs().maxCoeff()});
      const double height = longest > 0 ? 2.0 * v / std::sqrt(longest) : 0.0;
      area[i] = height <= 16.0 * std::numeric_limits<float>::epsilon() * std::max(span, std::sqrt(longest)) ? 0.0 : v;
    }
  }
  if (bad >= 0) throw Error(fmt::format("{}: triangle {} has a non-finite vertex", what, bad));
  return area;
}

std::size_t count_for_density(double area, double density) {
  return static_cast<std::size_t>(std::llround(area * density));
}

PointCloud sample_mesh(const TriangleMesh& mesh, const SampleOptions& o, int threads, const std::string& what,
                       std::vector<std::uint32_t>* triangle_of_point) {
  mesh.check_consistent(what);
  if (mesh.triangles.empty()) throw Error(what + ": mesh has no triangles");
  if (o.normals == SampleNormals::Vertex && mesh.vertex_normals.empty())
    throw Error(what + ": vertex normals asked for, but the mesh has none");
  const AliasTable table = build_alias_table(triangle_areas(mesh, threads, what));
  if (table.size() == 0) throw Error(what + ": every triangle is degenerate (total area 0)");

  PointCloud cloud;
  cloud.frame = mesh.frame;
  const std::size_t n = o.count;
  cloud.points.resize(n);
  const bool normals = o.normals != SampleNormals::None;
  if (normals) cloud.normals.resize(n);
  if (triangle_of_point) triangle_of_point->resize(n);
  const std::int64_t chunks = static_cast<std::int64_t>((n + kSampleChunk - 1) / kSampleChunk);
  const std::uint64_t slots = table.size();

#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t k = 0; k < chunks; ++k) {
    SplitMix64 g = chunk_generator(o.seed, static_cast<std::uint64_t>(k));
    const std::size_t begin = static_cast<std::size_t>(k) * kSampleChunk;
    const std::size_t end = std::min(n, begin + kSampleChunk);
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint64_t x = g();
      const std::uint64_t slot = ((x >> 32) * slots) >> 32;
      const std::uint32_t u = static_cast<std::uint32_t>(x);
      const std::uint32_t chosen = u < table.threshold[slot] ? static_cast<std::uint32_t>(slot) : table.alias[slot];
      const std::uint32_t tri = table.entry[chosen];
      const std::uint64_t y = g();
      const float r1 = static_cast<float>(y >> 40) * (1.0f / 16777216.0f);
      const float r2 = static_cast<float>((y >> 16) & 0xFFFFFF) * (1.0f / 16777216.0f);
      // The square root makes the density uniform over the triangle instead of crowding the first vertex.
      const float s = std::sqrt(r1);
      const float w0 = 1.0f - s, w1 = s * (1.0f - r2), w2 = s * r2;
      const auto& t = mesh.triangles[tri];
      const Eigen::Vector3f& a = mesh.vertices[t[0]];
      const Eigen::Vector3f& b = mesh.vertices[t[1]];
      const Eigen::Vector3f& c = mesh.vertices[t[2]];
      cloud.points[i] = w0 * a + w1 * b + w2 * c;
      if (normals) {
        Eigen::Vector3f nrm = Eigen::Vector3f::Zero();
        if (o.normals == SampleNormals::Vertex)
          nrm = w0 * mesh.vertex_normals[t[0]] + w1 * mesh.vertex_normals[t[1]] + w2 * mesh.vertex_normals[t[2]];
        if (nrm.squaredNorm() < 1e-20f) nrm = (b - a).cross(c - a);
        cloud.normals[i] = nrm.normalized();
      }
      if (triangle_of_point) (*triangle_of_point)[i] = tri;
    }
  }
  return cloud;
}

}  // namespace cellmap::mapping
