#include "mls.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#if defined(__x86_64__)
#include <emmintrin.h>
#endif

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "cell_grid.hpp"
#include "pcl_distance.hpp"
#include "cellmap/kit/huge_pages.hpp"

namespace cellmap::filters {
namespace {

struct Fit {
  Eigen::Vector3d point, normal;
  bool polynomial;
};

// t[i] = exp(t[i]) for i < m; t has room for m + 1 values (an odd tail is computed in a pair). At 2M room points
// exp was 27% of the MLS profile: each point weighs about a hundred neighbours, and the scalar call's latency
// chain was the cost. On x86-64, glibc's vector exp (libmvec: the SSE2 entry of the x86-64 vector ABI, which an
// ifunc points at SSE4 or AVX2 code where the CPU has it; within 4 ulp of exp) takes two at a time.
#if defined(__x86_64__)
extern "C" __m128d _ZGVbN2v_exp(__m128d);
void gaussian_weights(double* t, std::size_t m) {
  for (std::size_t i = 0; i < m; i += 2) _mm_storeu_pd(t + i, _ZGVbN2v_exp(_mm_loadu_pd(t + i)));
}
#else
void gaussian_weights(double* t, std::size_t m) {
  for (std::size_t i = 0; i < m; ++i) t[i] = std::exp(t[i]);
}
#endif

// A x = b for symmetric positive definite A by Cholesky (A = L L^T), written out for a compile-time size: Eigen's
// LLT on a fixed 6x6 spent more in its blocked loop structure than in the 91 flops of the factorisation. A
// pivot that is not positive (neighbours on a line: the moments are singular) gives NaN, and the point goes
// onto the plane.
template <int N>
Eigen::Matrix<double, N, 1> solve_spd(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, 1>& b) {
  double L[N][N];
  double inv_diag[N];
#pragma GCC unroll 21
  for (int k = 0; k < N; ++k) {
    double d = A(k, k);
    for (int j = 0; j < k; ++j) d -= L[k][j] * L[k][j];
    if (!(d > 0)) return Eigen::Matrix<double, N, 1>::Constant(NAN);
    const double lkk = std::sqrt(d);
    inv_diag[k] = 1.0 / lkk;
    L[k][k] = lkk;
    for (int i = k + 1; i < N; ++i) {
      double x = A(i, k);
      for (int j = 0; j < k; ++j) x -= L[i][j] * L[k][j];
      L[i][k] = x * inv_diag[k];
    }
  }
  double y[N];
  for (int i = 0; i < N; ++i) {
    double x = b[i];
    for (int j = 0; j < i; ++j) x -= L[i][j] * y[j];
    y[i] = x * inv_diag[i];
  }
  Eigen::Matrix<double, N, 1> r;
  for (int i = N - 1; i >= 0; --i) {
    double x = y[i];
    for (int j = i + 1; j < N; ++j) x -= L[j][i] * r[j];
    r[i] = x * inv_diag[i];
  }
  return r;
}

// The weighted polynomial fit about `mean` on the plane (u, v, n), for a compile-time order: the normal
// equations are fixed-size, so Eigen's LLT and the moment loops unroll (a dynamic 21x21 maximum cost more in
// setup than in arithmetic for the few tens of neighbours a point has).
template <int Order>
Fit fit_polynomial(const std::vector<Eigen::Vector3d>& d0, const Eigen::Vector3d& q0, const Eigen::Vector3d& mean,
                   const Eigen::Vector3d& n, double r2, std::vector<double>& w) {
  constexpr int nc = (Order + 1) * (Order + 2) / 2;
  constexpr int o2 = 2 * Order;
  const Eigen::Vector3d v_axis = n.unitOrthogonal();
  const Eigen::Vector3d u_axis = n.cross(v_axis);
  const Eigen::Vector3d off = mean - q0;
  // mom[a][b] = sum w u^a v^b (a+b <= 2 order), rhs[a][b] = sum w f u^a v^b (a+b <= order), summed two
  // neighbours at a time (GCC vector extension, one SSE2 register per sum; the two halves are added at the end).
  typedef double V2 __attribute__((vector_size(16)));
  V2 mom2[o2 + 1][o2 + 1] = {};
  V2 rhs2[Order + 1][Order + 1] = {};
  const std::size_t m = d0.size();
  w.resize(m + 1);
  for (std::size_t i = 0; i < m; ++i) w[i] = -(d0[i] - off).squaredNorm() / r2;
  w[m] = 0;
  gaussian_weights(w.data(), m);
  w[m] = 0;  // an odd count's last pair: its second neighbour (a copy of the last) weighs nothing
  const V2 ux = {u_axis.x(), u_axis.x()}, uy = {u_axis.y(), u_axis.y()}, uz = {u_axis.z(), u_axis.z()};
  const V2 vx = {v_axis.x(), v_axis.x()}, vy = {v_axis.y(), v_axis.y()}, vz = {v_axis.z(), v_axis.z()};
  const V2 nx = {n.x(), n.x()}, ny = {n.y(), n.y()}, nz = {n.z(), n.z()};
  for (std::size_t i = 0; i < m; i += 2) {
    const Eigen::Vector3d a0 = d0[i] - off, a1 = d0[std::min(i + 1, m - 1)] - off;
    const V2 dx = {a0.x(), a1.x()}, dy = {a0.y(), a1.y()}, dz = {a0.z(), a1.z()};
    const V2 u = dx * ux + dy * uy + dz * uz, v = dx * vx + dy * vy + dz * vz, f = dx * nx + dy * ny + dz * nz;
    // Powers first, then independent products: the loops unroll fully and no product waits on the one before.
    V2 pu[o2 + 1], pv[o2 + 1];
    pu[0] = V2{w[i], w[i + 1]};
    pv[0] = V2{1.0, 1.0};
#pragma GCC unroll 16
    for (int k = 1; k <= o2; ++k) {
      pu[k] = pu[k - 1] * u;
      pv[k] = pv[k - 1] * v;
    }
#pragma GCC unroll 16
    for (int a = 0; a <= o2; ++a)
#pragma GCC unroll 16
      for (int b = 0; a + b <= o2; ++b) {
        const V2 t = pu[a] * pv[b];
        mom2[a][b] += t;
        if (a + b <= Order) rhs2[a][b] += t * f;
      }
  }
  double mom[o2 + 1][o2 + 1] = {};
  double rhs[Order + 1][Order + 1] = {};
  for (int a = 0; a <= o2; ++a)
    for (int b = 0; a + b <= o2; ++b) {
      mom[a][b] = mom2[a][b][0] + mom2[a][b][1];
      if (a + b <= Order) rhs[a][b] = rhs2[a][b][0] + rhs2[a][b][1];
    }
  // Terms in PCL's order: u^i v^j for i = 0..order, j = 0..order-i.
  int ta[nc], tb[nc], j = 0;
  for (int a = 0; a <= Order; ++a)
    for (int b = 0; b <= Order - a; ++b) { ta[j] = a; tb[j] = b; ++j; }
  Eigen::Matrix<double, nc, nc> A;
  Eigen::Matrix<double, nc, 1> rv;
  for (int x = 0; x < nc; ++x) {
    rv[x] = rhs[ta[x]][tb[x]];
    for (int y = 0; y < nc; ++y) A(x, y) = mom[ta[x] + ta[y]][tb[x] + tb[y]];
  }
  const Eigen::Matrix<double, nc, 1> cf = solve_spd<nc>(A, rv);
  if (!std::isfinite(cf[0])) return {mean, n, false};
  Eigen::Vector3d normal = n - cf[Order + 1] * u_axis - cf[1] * v_axis;
  return {mean + cf[0] * n, normal.normalized(), true};
}

// PCL's MLSResult::computeMLSSurface + projectQueryPoint(SIMPLE) for one point and its neighbours. `d0` is
// scratch space.
Fit fit_point(const Eigen::Vector3f& query, const Eigen::Vector3f* nb, std::size_t count, double r2, int order,
              std::vector<Eigen::Vector3d>& d0, std::vector<double>& w) {
  const Eigen::Vector3d q0 = query.cast<double>();
  const double m = static_cast<double>(count);
  // Sums about the query point: neighbours are within radius of it, so no cancellation.
  d0.resize(count);
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d d = nb[i].cast<double>() - q0;
    d0[i] = d;
    s += d;
    ss.noalias() += d * d.transpose();
  }
  const Eigen::Vector3d c = s / m;
  Eigen::Matrix3d cov = ss / m - c * c.transpose();
  const double scale = cov.cwiseAbs().maxCoeff();
  Eigen::Vector3d n(0, 0, 1);
  if (scale > 0) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov / scale);
    n = es.eigenvectors().col(0);
  }
  if (!n.allFinite()) return {q0, Eigen::Vector3d::Zero(), false};
  const Eigen::Vector3d centroid = q0 + c;
  const Eigen::Vector3d mean = q0 - (q0 - centroid).dot(n) * n;
  const int nc = (order + 1) * (order + 2) / 2;
  if (order < 2 || static_cast<int>(count) < nc) return {mean, n, false};
  switch (order) {
    case 2: return fit_polynomial<2>(d0, q0, mean, n, r2, w);
    case 3: return fit_polynomial<3>(d0, q0, mean, n, r2, w);
    case 4: return fit_polynomial<4>(d0, q0, mean, n, r2, w);
    default: return fit_polynomial<5>(d0, q0, mean, n, r2, w);
  }
}

