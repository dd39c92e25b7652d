#include "mesh_sampling.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "cellmap/error.hpp"
#include "binomial.hpp"
#include "cellmap/kit/huge_pages.hpp"
#include "rng.hpp"

namespace cellmap::mapping {
namespace {

// Chen and Asau's guide table over the cumulative weights of a block: cell k holds the first entry a value in
// cell k can fall in. At two cells per entry the value's entry is nearly always the guided one or one of the
// next two, which two independent loads settle without a branch (a scan whose length varied from draw to draw
// cost a mispredicted branch on most of them). An entry of weight 0 spans no value, so it is never drawn.
class GuidedCumulative {
 public:
  // Over `n` weights; `estimate` is any positive number near their sum (it only sets the cell width). `visit(i)`
  // is called for each entry on the way, so the caller can prefetch what entry i will need in the same pass.
  template <class Weight, class Visit>
  GuidedCumulative(const Weight* weight, std::size_t n, double estimate, std::vector<double>& cumulative,
                   std::vector<std::uint32_t>& guide, Visit visit)
      : scale_(2.0 * static_cast<double>(n) / estimate), last_cell_(2.0 * static_cast<double>(n) - 1.0) {
    cumulative.resize(n + 2);
    guide.assign(2 * n, 0);  // first the number of entries ending in each cell, then their running count
    double sum = 0;
    cumulative[0] = 0;
    for (std::size_t i = 0; i < n; ++i) {
      visit(i);
      sum += weight[i];
      cumulative[i + 1] = sum;
      ++guide[cell(sum)];
    }
    cumulative[n + 1] = std::numeric_limits<double>::infinity();  // so the look two ahead stays in bounds
    // The first entry ending in cell k or later is the number of entries ending before cell k.
    std::uint32_t before = 0;
    for (auto& g : guide) {
      const std::uint32_t here = g;
      g = before;
      before += here;
    }
    cumulative_ = cumulative.data();
    guide_ = guide.data();
    // Top 53 bits times this stay below the total, rounding included, so a draw never lands past the last entry.
    step_ = std::nextafter(sum, 0.0) * 0x1.0p-53;
  }

  // `random` is 64 uniform bits; the top 53 make the value.
  std::size_t draw(std::uint64_t random) const {
    const double u = static_cast<double>(random >> 11) * step_;
    const std::size_t g = guide_[cell(u)];
    std::size_t i = g + (cumulative_[g + 1] <= u) + (cumulative_[g + 2] <= u);
    while (cumulative_[i + 1] <= u) ++i;
    return i;
  }

 private:
  // Monotone in x, and the same function builds and reads the table: that is what makes the forward scan exact.
  std::size_t cell(double x) const {
    return static_cast<std::size_t>(static_cast<std::int64_t>(std::min(x * scale_, last_cell_)));
  }

  const double* cumulative_ = nullptr;
  const std::uint32_t* guide_ = nullptr;
  double scale_, last_cell_, step_ = 0;
};

constexpr double kFlat = 16.0 * std::numeric_limits<float>::epsilon();

// 0 for a triangle too flat to hold a point; NaN for one with a non-finite vertex. Float vertices of a collinear
// triangle are off the line by the float spacing at their coordinates, which leaves a residue of area: a
// triangle no taller than 16 float steps there has none. Height 2A / sqrt(longest) is compared with
// 16 eps max(span, sqrt(longest)), squared so that only a real area needs a root.
double triangle_area(const TriangleMesh& mesh, std::size_t i) {
  const auto& t = mesh.triangles[i];
  const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
  const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
  const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const double cross2 = e1.cross(e2).squaredNorm();  // (2 area)^2
  const double longest = std::max({e1.squaredNorm(), e2.squaredNorm(), (c - b).squaredNorm()});
  if (!std::isfinite(cross2) || !std::isfinite(longest)) return std::numeric_limits<double>::quiet_NaN();
  const double span = std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), c.cwiseAbs().maxCoeff()});
  return cross2 <= kFlat * kFlat * std::max(span * span, longest) * longest ? 0.0 : 0.5 * std::sqrt(cross2);
}

// The largest |coordinate| of any vertex; infinite when one is not finite, which sends every triangle down the
// path that checks its own vertices.
double mesh_reach(const TriangleMesh& mesh, int threads) {
  const auto n = static_cast<std::int64_t>(3 * mesh.vertices.size());
  const float* v = mesh.vertices.empty() ? nullptr : mesh.vertices.front().data();
  float reach = 0;
  std::int64_t nan = 0;
#pragma omp parallel for simd num_threads(threads) reduction(max : reach) reduction(+ : nan) schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    reach = std::max(reach, std::fabs(v[k]));  // an infinity wins this
    nan += v[k] != v[k];
  }
  return nan == 0 && std::isfinite(reach) ? static_cast<double>(reach) : std::numeric_limits<double>::infinity();
}

