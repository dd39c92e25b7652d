#include "refine.hpp"

#include <ceres/ceres.h>
#include <ceres/covariance.h>
#include <ceres/manifold.h>

#include <algorithm>

#include "support.hpp"

namespace cellmap::robot {

namespace {
struct PointToPlane {
  PointToPlane(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& n) : p_(p), q_(q), n_(n) {}
  template <class T>
  bool operator()(const T* quat, const T* trans, const T* inset, T* residual) const {
    Eigen::Map<const Eigen::Quaternion<T>> qr(quat);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(trans);
    const Eigen::Matrix<T, 3, 1> x = qr * p_.cast<T>() + t;
    // A map point `inset` inside the true surface is where it should be.
    residual[0] = n_.cast<T>().dot(x - q_.cast<T>()) + inset[0];
    return true;
  }
  Eigen::Vector3d p_, q_, n_;
};

// The support plane's pull on the pose: the base's z axis, seen in the map (R^T e_z), along the plane normal, and
// the base origin (-R^T t) at `height` above the plane; residuals pre-scaled by `w`.
struct SupportPrior {
  SupportPrior(const Eigen::Vector3d& n, const Eigen::Vector3d& up, double offset, double height, double w_h,
               double w_t)
      : n_(n), offset_(offset), height_(height), w_h_(w_h), w_t_(w_t) {
    e1_ = up.unitOrthogonal();
    e2_ = up.cross(e1_);
  }
  template <class T>
  bool operator()(const T* quat, const T* trans, const T* inset, T* residual) const {
    Eigen::Map<const Eigen::Quaternion<T>> qr(quat);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(trans);
    const Eigen::Quaternion<T> inv = qr.conjugate();
    const Eigen::Matrix<T, 3, 1> z = inv * Eigen::Matrix<T, 3, 1>(T(0), T(0), T(1));
    const Eigen::Matrix<T, 3, 1> o = -(inv * t);
    // The plane's surface lies `inset` below the true one, as the robot's do.
    residual[0] = T(w_h_) * (n_.cast<T>().dot(o) - T(offset_) - inset[0] - T(height_));
    residual[1] = T(w_t_) * e1_.cast<T>().dot(z);
    residual[2] = T(w_t_) * e2_.cast<T>().dot(z);
    return true;
  }
  Eigen::Vector3d n_, e1_, e2_;
  double offset_, height_, w_h_, w_t_;
};

struct Pair {
  Eigen::Vector3d p, q, n;
};

std::vector<Pair> associate(const std::vector<Eigen::Vector3f>& src, const ModelIndex& model,
                            const Eigen::Isometry3d& T, double dmax, int threads) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const float d2 = static_cast<float>(dmax * dmax);
  std::vector<std::int32_t> match(src.size(), -1);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < static_cast<long>(src.size()); ++i) match[i] = model.tree.nearest(R * src[i] + t, d2).index;
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < src.size(); ++i)
    if (match[i] >= 0)
      pairs.push_back({src[i].cast<double>(), (*model.points)[match[i]].cast<double>(),
                       (*model.normals)[match[i]].cast<double>()});
  return pairs;
}
}  // namespace