// The options a fit can run with; anything else is an Error naming it.
void check_options(const PointCloud& in, const MlsOptions& o) {
  require_points(in, "MLS input");
  if (!(o.radius > 0)) throw Error(fmt::format("MLS radius {} is not positive", o.radius));
  if (o.order < 0 || o.order > kMaxOrder) throw Error(fmt::format("MLS order {} is outside 0..{}", o.order, kMaxOrder));
}

// What each input point's fit gave: where it moves, its surface normal (with o.normals) and how it was fitted.
struct Smoothed {
  Smoothed(std::size_t n, bool normals) : pos(n), nrm(normals ? n : 0), state(n) {
    std::fill(state.data(), state.data() + n, 0);
  }
  kit::Scratch<Eigen::Vector3f> pos, nrm;
  kit::Scratch<std::uint8_t> state;  // 0 dropped, 1 plane only, 2 polynomial
};

// Cells in blocks swept in order: the 9 rows (dy, dz) around a cell are found by forward-moving pointers into
// the cell order (see CellGrid::key), not by 27 hash lookups, most of which miss.
constexpr std::size_t kBlock = 256;

// One thread's sweep: for each cell of a block, the cells around it, then each of its points' neighbours and fit.
// The buffers are the thread's, kept from point to point.
class Sweep {
 public:
  Sweep(const CellGrid& grid, const MlsOptions& o, Smoothed& out)
      : grid_(grid), o_(o), out_(out), r2f_(static_cast<float>(o.radius * o.radius)), r2_(o.radius * o.radius),
        prune_(r2_ * (1.0 + 1e-4)) {}

