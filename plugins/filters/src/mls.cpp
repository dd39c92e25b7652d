#include "mls.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "cell_grid.hpp"
#include "pcl_distance.hpp"

namespace cellmap::filters {
namespace {

struct Fit {
  Eigen::Vector3d point, normal;
  bool polynomial;
};

// The weighted polynomial fit about `mean` on the plane (u, v, n), for a compile-time order: the normal
// equations are fixed-size, so Eigen's LLT and the moment loops unroll (a dynamic 21x21 maximum cost more in
// setup than in arithmetic for the few tens of neighbours a point has).
template <int Order>
Fit fit_polynomial(const std::vector<Eigen::Vector3d>& d0, const Eigen::Vector3d& q0, const Eigen::Vector3d& mean,
                   const Eigen::Vector3d& n, double r2) {
  constexpr int nc = (Order + 1) * (Order + 2) / 2;
  constexpr int o2 = 2 * Order;
  const Eigen::Vector3d v_axis = n.unitOrthogonal();
  const Eigen::Vector3d u_axis = n.cross(v_axis);
  const Eigen::Vector3d off = mean - q0;
  // mom[a][b] = sum w u^a v^b (a+b <= 2 order), rhs[a][b] = sum w f u^a v^b (a+b <= order).
  double mom[o2 + 1][o2 + 1] = {};
  double rhs[Order + 1][Order + 1] = {};
  for (const auto& dq : d0) {
    const Eigen::Vector3d d = dq - off;
    const double w = std::exp(-d.squaredNorm() / r2);
    const double u = d.dot(u_axis), v = d.dot(v_axis), f = d.dot(n);
    // Powers first, then independent products: the loops unroll fully and no product waits on the one before.
    double pu[o2 + 1], pv[o2 + 1];
    pu[0] = w;
    pv[0] = 1.0;
#pragma GCC unroll 16
    for (int k = 1; k <= o2; ++k) {
      pu[k] = pu[k - 1] * u;
      pv[k] = pv[k - 1] * v;
    }
#pragma GCC unroll 16
    for (int a = 0; a <= o2; ++a)
#pragma GCC unroll 16
      for (int b = 0; a + b <= o2; ++b) {
        const double t = pu[a] * pv[b];
        mom[a][b] += t;
        if (a + b <= Order) rhs[a][b] += t * f;
      }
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
  const Eigen::Matrix<double, nc, 1> cf = A.llt().solve(rv);
  if (!std::isfinite(cf[0])) return {mean, n, false};
  Eigen::Vector3d normal = n - cf[Order + 1] * u_axis - cf[1] * v_axis;
  return {mean + cf[0] * n, normal.normalized(), true};
}

// PCL's MLSResult::computeMLSSurface + projectQueryPoint(SIMPLE) for one point and its neighbours. `d0` is
// scratch space.
Fit fit_point(const Eigen::Vector3f& query, const std::vector<Eigen::Vector3f>& nb, double r2, int order,
              std::vector<Eigen::Vector3d>& d0) {
  const Eigen::Vector3d q0 = query.cast<double>();
  const double m = static_cast<double>(nb.size());
  // Sums about the query point: neighbours are within radius of it, so no cancellation.
  d0.resize(nb.size());
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < nb.size(); ++i) {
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
  if (order < 2 || static_cast<int>(nb.size()) < nc) return {mean, n, false};
  switch (order) {
    case 2: return fit_polynomial<2>(d0, q0, mean, n, r2);
    case 3: return fit_polynomial<3>(d0, q0, mean, n, r2);
    case 4: return fit_polynomial<4>(d0, q0, mean, n, r2);
    default: return fit_polynomial<5>(d0, q0, mean, n, r2);
  }
}

}  // namespace

MlsOutput mls_smooth(const PointCloud& in, const MlsOptions& o, Phases* phases) {
  require_points(in, "MLS input");
  if (!(o.radius > 0)) throw Error(fmt::format("MLS radius {} is not positive", o.radius));
  if (o.order < 0 || o.order > kMaxOrder) throw Error(fmt::format("MLS order {} is outside 0..{}", o.order, kMaxOrder));
  const std::size_t n = in.size();
  const int threads = std::max(1, o.threads);
  const float r2f = static_cast<float>(o.radius * o.radius);
  const double r2 = o.radius * o.radius;
  // A hair over radius: every neighbour is in the 27 cells around, float rounding included.
  begin_phase(phases, "grid");
  CellGrid grid(in.points, o.radius * (1.0 + 1e-5), threads);
  const auto& s = grid.sorted();
  const auto& order = grid.order();

  std::vector<Eigen::Vector3f> pos(n), nrm(o.normals ? n : 0);
  std::vector<std::uint8_t> state(n, 0);  // 0 dropped, 1 plane only, 2 polynomial
  // A cell whose box is farther than radius from a point holds none of its neighbours; the slack covers the
  // float rounding of the neighbour test.
  const double prune = r2 * (1.0 + 1e-4);
  const double cell = grid.cell();
  begin_phase(phases, "fit");
#pragma omp parallel num_threads(threads)
  {
    struct Range {
      std::uint32_t begin, end;
      Eigen::Vector3d lo;
    };
    std::vector<Range> around;
    std::vector<Eigen::Vector3f> nb;
    std::vector<Eigen::Vector3d> d0;
#pragma omp for schedule(dynamic, 16)
    for (std::size_t c = 0; c < grid.cells(); ++c) {
      const auto k = grid.coords_of_cell(c);
      around.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const CellGrid::Coords q{k[0] + dx, k[1] + dy, k[2] + dz};
            const auto id = grid.find(q);
            if (id >= 0)
              around.push_back({grid.begin(id), grid.end(id),
                                Eigen::Vector3d(grid.corner(0, q[0]), grid.corner(1, q[1]), grid.corner(2, q[2]))});
          }
      for (std::uint32_t j = grid.begin(c); j < grid.end(c); ++j) {
        const Eigen::Vector3f& p = s[j];
        nb.clear();
        for (const Range& r : around) {
          if (box_sq_dist(p, r.lo, cell) > prune) continue;
          for (std::uint32_t q = r.begin; q < r.end; ++q)
            if (flann_sq_dist(p, s[q]) < r2f) nb.push_back(s[q]);
        }
        if (nb.size() < 3) continue;
        const Fit f = fit_point(p, nb, r2, o.order, d0);
        const auto i = order[j];
        pos[i] = f.point.cast<float>();
        if (o.normals) nrm[i] = f.normal.cast<float>();
        state[i] = f.polynomial ? 2 : 1;
      }
    }
  }
  begin_phase(phases, "gather");
  MlsOutput out;
  out.cloud.frame = in.frame;
  for (std::size_t i = 0; i < n; ++i) {
    if (!state[i]) { ++out.too_few; continue; }
    if (state[i] == 1 && o.order >= 2) ++out.plane_only;
    out.source.push_back(static_cast<std::uint32_t>(i));
    out.cloud.points.push_back(pos[i]);
    if (o.normals) out.cloud.normals.push_back(nrm[i]);
    else if (in.has_normals()) out.cloud.normals.push_back(in.normals[i]);
    if (in.has_colors()) out.cloud.colors.push_back(in.colors[i]);
  }
  return out;
}

}  // namespace cellmap::filters