RefineResult refine_ceres(const std::vector<Eigen::Vector3f>& source_all, const ModelIndex& model,
                          const Eigen::Isometry3d& init, const RefineOptions& opt) {
  RefineResult res;
  res.base_from_map = init;
  std::vector<Eigen::Vector3f> source;
  const std::size_t stride = std::max<std::size_t>(1, (source_all.size() + opt.max_points - 1) / opt.max_points);
  for (std::size_t i = 0; i < source_all.size(); i += stride) source.push_back(source_all[i]);

  Eigen::Quaterniond q(init.linear());
  Eigen::Vector3d t = init.translation();
  std::vector<Pair> pairs;
  double inset = 0;
  for (int outer = 0; outer < opt.outer_iterations; ++outer) {
    const Eigen::Isometry3d before = res.base_from_map;
    pairs = associate(source, model, res.base_from_map, opt.max_distance, opt.threads);
    res.correspondences = pairs.size();
    if (pairs.size() < 6) return res;
    ceres::Problem::Options popt;
    popt.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(popt);
    ceres::HuberLoss loss(opt.loss_scale);
    for (const auto& pr : pairs)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PointToPlane, 1, 4, 3, 1>(new PointToPlane(pr.p, pr.q, pr.n)), &loss,
          q.coeffs().data(), t.data(), &inset);
    if (!opt.surface_inset) problem.SetParameterBlockConstant(&inset);
    // Residual sigma and correlation: what one pair is worth, so that the prior is weighed against the pairs
    // as their information, and the covariance below is in real units.
    {
      double ss = 0;
      std::size_t m = 0;
      std::vector<Eigen::Vector3d> where;
      where.reserve(pairs.size());
      for (const auto& pr : pairs) {
        const double r = pr.n.dot(res.base_from_map * pr.p - pr.q);
        where.push_back(pr.p);
        if (std::abs(r) < 3 * opt.loss_scale) { ss += r * r; ++m; }
      }
      res.sigma_residual = m > 6 ? std::sqrt(ss / static_cast<double>(m - 6)) : opt.loss_scale;
      res.cells = std::max<std::size_t>(1, distinct_cells(where, opt.correlation_cell));
    }
    const double inflate = std::sqrt(static_cast<double>(pairs.size()) / static_cast<double>(res.cells));
    const double unit = std::max(res.sigma_residual, 1e-4) * inflate;  // residual sigma of one independent pair
    if (opt.prior)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SupportPrior, 3, 4, 3, 1>(new SupportPrior(
                                   opt.normal, opt.up, opt.offset, opt.height, unit / opt.sigma_height, unit / opt.sigma_tilt)),
                               nullptr, q.coeffs().data(), t.data(), &inset);
    problem.SetManifold(q.coeffs().data(), new ceres::EigenQuaternionManifold);
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = opt.solver_iterations;
    so.num_threads = pairs.size() > 20000 ? opt.threads : 1;  // threads cost more than they save on small problems
    so.function_tolerance = 1e-10;
    so.parameter_tolerance = 1e-10;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    res.iterations += static_cast<int>(summary.iterations.size());
    res.base_from_map.linear() = q.normalized().toRotationMatrix();
    res.base_from_map.translation() = t;
    res.inset = inset;

    const bool last = outer + 1 == opt.outer_iterations;
    const Eigen::Isometry3d d = before.inverse() * res.base_from_map;
    const bool settled = Eigen::AngleAxisd(d.linear()).angle() < 1e-6 && d.translation().norm() < 1e-6;
    if (last || settled) {
      ceres::Covariance::Options copt;
      copt.algorithm_type = ceres::DENSE_SVD;
      copt.num_threads = 1;
      ceres::Covariance cov(copt);
      std::vector<std::pair<const double*, const double*>> blocks = {
          {q.coeffs().data(), q.coeffs().data()}, {q.coeffs().data(), t.data()}, {t.data(), t.data()}};
      if (cov.Compute(blocks, &problem)) {
        Eigen::Matrix<double, 6, 6, Eigen::RowMajor> c;
        const double* ptrs[2] = {q.coeffs().data(), t.data()};
        res.covariance_ok = cov.GetCovarianceMatrixInTangentSpace({ptrs[0], ptrs[1]}, c.data());
        // Ceres assumes unit residual variance: scale by that of one independent pair (the prior's rows were
        // divided by the same unit above).
        res.covariance = c * (unit * unit);
        // Ceres's quaternion manifold turns by twice its tangent's length (Plus(x, d) = [cos|d|, sin|d| d/|d|] x):
        // doubled, the rotation rows and columns are a rotation vector's, as the covariance is documented.
        res.covariance.topRows<3>() *= 2;
        res.covariance.leftCols<3>() *= 2;
      }
      break;
    }
  }
  return res;
}

}  // namespace cellmap::robot