  void block(std::size_t blk) {
    const std::size_t cells = grid_.cells();
    std::size_t row_at[9];
    bool row_set[9] = {};
    for (std::size_t c = blk * kBlock; c < std::min(cells, (blk + 1) * kBlock); ++c) {
      cells_around(c, row_at, row_set);
      fit_cell(c);
    }
  }

 private:
  struct Range {
    std::uint32_t begin, end;
    Eigen::Vector3d lo;
  };

  // The occupied cells among the 27 around cell c, as ranges of the sorted points with their low corners.
  // row_at[r] is where row r's pointer stands in the cell order; it only moves forward within a block.
  void cells_around(std::size_t c, std::size_t (&row_at)[9], bool (&row_set)[9]) {
    const std::size_t cells = grid_.cells();
    const auto& dim = grid_.dims();
    const auto k = grid_.coords_of_cell(c);
    around_.clear();
    for (int r = 0; r < 9; ++r) {
      const std::int64_t y = k[1] + r % 3 - 1, z = k[2] + r / 3 - 1;
      if (y < 0 || z < 0 || static_cast<std::uint64_t>(y) >= dim[1] || static_cast<std::uint64_t>(z) >= dim[2])
        continue;
      const std::uint64_t row = grid_.key_of({0, y, z});
      const std::uint64_t lo = row + static_cast<std::uint64_t>(k[0] > 0 ? k[0] - 1 : 0);
      const std::uint64_t hi = row + static_cast<std::uint64_t>(k[0]) + (static_cast<std::uint64_t>(k[0]) + 1 < dim[0]);
      std::size_t& q = row_at[r];
      if (!row_set[r]) {
        q = grid_.lower_bound(lo);
        row_set[r] = true;
      }
      while (q < cells && grid_.key(q) < lo) ++q;
      for (std::size_t e = q; e < cells && grid_.key(e) <= hi; ++e) {
        const auto x = static_cast<std::int64_t>(grid_.key(e) - row);
        around_.push_back({grid_.begin(e), grid_.end(e), Eigen::Vector3d(grid_.corner(0, x), grid_.corner(1, y), grid_.corner(2, z))});
      }
    }
  }