constexpr std::size_t kAreaBatch = 16;

// Areas of triangles [first, first + n), n <= kAreaBatch. Gathered into arrays and computed in a plain float loop
// so the compiler vectorises it four wide (one triangle at a time in double was instruction-bound at about 100
// instructions each). Float costs the area a relative error near 1.2e-7 * L / h (L the longest edge, h the
// height over it), so only triangles with h > L / 100 take this path: at most 1.2e-5, far below what any sample
// count could show; a thinner sliver goes through triangle_area in double, as does one inside the flatness
// test's margin (2.25 over triangle_area's, more than float's error in the cross product, and with `reach`, a
// bound on every |coordinate| or infinity, in place of the triangle's own span) or one with a non-finite vertex.
// Returns false when a triangle refers to a vertex that does not exist (its area is then not computed).
bool batch_areas(const TriangleMesh& mesh, std::size_t first, std::size_t n, double reach, float* out) {
  alignas(32) float ax[kAreaBatch], ay[kAreaBatch], az[kAreaBatch], bx[kAreaBatch], by[kAreaBatch],
      bz[kAreaBatch], cx[kAreaBatch], cy[kAreaBatch], cz[kAreaBatch];
  const std::size_t vertices = mesh.vertices.size();
  for (std::size_t j = 0; j < n; ++j) {
    const auto& t = mesh.triangles[first + j];
    if (t[0] >= vertices || t[1] >= vertices || t[2] >= vertices) return false;
    const Eigen::Vector3f &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    ax[j] = a.x(), ay[j] = a.y(), az[j] = a.z();
    bx[j] = b.x(), by[j] = b.y(), bz[j] = b.z();
    cx[j] = c.x(), cy[j] = c.y(), cz[j] = c.z();
  }
  const float limit = static_cast<float>(2.25 * kFlat * kFlat);
  const float reach2 = reach < 1e18 ? static_cast<float>(reach * reach) : std::numeric_limits<float>::infinity();
#pragma omp simd
  for (std::size_t j = 0; j < n; ++j) {
    const float e1x = bx[j] - ax[j], e1y = by[j] - ay[j], e1z = bz[j] - az[j];
    const float e2x = cx[j] - ax[j], e2y = cy[j] - ay[j], e2z = cz[j] - az[j];
    const float px = e1y * e2z - e1z * e2y, py = e1z * e2x - e1x * e2z, pz = e1x * e2y - e1y * e2x;
    const float cross2 = px * px + py * py + pz * pz;
    const float fx = cx[j] - bx[j], fy = cy[j] - by[j], fz = cz[j] - bz[j];
    const float l1 = e1x * e1x + e1y * e1y + e1z * e1z, l2 = e2x * e2x + e2y * e2y + e2z * e2z;
    const float l3 = fx * fx + fy * fy + fz * fz;
    const float l12 = l1 < l2 ? l2 : l1;
    const float longest = l12 < l3 ? l3 : l12;
    const float scale = reach2 < longest ? longest : reach2;
    const float area = 0.5f * std::sqrt(cross2);  // unconditionally: a conditional root stops vectorisation
    // Products of squares can leave float's range; those triangles take the double path.
    const float bound = limit * scale * longest;
    const bool stout = cross2 > 1e-4f * longest * longest;  // (2A)^2 = (L h)^2 > (L^2 / 100)^2
    out[j] = cross2 > bound && bound > 0 && stout && cross2 < 1e36f ? area : -1.0f;
  }
  for (std::size_t j = 0; j < n; ++j)
    if (!(out[j] >= 0)) out[j] = static_cast<float>(triangle_area(mesh, first + j));
  return true;
}

std::size_t block_count(std::size_t triangles) { return (triangles + kTriangleBlock - 1) / kTriangleBlock; }

