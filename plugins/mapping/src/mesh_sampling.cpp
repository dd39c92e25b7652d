#include "mesh_sampling.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "cellmap/error.hpp"
#include "huge_pages.hpp"
#include "rng.hpp"

namespace cellmap::mapping {

AliasTable build_alias_table(const double* weights, std::size_t count) {
  AliasTable t;
  HugeVector<std::uint32_t> entry;
  entry.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    if (weights[i] > 0) {
      entry.push_back(static_cast<std::uint32_t>(i));
      t.total += weights[i];
    }
  const std::size_t n = entry.size();
  if (n == 0) return t;
  HugeVector<double> scaled(n);
  // Small slots fill this stack from the front, large ones from the back.
  HugeVector<std::uint32_t> stack(n);
  std::size_t ns = 0, nl = 0;
  for (std::size_t s = 0; s < n; ++s) {
    scaled[s] = weights[entry[s]] * static_cast<double>(n) / t.total;
    if (scaled[s] < 1.0) stack[ns++] = static_cast<std::uint32_t>(s);
    else stack[n - 1 - nl++] = static_cast<std::uint32_t>(s);
  }
  HugeVector<std::uint32_t> alias(n);
  HugeVector<std::uint32_t> threshold(n, std::numeric_limits<std::uint32_t>::max());
  const double two32 = 4294967296.0;
  while (ns > 0 && nl > 0) {
    const std::uint32_t s = stack[--ns];
    const std::uint32_t l = stack[n - nl];
    const double v = std::floor(scaled[s] * two32);
    threshold[s] = v >= two32 - 1 ? std::numeric_limits<std::uint32_t>::max() : static_cast<std::uint32_t>(v);
    alias[s] = l;
    scaled[l] -= 1.0 - scaled[s];
    if (scaled[l] < 1.0) {
      --nl;
      stack[ns++] = l;
    }
  }
  // What is left has probability one up to rounding; aliasing it to itself keeps it exact.
  for (std::size_t k = 0; k < ns; ++k) alias[stack[k]] = stack[k];
  for (std::size_t k = 0; k < nl; ++k) alias[stack[n - 1 - k]] = stack[n - 1 - k];
  for (std::size_t k = 0; k < ns; ++k) threshold[stack[k]] = std::numeric_limits<std::uint32_t>::max();
  t.slots.resize(n);
  for (std::size_t s = 0; s < n; ++s) t.slots[s] = {threshold[s], entry[s], entry[alias[s]]};
  return t;
}

std::vector<double> triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what) {
  std::vector<double> area(mesh.triangles.size());
  triangle_areas(mesh, threads, what, area.data());
  return area;
}

void triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what, double* area) {
  const std::int64_t n = static_cast<std::int64_t>(mesh.triangles.size());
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
  AliasTable table;
  {
    HugeVector<double> area(mesh.triangles.size());
    triangle_areas(mesh, threads, what, area.data());
    table = build_alias_table(area.data(), area.size());
  }
  if (table.size() == 0) throw Error(what + ": every triangle is degenerate (total area 0)");

  PointCloud cloud;
  cloud.frame = mesh.frame;
  const std::size_t n = o.count;
  cloud.points.reserve(n);
  advise_huge_pages(cloud.points.data(), n * sizeof(Eigen::Vector3f));
  cloud.points.resize(n);
  const bool normals = o.normals != SampleNormals::None;
  if (normals) {
    cloud.normals.reserve(n);
    advise_huge_pages(cloud.normals.data(), n * sizeof(Eigen::Vector3f));
    cloud.normals.resize(n);
  }
  if (triangle_of_point) triangle_of_point->resize(n);
  const std::int64_t chunks = static_cast<std::int64_t>((n + kSampleChunk - 1) / kSampleChunk);
  const std::uint64_t slots = table.size();
  const AliasTable::Slot* slot_table = table.slots.data();

#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t k = 0; k < chunks; ++k) {
    SplitMix64 g = chunk_generator(o.seed, static_cast<std::uint64_t>(k));
    const std::size_t begin = static_cast<std::size_t>(k) * kSampleChunk;
    const std::size_t end = std::min(n, begin + kSampleChunk);
    // In batches: draw every slot first and prefetch, then the triangles, so the cache misses of a batch
    // overlap instead of queueing one behind the other.
    constexpr std::size_t kBatch = 32;
    std::uint32_t tri[kBatch];
    std::uint64_t bary[kBatch];
    for (std::size_t b0 = begin; b0 < end; b0 += kBatch) {
      const std::size_t m = std::min(kBatch, end - b0);
      std::uint64_t x[kBatch];
      for (std::size_t j = 0; j < m; ++j) {
        x[j] = g();
        bary[j] = g();
        __builtin_prefetch(slot_table + (((x[j] >> 32) * slots) >> 32));
      }
      for (std::size_t j = 0; j < m; ++j) {
        const AliasTable::Slot& s = slot_table[((x[j] >> 32) * slots) >> 32];
        tri[j] = static_cast<std::uint32_t>(x[j]) < s.threshold ? s.own : s.other;
        __builtin_prefetch(mesh.triangles.data() + tri[j]);
      }
      for (std::size_t j = 0; j < m; ++j) {
        const auto& t = mesh.triangles[tri[j]];
        __builtin_prefetch(mesh.vertices.data() + t[0]);
        __builtin_prefetch(mesh.vertices.data() + t[2]);
      }
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = b0 + j;
        const std::uint64_t y = bary[j];
        const float r1 = static_cast<float>(y >> 40) * (1.0f / 16777216.0f);
        const float r2 = static_cast<float>((y >> 16) & 0xFFFFFF) * (1.0f / 16777216.0f);
        // The square root makes the density uniform over the triangle instead of crowding the first vertex.
        const float sq = std::sqrt(r1);
        const float w0 = 1.0f - sq, w1 = sq * (1.0f - r2), w2 = sq * r2;
        const auto& t = mesh.triangles[tri[j]];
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
        if (triangle_of_point) (*triangle_of_point)[i] = tri[j];
      }
    }
  }
  return cloud;
}

}  // namespace cellmap::mapping