  // Each point of cell c fitted to its neighbours (a point with fewer than 3, itself included, stays dropped).
  void fit_cell(std::size_t c) {
    const auto& order = grid_.order();
    for (std::uint32_t j = grid_.begin(c); j < grid_.end(c); ++j) {
      const Eigen::Vector3f& p = grid_.sorted()[j];
      const std::size_t found = neighbours(p);
      if (found < 3) continue;
      const Fit f = fit_point(p, nb_.data(), found, r2_, o_.order, d0_, w_);
      const auto i = order[j];
      out_.pos[i] = f.point.cast<float>();
      if (o_.normals) out_.nrm[i] = f.normal.cast<float>();
      out_.state[i] = f.polynomial ? 2 : 1;
    }
  }

  // p's neighbours within the radius, into nb_; their count. A cell whose box is farther than the radius from p
  // holds none (prune_'s slack covers the float rounding of the neighbour test).
  std::size_t neighbours(const Eigen::Vector3f& p) {
    const auto& s = grid_.sorted();
    const double cell = grid_.cell(), prune = prune_;
    const float r2f = r2f_;
    // Every candidate is written and the count advances only for a neighbour: about a third of the
    // candidates are, so a branch would mispredict on most of them.
    std::size_t found = 0;
    for (const Range& rg : around_) {
      if (box_sq_dist(p, rg.lo, cell) > prune) continue;
      if (nb_.size() < found + (rg.end - rg.begin)) nb_.resize(2 * (found + (rg.end - rg.begin)));
      Eigen::Vector3f* out = nb_.data();
      for (std::uint32_t q = rg.begin; q < rg.end; ++q) {
        out[found] = s[q];
        found += flann_sq_dist(p, s[q]) < r2f;
      }
    }
    return found;
  }

  const CellGrid& grid_;
  const MlsOptions& o_;
  Smoothed& out_;
  const float r2f_;
  const double r2_, prune_;
  std::vector<Range> around_;
  std::vector<Eigen::Vector3f> nb_;
  std::vector<Eigen::Vector3d> d0_;
  std::vector<double> w_;
};

// The output in input order: the points a fit kept, with their input index, normals (the fit's with o.normals,
// else the input's) and colours.
MlsOutput gather(const PointCloud& in, const MlsOptions& o, const Smoothed& sm) {
  const std::size_t n = in.size();
  MlsOutput out;
  out.cloud.frame = in.frame;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    kept += sm.state[i] != 0;
    out.plane_only += sm.state[i] == 1;
  }
  out.too_few = n - kept;
  if (o.order < 2) out.plane_only = 0;
  kit::resize_huge(out.source, kept);
  kit::resize_huge(out.cloud.points, kept);
  const bool normals = o.normals || in.has_normals();
  if (normals) kit::resize_huge(out.cloud.normals, kept);
  if (in.has_colors()) kit::resize_huge(out.cloud.colors, kept);
  for (std::size_t i = 0, k = 0; i < n; ++i) {
    if (!sm.state[i]) continue;
    out.source[k] = static_cast<std::uint32_t>(i);
    out.cloud.points[k] = sm.pos[i];
    if (normals) out.cloud.normals[k] = o.normals ? sm.nrm[i] : in.normals[i];
    if (in.has_colors()) out.cloud.colors[k] = in.colors[i];
    ++k;
  }
  return out;
}

}  // namespace

MlsOutput mls_smooth(const PointCloud& in, const MlsOptions& o, Phases* phases) {
  check_options(in, o);
  const int threads = std::max(1, o.threads);
  // A hair over radius: every neighbour is in the 27 cells around, float rounding included.
  begin_phase(phases, "grid");
  const CellGrid grid(in.points, o.radius * (1.0 + 1e-5), threads);
  Smoothed sm(in.size(), o.normals);
  begin_phase(phases, "fit");
  const std::size_t blocks = (grid.cells() + kBlock - 1) / kBlock;
  std::atomic<bool> stopped{false};
#pragma omp parallel num_threads(threads)
  {
    Sweep sweep(grid, o, sm);
#pragma omp for schedule(dynamic, 1)
    for (std::size_t blk = 0; blk < blocks; ++blk) {
      if (stopped.load(std::memory_order_relaxed)) continue;
      if (o.stop && o.stop()) {
        stopped = true;
        continue;
      }
      sweep.block(blk);
    }
  }
  if (stopped) throw Cancelled();
  begin_phase(phases, "gather");
  return gather(in, o, sm);
}

}  // namespace cellmap::filters
