#include "floor_fit.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace cellmap::mapping::floor_fit {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

namespace {

// A term's degree in (u, v).
constexpr int kDegree[K] = {0, 1, 1, 2, 2, 2, 3, 3, 3, 3};

// The least-squares terms of degree up to `degree` from (N, b), the others 0; directions of N below 1e-12 of its
// largest (a term no floor pixel carries) left out.
VecK solve(const MatK& N, const VecK& b, int degree) {
  std::vector<Eigen::Index> idx;
  for (std::size_t k = 0; k < K; ++k)
    if (kDegree[k] <= degree) idx.push_back(static_cast<Eigen::Index>(k));
  const Eigen::Index m = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXd S(m, m);
  Eigen::VectorXd r(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    r[i] = b[idx[i]];
    for (Eigen::Index j = 0; j < m; ++j) S(i, j) = N(idx[i], idx[j]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const Eigen::VectorXd& l = eig.eigenvalues();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
  for (Eigen::Index i = 0; i < m; ++i)
    if (l[i] > 1e-12 * l.maxCoeff()) y += eig.eigenvectors().col(i) * (eig.eigenvectors().col(i).dot(r) / l[i]);
  VecK x = VecK::Zero();
  for (Eigen::Index i = 0; i < m; ++i) x[idx[i]] = y[i];
  return x;
}

// The jackknife covariance of a set of leave-one-out estimates.
MatK jack_covariance(const std::vector<VecK>& jack) {
  VecK mean = VecK::Zero();
  for (const auto& t : jack) mean += t;
  const double groups = double(jack.size());
  mean /= groups;
  MatK cov = MatK::Zero();
  for (const auto& t : jack) cov += (t - mean) * (t - mean).transpose();
  return cov * (groups - 1) / groups;
}

// The field of terms up to `degree`. Its sigma is a delete-a-group jackknife over the stretches of frames: one
// frame's pixels share its pose error, so the pixels' own scatter would claim far too much. How well the walk
// tells the field is judged on the field, not on its coefficients (which cancel each other over the image): the
// principal components of its error over the image's rays (`gram`: the mean of basis * basis^T over them), each
// with its RMS over the image; `weakest` is the largest.
Solution solve_degree(const Normal& n, const MatK& gram, int degree) {
  Solution s;
  s.degree = degree;
  s.theta = solve(n.AtA, n.Atb, degree);
  for (std::size_t g = 0; g < kGroups; ++g)
    if (!n.group_AtA[g].isZero()) s.jack.push_back(solve(n.AtA - n.group_AtA[g], n.Atb - n.group_Atb[g], degree));
  if (s.jack.size() < 3) return s;
  s.covariance = jack_covariance(s.jack);
  // In the field's own measure: y = L^T theta with gram = L L^T, so |y| is the field's RMS over the image.
  const MatK L = Eigen::LLT<MatK>(gram).matrixL();
  const Eigen::SelfAdjointEigenSolver<MatK> eig(L.transpose() * s.covariance * L);
  const Eigen::Index last = eig.eigenvalues().size() - 1;
  // A unit y back in the terms: a field of RMS 1 over the image.
  s.weakest = {L.transpose().triangularView<Eigen::Upper>().solve(VecK(eig.eigenvectors().col(last))),
               std::sqrt(std::max(0.0, eig.eigenvalues()[last]))};
  return s;
}

// The RMS over the image of the field `d` and of its jackknife sigma.
std::pair<double, double> field_rms(const VecK& d, const MatK& cov, const MatK& gram) {
  return {std::sqrt(std::max(0.0, d.dot(gram * d))), std::sqrt(std::max(0.0, (gram * cov).trace()))};
}

// The field as far as the walk tells it. A cubic's weakest component is chiefly a bias growing with the range on
// the floor, which each frame's floor height absorbs unless the head's pitch varies; on sim's walk (pitch ±12 deg,
// 40 frames) its sigma was 2.3-4.0 mm RMS against 0.9-1.2 mm for the quadratic. The highest degree whose weakest
// component is within `limit` is used. The next degree, where there is one, checks it: a field of the model's form
// moves by about its sigma (sim's radial and row fields: 0.8-1.8 sigmas over seeds 1-3), while the remainder of a
// field of another form leaks into the weak component, and the next degree's more (sim's smooth field: 11.4, 2.5
// and 4.9 sigmas; at 2.5 the quadratic alone was 17 mm off at the image centre and took the map from 8.1 to
// 10.4 mm, with 1.1 mm left on the floor).
Solutions solve_fields(const Normal& n, const MatK& gram, double limit) {
  Solutions s;
  for (int d = 1; d <= 3; ++d) s.by_degree.push_back(solve_degree(n, gram, d));
  s.stretches = s.by_degree.front().jack.size();
  for (std::size_t i = 0; i < s.by_degree.size(); ++i)
    if (s.by_degree[i].weakest.second <= limit) s.chosen = i;  // a NaN fails
  if (s.chosen + 1 < s.by_degree.size() && s.stretches >= 3) {
    const Solution& a = s.by_degree[s.chosen];
    const Solution& b = s.by_degree[s.chosen + 1];
    std::vector<VecK> diff;
    for (std::size_t g = 0; g < a.jack.size(); ++g) diff.push_back(b.jack[g] - a.jack[g]);
    std::tie(s.change, s.change_sigma) = field_rms(b.theta - a.theta, jack_covariance(diff), gram);
  }
  return s;
}

// fit_floor's state between its steps: the samples as runs of one frame each, every frame's plane and normal
// equations (in the Fit), and the last pass's kept pixels, their count per frame and their residuals.
class FloorFitter {
 public:
  FloorFitter(const std::vector<Sample>& floor, double level0, std::size_t frames, int threads)
      : floor_(floor), frames_(frames), team_(std::max(1, threads)) {
    split_runs();
    centre_runs();
    fit_.plane.assign(runs_, Vec3(level0, 0, 0));
    fit_.fits.assign(runs_, 0);
    keep_.assign(floor.size(), 0);
    fit_.M.resize(runs_);
    fit_.C.resize(runs_);
    fit_.wb.resize(runs_);
    frame_AtA_.resize(runs_);
    frame_Atb_.resize(runs_);
    kept_.assign(runs_, 0);
    resid_.resize(floor.size());
  }

  // At most 8 passes, each with the gate the last one's residuals set.
  Fit run(const MatK& gram, double gate, double term_sigma) {
    for (int it = 0; it < 8; ++it) {
      reduce_frames(gate);
      if (!sum_stretches()) break;
      const VecK previous = fit_.theta;
      const std::size_t last_chosen = fit_.solution.chosen;
      fit_.solution = solve_fields(fit_.normal, gram, term_sigma);
      fit_.theta = fit_.solution.used().theta;
      if (!fit_.theta.allFinite()) break;
      residuals();
      const double last_gate = gate;
      fit_.sigma = 1.4826 * median(kept_residuals());
      gate = gate_after(fit_.sigma);
      // Settled: the same degree, the gate moved by under 2% and the terms by under 0.05 mm.
      if (it > 0 && fit_.solution.chosen == last_chosen && std::abs(gate - last_gate) < 0.02 * last_gate &&
          (fit_.theta - previous).cwiseAbs().maxCoeff() < 5e-5)
        break;
    }
    return std::move(fit_);
  }

 private:
  // Samples are in frame order: each frame is one run.
  void split_runs() {
    auto& starts = fit_.starts;
    starts.push_back(0);
    for (std::size_t k = 1; k < floor_.size(); ++k)
      if (floor_[k].frame != floor_[k - 1].frame) starts.push_back(k);
    starts.push_back(floor_.size());
    runs_ = starts.size() - 1;
  }

  // Each run's mean slopes: the origin of its plane.
  void centre_runs() {
    const auto& starts = fit_.starts;
    auto& centre = fit_.centre;
    centre.assign(runs_, Eigen::Vector2d::Zero());
    for (std::size_t j = 0; j < runs_; ++j) {
      for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) centre[j] += Eigen::Vector2d(floor_[k].x, floor_[k].y);
      centre[j] /= double(starts[j + 1] - starts[j]);
    }
  }

  // Stretches of consecutive frames, for the delete-a-group jackknife: the pose drift is correlated in time, so a
  // group must be a stretch of the walk, not every 16th frame of all of it.
  std::size_t group_of(std::size_t j) const { return std::size_t(floor_[fit_.starts[j]].frame) * kGroups / frames_; }

  void reduce_frames(double gate) {
    const std::int64_t nruns = static_cast<std::int64_t>(runs_);
#pragma omp parallel for num_threads(team_) schedule(dynamic, 4)
    for (std::int64_t jj = 0; jj < nruns; ++jj) reduce_frame(static_cast<std::size_t>(jj), gate);
  }

  // Frame j's pixels within `gate` of the field and its plane: its plane's normal equations (M, C, wb) and, when
  // they carry a plane, the field's with the plane eliminated.
  void reduce_frame(std::size_t j, double gate) {
    const auto& starts = fit_.starts;
    const VecK& theta = fit_.theta;
    Mat3& M = fit_.M[j];
    Eigen::Matrix<double, 3, K>& C = fit_.C[j];
    Vec3& wb = fit_.wb[j];
    M.setZero();
    C.setZero();
    wb.setZero();
    MatK A = MatK::Zero();
    VecK ab = VecK::Zero();
    std::size_t count = 0;
    for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) {
      const Sample& p = floor_[k];
      const Vec3 w = across(p, fit_.centre[j]);
      const VecK a = terms(p);
      const double b = rhs(p);
      keep_[k] = std::abs(b - a.dot(theta) - w.dot(fit_.plane[j])) <= gate;
      if (!keep_[k]) continue;
      M.noalias() += w * w.transpose();
      C.noalias() += w * a.transpose();
      wb += w * b;
      A.selfadjointView<Eigen::Lower>().rankUpdate(a);
      ab += a * b;
      ++count;
    }
    // A frame needs enough floor, spread enough to carry its own plane.
    fit_.fits[j] = carries_plane(M, count);
    kept_[j] = fit_.fits[j] ? count : 0;
    if (!fit_.fits[j]) {
      for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) keep_[k] = 0;
      return;
    }
    A.triangularView<Eigen::StrictlyUpper>() = A.transpose();
    const Eigen::Matrix<double, 3, K> MiC = M.ldlt().solve(C);
    frame_AtA_[j] = A - C.transpose() * MiC;
    frame_Atb_[j] = ab - MiC.transpose() * wb;
  }