// How many of the `n` samples fall in each block: a multinomial over the blocks' areas, as one binomial per
// block of what is left (so a few thousand steps, not a draw per sample).
std::vector<std::size_t> samples_per_block(const MeshAreas& m, std::size_t n, std::uint64_t seed) {
  const std::size_t blocks = m.block_total.size();
  std::vector<double> rest(blocks + 1, 0.0);  // area of blocks b and after; summed from the end, so no cancellation
  for (std::size_t b = blocks; b-- > 0;) rest[b] = rest[b + 1] + m.block_total[b];
  std::vector<std::size_t> count(blocks, 0);
  WyRand g = stream_generator(seed, 0);
  std::size_t left = n;
  for (std::size_t b = 0; b < blocks && left > 0; ++b) {
    if (!(m.block_total[b] > 0)) continue;
    // The last block with area has all of `rest`, so p is 1 there and nothing is left over.
    count[b] = static_cast<std::size_t>(binomial(left, m.block_total[b] / rest[b], g));
    left -= count[b];
  }
  return count;
}

struct SampleTarget {
  Eigen::Vector3f* points;
  Eigen::Vector3f* normals;  // null: none asked for
  std::uint32_t* triangle;   // null: not asked for
};

// `count` draws inside block `b`, written from `out` on.
void sample_block(const TriangleMesh& mesh, const MeshAreas& m, std::size_t b, std::size_t count, SampleNormals normals,
                  WyRand& g, std::vector<double>& cumulative, std::vector<std::uint32_t>& guide,
                  const SampleTarget& out) {
  const std::size_t first = b * kTriangleBlock;
  const std::size_t size = std::min(kTriangleBlock, mesh.triangles.size() - first);
  const auto* tris = mesh.triangles.data() + first;
  const Eigen::Vector3f* vertices = mesh.vertices.data();
  // The block's vertices are prefetched in order while the table is built, so the random draws below find them
  // in cache instead of each first touch being a miss.
  const GuidedCumulative table(m.area.data() + first, size, m.block_total[b], cumulative, guide, [&](std::size_t i) {
    __builtin_prefetch(vertices + tris[i][0]);
    __builtin_prefetch(vertices + tris[i][2]);
  });

  // In batches: the draws of a batch are independent of each other, so their table lookups overlap before the
  // points are computed.
  constexpr std::size_t kBatch = 32;
  std::uint32_t tri[kBatch];
  std::uint64_t bary[kBatch];
  for (std::size_t b0 = 0; b0 < count; b0 += kBatch) {
    const std::size_t n = std::min(kBatch, count - b0);
    for (std::size_t j = 0; j < n; ++j) {
      tri[j] = static_cast<std::uint32_t>(table.draw(g()));
      bary[j] = g();
    }
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = b0 + j;
      const float r1 = static_cast<float>(bary[j] >> 40) * (1.0f / 16777216.0f);
      const float r2 = static_cast<float>((bary[j] >> 16) & 0xFFFFFF) * (1.0f / 16777216.0f);
      // The square root makes the density uniform over the triangle instead of crowding the first vertex.
      const float sq = std::sqrt(r1);
      const float w0 = 1.0f - sq, w1 = sq * (1.0f - r2), w2 = sq * r2;
      const auto& t = tris[tri[j]];
      const Eigen::Vector3f& p0 = vertices[t[0]];
      const Eigen::Vector3f& p1 = vertices[t[1]];
      const Eigen::Vector3f& p2 = vertices[t[2]];
      out.points[i] = w0 * p0 + w1 * p1 + w2 * p2;
      if (out.normals) {
        Eigen::Vector3f nrm = Eigen::Vector3f::Zero();
        if (normals == SampleNormals::Vertex)
          nrm = w0 * mesh.vertex_normals[t[0]] + w1 * mesh.vertex_normals[t[1]] + w2 * mesh.vertex_normals[t[2]];
        if (nrm.squaredNorm() < 1e-20f) nrm = (p1 - p0).cross(p2 - p0);
        out.normals[i] = nrm.normalized();
      }
      if (out.triangle) out.triangle[i] = static_cast<std::uint32_t>(first + tri[j]);
    }
  }
}

}  // namespace