  // The frames' equations summed per stretch and in all; false when too few pixels or frames carried a plane.
  bool sum_stretches() {
    Normal& n = fit_.normal;
    n.group_AtA.assign(kGroups, MatK::Zero());
    n.group_Atb.assign(kGroups, VecK::Zero());
    fit_.used = fit_.frames_seen = 0;
    for (std::size_t j = 0; j < runs_; ++j) {
      if (!fit_.fits[j]) continue;
      n.group_AtA[group_of(j)] += frame_AtA_[j];
      n.group_Atb[group_of(j)] += frame_Atb_[j];
      fit_.used += kept_[j];
      ++fit_.frames_seen;
    }
    if (fit_.used < kNeeded || fit_.frames_seen < 3) return false;
    n.AtA.setZero();
    n.Atb.setZero();
    for (std::size_t g = 0; g < kGroups; ++g) {
      n.AtA += n.group_AtA[g];
      n.Atb += n.group_Atb[g];
    }
    return true;
  }

  // Each frame's plane for the new field, and every pixel's residual against both (-1: not kept).
  void residuals() {
    const auto& starts = fit_.starts;
    const VecK& theta = fit_.theta;
    const std::int64_t nruns = static_cast<std::int64_t>(runs_);
#pragma omp parallel for num_threads(team_) schedule(dynamic, 4)
    for (std::int64_t jj = 0; jj < nruns; ++jj) {
      const std::size_t j = static_cast<std::size_t>(jj);
      if (fit_.fits[j]) fit_.plane[j] = fit_.M[j].ldlt().solve(fit_.wb[j] - fit_.C[j] * theta);
      for (std::size_t k = starts[j]; k < starts[j + 1]; ++k)
        resid_[k] = keep_[k] ? static_cast<float>(std::abs(rhs(floor_[k]) - terms(floor_[k]).dot(theta) -
                                                           across(floor_[k], fit_.centre[j]).dot(fit_.plane[j])))
                             : -1.0f;
    }
  }

  std::vector<double> kept_residuals() const {
    std::vector<double> res;
    res.reserve(fit_.used);
    for (float r : resid_)
      if (r >= 0) res.push_back(r);
    return res;
  }

  const std::vector<Sample>& floor_;
  const std::size_t frames_;  // in the recording
  const int team_;
  std::size_t runs_ = 0;
  Fit fit_;
  std::vector<char> keep_;  // the pixel passed the last pass's gate
  // Per frame, its reduced normal equations (its plane eliminated) and how many pixels it kept.
  std::vector<MatK> frame_AtA_;
  std::vector<VecK> frame_Atb_;
  std::vector<std::size_t> kept_;
  std::vector<float> resid_;
};

}  // namespace

MatK gram_of(const std::vector<Eigen::Vector2f>& uv, const DepthSequence& seq) {
  MatK g = MatK::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    if (seq.rays[i].squaredNorm() == 0) continue;
    const auto f = field_basis(uv[i].x(), uv[i].y());
    g.selfadjointView<Eigen::Lower>().rankUpdate(Eigen::Map<const VecK>(f.data()));
    ++n;
  }
  g.triangularView<Eigen::StrictlyUpper>() = g.transpose();
  return g / double(std::max<std::size_t>(1, n));
}

std::string describe(const VecK& v, double sigma) {
  std::vector<std::size_t> order(K);
  for (std::size_t k = 0; k < K; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return std::abs(v[a]) > std::abs(v[b]); });
  const double sign = v[static_cast<Eigen::Index>(order[0])] < 0 ? -1 : 1;
  std::string out;
  const double top = std::abs(v[static_cast<Eigen::Index>(order[0])]);
  for (std::size_t k : order) {
    const double c = sign * v[static_cast<Eigen::Index>(k)];
    if (std::abs(c) < 0.25 * top) break;
    out += fmt::format("{}{:+.2f} {}", out.empty() ? "" : " ", c, field_term_name(k));
  }
  return fmt::format("{} (± {:.1f} mm RMS)", out, sigma * 1000);
}

Fit fit_floor(const std::vector<Sample>& floor, double level0, std::size_t frames, const MatK& gram, double gate,
              double term_sigma, int threads) {
  return FloorFitter(floor, level0, frames, threads).run(gram, gate, term_sigma);
}

}  // namespace cellmap::mapping::floor_fit