MeshAreas measure_areas(const TriangleMesh& mesh, int threads, const std::string& what) {
  mesh.check_sizes(what);  // the indices are checked on the way, in parallel
  const std::size_t n = mesh.triangles.size();
  const std::size_t blocks = block_count(n);
  MeshAreas m;
  m.area.resize(n);
  m.block_total.assign(blocks, 0.0);
  std::vector<std::size_t> degenerate(blocks, 0);
  std::int64_t bad = -1;
  std::atomic<bool> out_of_range{false};
  const double reach = mesh_reach(mesh, threads);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t b = 0; b < static_cast<std::int64_t>(blocks); ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * kTriangleBlock, last = std::min(n, first + kTriangleBlock);
    double sum[2] = {0, 0};  // two chains, so the adds do not wait on each other
    std::size_t flat = 0;
    for (std::size_t i0 = first; i0 < last; i0 += kAreaBatch) {
      const std::size_t count = std::min(kAreaBatch, last - i0);
      float area[kAreaBatch];
      if (!batch_areas(mesh, i0, count, reach, area)) {
        out_of_range.store(true, std::memory_order_relaxed);
        break;
      }
      for (std::size_t j = 0; j < count; ++j) {
        if (std::isnan(area[j])) {
          const auto i = static_cast<std::int64_t>(i0 + j);
#pragma omp critical(mapping_bad_triangle)
          if (bad < 0 || i < bad) bad = i;
          area[j] = 0;
        }
        const float stored = area[j];
        m.area[i0 + j] = stored;
        sum[j & 1] += stored;
        flat += stored == 0;
      }
    }
    m.block_total[b] = sum[0] + sum[1];
    degenerate[b] = flat;
  }
  if (out_of_range) mesh.check_consistent(what);  // throws, naming the first such triangle
  if (bad >= 0) throw Error(fmt::format("{}: triangle {} has a non-finite vertex", what, bad));
  for (std::size_t b = 0; b < blocks; ++b) {
    m.total += m.block_total[b];
    m.degenerate += degenerate[b];
  }
  return m;
}

std::vector<double> triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what) {
  const MeshAreas m = measure_areas(mesh, threads, what);
  return {m.area.begin(), m.area.end()};
}

std::size_t count_for_density(double area, double density) {
  return static_cast<std::size_t>(std::llround(area * density));
}

PointCloud sample_mesh(const TriangleMesh& mesh, const SampleOptions& o, int threads, const std::string& what,
                       std::vector<std::uint32_t>* triangle_of_point) {
  return sample_mesh(mesh, measure_areas(mesh, threads, what), o, threads, what, triangle_of_point);
}

PointCloud sample_mesh(const TriangleMesh& mesh, const MeshAreas& m, const SampleOptions& o, int threads,
                       const std::string& what, std::vector<std::uint32_t>* triangle_of_point) {
  if (mesh.triangles.empty()) throw Error(what + ": mesh has no triangles");
  if (o.normals == SampleNormals::Vertex && mesh.vertex_normals.empty())
    throw Error(what + ": vertex normals asked for, but the mesh has none");
  if (!(m.total > 0)) throw Error(what + ": every triangle is degenerate (total area 0)");
  if (!std::isfinite(m.total)) throw Error(what + ": the mesh's area overflows (coordinates near 1e19 or more)");
  if (m.area.size() != mesh.triangles.size())
    throw Error(fmt::format("{}: {} areas for {} triangles (measured on another mesh)", what, m.area.size(),
                            mesh.triangles.size()));

  const std::size_t n = o.count;
  const std::vector<std::size_t> count = samples_per_block(m, n, o.seed);
  std::vector<std::size_t> offset(count.size() + 1, 0);
  for (std::size_t b = 0; b < count.size(); ++b) offset[b + 1] = offset[b] + count[b];
  if (offset.back() != n)  // cannot happen with finite areas; a cloud with unset points must never leave here
    throw Error(fmt::format("{}: the block counts add up to {}, not {}", what, offset.back(), n));

  PointCloud cloud;
  cloud.frame = mesh.frame;
  // Eigen vectors are left unset by resize(), so the sampling threads are the first to touch these pages.
  kit::resize_huge(cloud.points, n);
  if (o.normals != SampleNormals::None) kit::resize_huge(cloud.normals, n);
  if (triangle_of_point) triangle_of_point->resize(n);

  const auto blocks = static_cast<std::int64_t>(count.size());
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> cumulative;
    std::vector<std::uint32_t> guide;
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t b = 0; b < blocks; ++b) {
      if (count[b] == 0) continue;
      // A stream of its own per block, apart from the streams that drew the block counts.
      WyRand g = stream_generator(~o.seed, static_cast<std::uint64_t>(b));
      const std::size_t at = offset[b];
      const SampleTarget out{cloud.points.data() + at, cloud.normals.empty() ? nullptr : cloud.normals.data() + at,
                             triangle_of_point ? triangle_of_point->data() + at : nullptr};
      sample_block(mesh, m, static_cast<std::size_t>(b), count[b], o.normals, g, cumulative, guide, out);
    }
  }
  return cloud;
}

}  // namespace cellmap::mapping
