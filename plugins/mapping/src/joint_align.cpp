#include "joint_align.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "range_bias.hpp"
#include "voxel_map.hpp"

namespace cellmap::mapping {

namespace {

// Each frame's own surface: voxels of 3 cm, their normals fitted over 9 cm (VoxelMap), fine enough for a robot's
// links and coarse enough that one frame's pixels (about 1 cm apart at 2 m) fill them.
constexpr double kSurfaceVoxel = 0.03;
// A point and its neighbour's surface are one place when this close: the frames' disagreement is a few mm.
constexpr double kGate = 0.02;
// Point-to-plane residuals are in units of this (the range noise, ~2.5 mm), and beyond 2 of them count linearly.
constexpr double kPointSigma = 0.003;
constexpr double kHuber = 2.0;
// Correspondences are found again this many times, each followed by a solve.
constexpr int kRounds = 3;
// Reweightings of each round's solve (the Huber loss).
constexpr int kIterations = 5;
// Neighbour candidates: optical axes within this angle; kept when this share of the tested points overlaps.
constexpr double kMaxAxisAngleDeg = 75;
constexpr std::size_t kOverlapTests = 200;
constexpr std::size_t kCoarseTests = 40;
constexpr double kMinOverlap = 0.1;

struct Frame {
  std::vector<Eigen::Vector3d> sample;  // camera frame
  std::unique_ptr<VoxelMap> surface;    // camera frame
};

// The walk's range bias the fusion did not take off, as a field over the image shared by every frame: a quadratic
// in the ray's tangents (x/z, y/z). It is estimated with the poses, so that what a biased range makes frames
// disagree about is not turned into pose corrections.
constexpr int kBiasTerms = 6;
using BiasBasis = std::array<double, kBiasTerms>;
// A ray at or beyond 90 degrees from the axis (a fisheye's) has no tangents: the field is 0 there.
BiasBasis bias_basis(const Eigen::Vector3d& p) {
  if (!(p.z() > 1e-3 * p.norm())) return {};
  const double x = p.x() / p.z(), y = p.y() / p.z();
  return {1, x, y, x * x, x * y, y * y};
}
// A weak prior on the field's terms: 2 cm, to keep them determined where the walk does not tell them.
constexpr double kBiasSigma = 0.02;

// One point of frame i on frame j's surface, in the device poses' terms: the correction x = (turn, shift) acts as
// R = Exp(turn) R0, t = t0 + shift, so a = R0_i p, b = R0_j c, m = R0_j n and d = t0_i - t0_j are constants.
// With the field k, the point is a - k.fa ga (ga its ray's unit direction, fa the basis at it) and the surface point
// b - k.fb gb.
struct PlaneTerm {
  Eigen::Vector3d a, b, m, d, ga, gb;
  BiasBasis fa, fb;
};

// The point-to-plane distance, to first order in the corrections and the field: they are a few mm and tenths of a
// degree, where the second order is a few hundredths of a mm at 2 m. So the residual is linear, r0 + J.z with
// z = (x_i, x_j, k) and a constant row J: m.(a - b + d) + turn_i.(a x m) + shift_i.m - turn_j.(b x m) - shift_j.m
// - k.(fa m.ga - fb m.gb). The normal's own turn and the field's turn with the frame are of second order too.
// In units of kPointSigma.
using Vec18 = Eigen::Matrix<double, 18, 1>;
using Mat18 = Eigen::Matrix<double, 18, 18>;
struct Row {
  double r0;
  Vec18 J;
};
Row row_of(const PlaneTerm& t) {
  Row r;
  r.r0 = t.m.dot(t.a - t.b + t.d) / kPointSigma;
  r.J.segment<3>(0) = t.a.cross(t.m);
  r.J.segment<3>(3) = t.m;
  r.J.segment<3>(6) = -t.b.cross(t.m);
  r.J.segment<3>(9) = -t.m;
  const double ma = t.m.dot(t.ga), mb = t.m.dot(t.gb);
  for (int k = 0; k < kBiasTerms; ++k) r.J[12 + k] = -t.fa[k] * ma + t.fb[k] * mb;
  r.J /= kPointSigma;
  return r;
}

// One (frame, neighbour) pair's terms at fixed robust weights, as one block: the sum of w (r0 + J.z)^2 is
// |A z + c|^2 and a constant, with A and c from the eigen-decomposition of the sum of w J J^T. So a solve holds a
// few hundred blocks, not one per point (tens of thousands), and the Huber loss is applied by reweighting them.
class PairCost final : public ceres::SizedCostFunction<18, 6, 6, kBiasTerms> {
 public:
  PairCost(const Mat18& A, const Vec18& c) : A_(A), c_(c) {}
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    Vec18 z;
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 6; ++k) z[6 * b + k] = x[b][k];
    Eigen::Map<Vec18> residual(r);
    residual = A_ * z + c_;
    for (int b = 0; jac && b < 3; ++b) {
      if (!jac[b]) continue;
      Eigen::Map<Eigen::Matrix<double, 18, 6, Eigen::RowMajor>> block(jac[b]);
      block = A_.middleCols<6>(6 * b);
    }
    return true;
  }

 private:
  Mat18 A_;
  Vec18 c_;
};

struct BiasPrior {
  template <class T>
  bool operator()(const T* k, T* r) const {
    for (int t = 0; t < kBiasTerms; ++t) r[t] = k[t] / T(kBiasSigma);
    return true;
  }
};

struct Prior {
  double rot, trans;  // 1 / sigma
  template <class T>
  bool operator()(const T* x, T* r) const {
    for (int k = 0; k < 3; ++k) {
      r[k] = x[k] * T(rot);
      r[3 + k] = x[3 + k] * T(trans);
    }
    return true;
  }
};

using Correction = std::array<double, 6>;  // turn (axis-angle, rad), shift (m)

Eigen::Isometry3d adjusted(const Eigen::Isometry3d& device, const Correction& x) {
  const Eigen::Vector3d w(x[0], x[1], x[2]);
  Eigen::Isometry3d T = device;
  if (w.norm() > 0) T.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * device.linear();
  T.translation() += Eigen::Vector3d(x[3], x[4], x[5]);
  return T;
}

// Every frame in the camera frame: a spread sample of its points and its surface.
std::vector<Frame> load_frames(const DepthSequence& seq, const FusionOptions& fusion, std::size_t points, int threads) {
  const std::vector<float> norms = ray_norms(seq);
  const std::vector<float> bias = fusion.range_bias.empty() ? std::vector<float>{} : bias_table(seq, fusion.range_bias);
  const std::int64_t n = static_cast<std::int64_t>(seq.frames.size());
  std::vector<Frame> frames(seq.frames.size());
  std::vector<std::exception_ptr> errors(frames.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t i = 0; i < n; ++i) {
    try {
      thread_local DepthImage image;
      std::vector<Eigen::Vector3f> pts;
      seq.load(static_cast<std::size_t>(i), image);
      unproject_frame(seq, static_cast<std::size_t>(i), image, fusion, norms, bias, Eigen::Isometry3d::Identity(), pts);
      Frame& f = frames[static_cast<std::size_t>(i)];
      f.surface = std::make_unique<VoxelMap>(kSurfaceVoxel);
      f.surface->insert(pts, 1);
      // Every k-th pixel: spread over the image as the pixels are.
      const std::size_t step = std::max<std::size_t>(1, pts.size() / std::max<std::size_t>(1, points));
      for (std::size_t k = step / 2; k < pts.size(); k += step) f.sample.push_back(pts[k].cast<double>());
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return frames;
}

// A table of the range alone (RangeTable: a time-of-flight camera's wiggling error): not part of the alignment
// itself (always free, it traded against the frames' poses where a walk sees the robot from one side, and made
// right fits wrong; robot/README.md, step 10), only of its test afterwards, whose solution is taken when the
// table explains more of the frames' disagreement than table_share, or would move the map by more than
// table_moves.
constexpr int kRangeKnots = RangeTable::kKnots;
constexpr double kRangeStep = RangeTable::kStep;
// Its knots within 5 mm; its mean and its slope over the ranges its terms use held at zero (0.5 mm, 0.5 mm a
// metre): the field's offset holds the one, and a bias growing with the range is a scale error, which a walk around the cell cannot
// tell from every frame standing a little farther out.
constexpr double kTableSigma = 0.005, kTableMeanSigma = 0.0005, kTableSlopeSigma = 0.0005;
// The test solves every aligned frame's corrections densely (6 per frame): bounded, so that a long walk aligned
// frame by frame (align_frames: 0) does not pay seconds and hundreds of MB for it; beyond, it is not measured.
constexpr std::size_t kTestFrames = 200;

// Found at poses `at`: frame i's points on frame j's surface, as terms in the device poses `device`.
struct Match {
  std::size_t i, j;
  Row row;          // the term, in the device poses
  double distance;  // point to plane at `at`
  // For the test of a bias of the range: the knots of both points' ranges, and the plane's normal along each ray.
  RangeTable::Knot ka, kb;
  double ma = 0, mb = 0;
};

double field_at(const BiasBasis& k, const Eigen::Vector3d& p) {
  const BiasBasis f = bias_basis(p);
  double b = 0;
  for (int t = 0; t < kBiasTerms; ++t) b += k[t] * f[t];
  return b;
}

// The matches are found, and their distance measured, with the field estimated so far taken off both points.
void match_pair(const std::vector<Frame>& frames, const std::vector<Eigen::Isometry3d>& device,
                const std::vector<Eigen::Isometry3d>& at, const BiasBasis& field, std::size_t i, std::size_t j,
                std::size_t limit, std::vector<Match>& out) {
  // Eigen::Vector3d, not auto: an expression would outlive the temporaries it refers to.
  const auto unbiased = [&field](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return p - field_at(field, p) * p.normalized();
  };
  const Eigen::Isometry3d i_to_j = at[j].inverse() * at[i];
  const auto& sample = frames[i].sample;
  const std::size_t step = std::max<std::size_t>(1, sample.size() / std::max<std::size_t>(1, limit));
  for (std::size_t s = 0; s < sample.size(); s += step) {
    Eigen::Vector3d c, n;
    const Eigen::Vector3d q = i_to_j * unbiased(sample[s]);
    if (!frames[j].surface->plane_at(q, kGate, c, n)) continue;
    PlaneTerm t;
    t.a = device[i].linear() * sample[s];
    t.b = device[j].linear() * c;
    t.ga = device[i].linear() * sample[s].normalized();
    t.gb = device[j].linear() * c.normalized();
    t.fa = bias_basis(sample[s]);
    t.fb = bias_basis(c);
    t.m = device[j].linear() * n;
    t.d = device[i].translation() - device[j].translation();
    out.push_back({i, j, row_of(t), n.dot(q - unbiased(c)), RangeTable::knot(sample[s].norm()),
                   RangeTable::knot(c.norm()), t.m.dot(t.ga), t.m.dot(t.gb)});
  }
}

// For each frame, the frames that overlap it most at the device poses (optical axes within kMaxAxisAngleDeg).
std::vector<std::vector<std::size_t>> find_neighbours(const std::vector<Frame>& frames,
                                                      const std::vector<Eigen::Isometry3d>& device,
                                                      std::size_t keep, int threads) {
  const std::size_t n = frames.size();
  std::vector<std::vector<std::size_t>> out(n);
  const double min_dot = std::cos(kMaxAxisAngleDeg * M_PI / 180);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t si = 0; si < static_cast<std::int64_t>(n); ++si) {
    const std::size_t i = static_cast<std::size_t>(si);
    const auto overlap = [&](std::size_t j, std::size_t tests) {
      std::vector<Match> m;
      match_pair(frames, device, device, BiasBasis{}, i, j, tests, m);
      return m.size();
    };
    const auto by_overlap = [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    };
    // A few points tell most candidates apart (a long walk has many); the likeliest are then scored on more.
    std::vector<std::pair<std::size_t, std::size_t>> coarse, scored;  // (overlap, j)
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && device[i].linear().col(2).dot(device[j].linear().col(2)) >= min_dot)
        coarse.push_back({overlap(j, kCoarseTests), j});
    std::sort(coarse.begin(), coarse.end(), by_overlap);
    const std::size_t tested = std::min(kOverlapTests, frames[i].sample.size());
    for (std::size_t c = 0; c < std::min(2 * keep, coarse.size()) && coarse[c].first > 0; ++c) {
      const std::size_t o = overlap(coarse[c].second, kOverlapTests);
      if (static_cast<double>(o) >= kMinOverlap * tested) scored.push_back({o, coarse[c].second});
    }
    std::sort(scored.begin(), scored.end(), by_overlap);
    for (std::size_t k = 0; k < std::min(keep, scored.size()); ++k) out[i].push_back(scored[k].second);
  }
  return out;
}

std::vector<Match> match_all(const std::vector<Frame>& frames, const std::vector<Eigen::Isometry3d>& device,
                             const std::vector<Eigen::Isometry3d>& at, const BiasBasis& field,
                             const std::vector<std::vector<std::size_t>>& neighbours, int threads) {
  std::vector<std::vector<Match>> per(frames.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t si = 0; si < static_cast<std::int64_t>(frames.size()); ++si) {
    const std::size_t i = static_cast<std::size_t>(si);
    for (std::size_t j : neighbours[i]) match_pair(frames, device, at, field, i, j, frames[i].sample.size(), per[i]);
  }
  std::vector<Match> all;
  for (auto& p : per) all.insert(all.end(), p.begin(), p.end());
  return all;
}

// 1.4826 x the median of |d|: the standard deviation of normal noise, robust to the points off the surface.
double robust_spread(std::vector<double> d) {
  if (d.empty()) return 0;
  for (auto& x : d) x = std::abs(x);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return 1.4826 * d[d.size() / 2];
}

// Every frame's points on its own surface, the field taken off: the spread the frames' noise alone leaves, which
// the spread between neighbours is to be read against. A point is one of the tens its voxel's plane is fitted to,
// so this reads the noise a few percent low, which errs towards a larger disagreement.
double self_spread(const std::vector<Frame>& frames, const BiasBasis& field, int threads) {
  std::vector<std::vector<double>> per(frames.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t si = 0; si < static_cast<std::int64_t>(frames.size()); ++si) {
    const Frame& f = frames[static_cast<std::size_t>(si)];
    for (const auto& p : f.sample) {
      const Eigen::Vector3d q = p - field_at(field, p) * p.normalized();
      Eigen::Vector3d c, n;
      if (!f.surface->plane_at(q, kGate, c, n)) continue;
      per[static_cast<std::size_t>(si)].push_back(n.dot(q - (c - field_at(field, c) * c.normalized())));
    }
  }
  std::vector<double> d;
  for (const auto& v : per) d.insert(d.end(), v.begin(), v.end());
  return robust_spread(std::move(d));
}

double robust_spread(const std::vector<Match>& matches) {
  std::vector<double> d;
  d.reserve(matches.size());
  for (const auto& m : matches) d.push_back(m.distance);
  return robust_spread(std::move(d));
}

// The weight Huber's loss gives a residual (in units of kPointSigma) when it is minimised by reweighting.
double huber_weight(double r) { return std::abs(r) <= kHuber ? 1.0 : kHuber / std::abs(r); }

void solve(const std::vector<Match>& matches, const JointAlignOptions& o, int threads, std::vector<Correction>& x,
           BiasBasis& k) {
  // The matches come frame by frame, neighbour by neighbour: a pair's are consecutive.
  std::vector<std::size_t> starts;
  for (std::size_t m = 0; m < matches.size(); ++m) {
    if (m == 0 || matches[m].i != matches[m - 1].i || matches[m].j != matches[m - 1].j) starts.push_back(m);
  }
  starts.push_back(matches.size());
  const std::size_t pairs = starts.size() - 1;
  const Prior prior{1.0 / (o.sigma_rotation_deg * M_PI / 180), 1.0 / o.sigma_translation};
  for (int it = 0; it < kIterations; ++it) {
    std::vector<Mat18> A(pairs);
    std::vector<Vec18> c(pairs);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
    for (std::int64_t sp = 0; sp < static_cast<std::int64_t>(pairs); ++sp) {
      const std::size_t p = static_cast<std::size_t>(sp);
      const Match& first = matches[starts[p]];
      Vec18 z;
      for (int t = 0; t < 6; ++t) {
        z[t] = x[first.i][t];
        z[6 + t] = x[first.j][t];
        z[12 + t] = k[t];
      }
      Mat18 H = Mat18::Zero();
      Vec18 g = Vec18::Zero();
      for (std::size_t m = starts[p]; m < starts[p + 1]; ++m) {
        const Row& r = matches[m].row;
        const double w = huber_weight(r.r0 + r.J.dot(z));
        H.selfadjointView<Eigen::Lower>().rankUpdate(r.J, w);
        g += w * r.r0 * r.J;
      }
      H = H.selfadjointView<Eigen::Lower>();
      const Eigen::SelfAdjointEigenSolver<Mat18> es(H);
      const double floor = 1e-12 * std::max(1e-300, es.eigenvalues().maxCoeff());
      A[p].setZero();
      c[p].setZero();
      for (int e = 0; e < 18; ++e) {
        const double l = es.eigenvalues()[e];
        if (!(l > floor)) continue;
        A[p].row(e) = std::sqrt(l) * es.eigenvectors().col(e).transpose();
        c[p][e] = es.eigenvectors().col(e).dot(g) / std::sqrt(l);
      }
    }
    ceres::Problem problem;
    for (auto& xi : x)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Prior, 6, 6>(new Prior(prior)), nullptr, xi.data());
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<BiasPrior, kBiasTerms, kBiasTerms>(new BiasPrior),
                             nullptr, k.data());
    for (std::size_t p = 0; p < pairs; ++p) {
      const Match& first = matches[starts[p]];
      problem.AddResidualBlock(new PairCost(A[p], c[p]), nullptr, x[first.i].data(), x[first.j].data(), k.data());
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.max_num_iterations = 5;  // a linear problem: the first step is all but the solution
    so.num_threads = threads;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
  }
}

// The test: the alignment's last matches solved once more, at its solution's Huber weights, with a table of the
// range let free beside the corrections and the field (one linear solve of the same terms, to first order as the
// alignment's own): the robust spread of the residuals that leaves, and of those it started from (m), and the
// solution (every frame's correction, the field's terms, the table's knots).
struct TableTest {
  double after = -1, before = -1;
  Eigen::VectorXd solution;
  double correlation = 1;   // table_field_correlation
  std::vector<double> use;  // per knot, the terms' weight on it (0: no term's range near it)
};

// The solution's table with its knots no term used filled from those that were: the end ones' values carried
// outwards (a range beyond the terms' keeps the nearest correction, not none), a gap's linear across it.
RangeTable filled_table(const Eigen::VectorXd& knots, const std::vector<double>& use) {
  RangeTable t;
  t.bias.assign(knots.data(), knots.data() + knots.size());
  std::vector<int> used;
  for (int k = 0; k < static_cast<int>(use.size()); ++k)
    if (use[k] > 0) used.push_back(k);
  if (used.empty()) return t;
  for (int k = 0; k < static_cast<int>(t.bias.size()); ++k) {
    const auto above = std::lower_bound(used.begin(), used.end(), k);
    if (above != used.end() && *above == k) continue;
    if (above == used.begin()) t.bias[k] = t.bias[used.front()];
    else if (above == used.end()) t.bias[k] = t.bias[used.back()];
    else {
      const int lo = *(above - 1), hi = *above;
      t.bias[k] = t.bias[lo] + (t.bias[hi] - t.bias[lo]) * (k - lo) / double(hi - lo);
    }
  }
  return t;
}

// How well the terms tell the table from the field over the image: the largest canonical correlation of the
// knots the terms use with the field's terms, in the solve's covariance (the inverse of its normal matrix). Near 1
// one holds what the other would: a walk that keeps one distance and one height sees each range at one row of
// the image, and the table's bend then trades against the field's terms in the rows (a circle of frames 2.2 m
// about two boxes: 0.96, its map 1.9 mm worse with the table; the corpus walks 0.70-0.92).
double table_field_correlation(const Eigen::LDLT<Eigen::MatrixXd>& normal, const std::vector<double>& use,
                               Eigen::Index field, Eigen::Index table) {
  std::vector<Eigen::Index> knots, fields;
  for (int t = 0; t < kRangeKnots; ++t)
    if (use[t] > 0) knots.push_back(table + t);
  for (int t = 0; t < kBiasTerms; ++t) fields.push_back(field + t);
  const Eigen::Index u = static_cast<Eigen::Index>(knots.size()), f = kBiasTerms;
  if (u == 0) return 1;
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(normal.rows(), u + f);
  for (Eigen::Index a = 0; a < u; ++a) unit(knots[a], a) = 1;
  for (Eigen::Index b = 0; b < f; ++b) unit(fields[b], u + b) = 1;
  const Eigen::MatrixXd columns = normal.solve(unit);  // the covariance's columns of the knots and the field
  Eigen::MatrixXd C(u + f, u + f);
  for (Eigen::Index a = 0; a < u + f; ++a) C.row(a) = columns.row(a < u ? knots[a] : fields[a - u]);
  const auto inverse_root = [](const Eigen::MatrixXd& M) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    const Eigen::VectorXd l = es.eigenvalues().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    return Eigen::MatrixXd(es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose());
  };
  const Eigen::MatrixXd M = inverse_root(C.topLeftCorner(u, u)) * C.topRightCorner(u, f) *
                            inverse_root(C.bottomRightCorner(f, f));
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()[0];
}
TableTest spread_with_range_table(const std::vector<Match>& matches, const JointAlignOptions& o,
                                                  const std::vector<Correction>& x, const BiasBasis& k, std::size_t n) {
  const Eigen::Index field = static_cast<Eigen::Index>(6 * n), table = field + kBiasTerms;
  const Eigen::Index dims = table + kRangeKnots;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(dims);
  for (std::size_t i = 0; i < n; ++i)
    for (int t = 0; t < 6; ++t) z[static_cast<Eigen::Index>(6 * i) + t] = x[i][t];
  for (int t = 0; t < kBiasTerms; ++t) z[field + t] = k[t];
  // One term's row over every unknown, as (index, value) pairs: the alignment's row and the table's entries.
  std::vector<std::pair<Eigen::Index, double>> row;
  const auto row_of_match = [&](const Match& m) {
    row.clear();
    for (int t = 0; t < 6; ++t) {
      row.push_back({static_cast<Eigen::Index>(6 * m.i) + t, m.row.J[t]});
      row.push_back({static_cast<Eigen::Index>(6 * m.j) + t, m.row.J[6 + t]});
    }
    for (int t = 0; t < kBiasTerms; ++t) row.push_back({field + t, m.row.J[12 + t]});
    const double a = m.ma / kPointSigma, b = m.mb / kPointSigma;
    row.push_back({table + m.ka.k, -(1 - m.ka.w) * a});
    row.push_back({table + m.ka.k + 1, -m.ka.w * a});
    row.push_back({table + m.kb.k, (1 - m.kb.w) * b});
    row.push_back({table + m.kb.k + 1, m.kb.w * b});
  };
  const auto residual = [&](const Match& m, const Eigen::VectorXd& at) {
    row_of_match(m);
    double r = m.row.r0;
    for (const auto& [c, v] : row) r += v * at[c];
    return r;
  };
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dims, dims);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(dims);
  std::vector<double> before;
  for (const Match& m : matches) {
    const double r = residual(m, z), w = huber_weight(r);
    before.push_back(r * kPointSigma);
    for (const auto& [c1, v1] : row) {
      g[c1] += w * r * v1;
      for (const auto& [c2, v2] : row) H(c1, c2) += w * v1 * v2;
    }
  }
  // The alignment's priors, and the table's.
  const double rot = 1.0 / (o.sigma_rotation_deg * M_PI / 180), shift = 1.0 / o.sigma_translation;
  const auto prior = [&](const Eigen::VectorXd& a, double weight) {  // the residual weight * a.z
    H += weight * weight * a * a.transpose();
    g += weight * weight * a * a.dot(z);
  };
  for (Eigen::Index c = 0; c < dims; ++c) {
    const double weight = c >= table ? 1 / kTableSigma : c >= field ? 1 / kBiasSigma : (c % 6 < 3 ? rot : shift);
    H(c, c) += weight * weight;
    g[c] += weight * weight * z[c];
  }
  // The table's mean and slope over the ranges the terms use, each knot weighted by its share of them: a knot no
  // term uses would otherwise hold the mean for the others, and the field's offset then traded against those
  // (9 mm on a wall cell, the robot 6.5 mm off; robot/README.md, step 10).
  std::vector<double> use(kRangeKnots, 0.0);
  for (const Match& m : matches) {
    use[m.ka.k] += 1 - m.ka.w;
    use[m.ka.k + 1] += m.ka.w;
    use[m.kb.k] += 1 - m.kb.w;
    use[m.kb.k + 1] += m.kb.w;
  }
  double total = 0, centre = 0;
  for (int t = 0; t < kRangeKnots; ++t) {
    total += use[t];
    centre += use[t] * t * kRangeStep;
  }
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dims), slope = Eigen::VectorXd::Zero(dims);
  if (total > 0) {
    centre /= total;
    double spread = 0;
    for (int t = 0; t < kRangeKnots; ++t) spread += use[t] / total * std::pow(t * kRangeStep - centre, 2);
    for (int t = 0; t < kRangeKnots; ++t) {
      mean[table + t] = use[t] / total;
      if (spread > 0) slope[table + t] = use[t] / total * (t * kRangeStep - centre) / spread;
    }
  }
  prior(mean, 1 / kTableMeanSigma);
  prior(slope, 1 / kTableSlopeSigma);
  TableTest out;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(H);
  out.solution = z - ldlt.solve(g);
  out.correlation = table_field_correlation(ldlt, use, field, table);
  out.use = use;
  std::vector<double> after;
  for (const Match& m : matches) after.push_back(residual(m, out.solution) * kPointSigma);
  out.after = robust_spread(std::move(after));
  out.before = robust_spread(std::move(before));
  return out;
}

// The test's solution as the alignment's own terms: every frame's correction, the field, the table (its unused
// knots filled).
struct TableSolution {
  std::vector<Correction> x;
  BiasBasis k{};
  RangeTable table;
};
TableSolution table_solution(const TableTest& t, std::size_t n) {
  TableSolution out;
  out.x.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 6; ++c) out.x[i][c] = t.solution[static_cast<Eigen::Index>(6 * i) + c];
  const Eigen::Index field = static_cast<Eigen::Index>(6 * n);
  for (int c = 0; c < kBiasTerms; ++c) out.k[c] = t.solution[field + c];
  out.table = filled_table(t.solution.tail(kRangeKnots), t.use);
  return out;
}

// How far the test's solution puts every aligned frame's sampled points from where the alignment's own puts them:
// RMS over the points (m). The share compares how well the two explain the frames' disagreement; this, what the
// choice between them does to the map. A range scale error on a walk that sees the robot from one side is
// explained about as well by either (share 0.03-0.09 on the corpus bench's walls at 0.7%), but the two place the
// map 5.4-9.7 mm apart, and only the table's is right (robot/README.md, step 10).
double table_moves_map(const std::vector<Frame>& frames, const std::vector<Eigen::Isometry3d>& device,
                       const std::vector<Correction>& x, const BiasBasis& k, const TableSolution& with) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Isometry3d own = adjusted(device[i], x[i]), other = adjusted(device[i], with.x[i]);
    for (const auto& p : frames[i].sample) {
      const Eigen::Vector3d g = p.normalized(), q = p - field_at(with.k, p) * g;
      sum += (other * (q - with.table.at(q.norm()) * g) - own * (p - field_at(k, p) * g)).squaredNorm();
      ++count;
    }
  }
  return count == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(count));
}

// Per pixel, the field's bias along its ray (rays at or beyond 90 degrees from the axis: 0).
std::vector<float> field_per_pixel(const DepthSequence& seq, const BiasBasis& k) {
  std::vector<float> out(seq.rays.size(), 0.0f);
  for (std::size_t px = 0; px < seq.rays.size(); ++px) {
    const Eigen::Vector3d ray = seq.rays[px].cast<double>();
    if (ray.z() > 0) out[px] = static_cast<float>(field_at(k, ray));
  }
  return out;
}

JointAlignResult align_every_frame(const DepthSequence& seq, const FusionOptions& fusion, const JointAlignOptions& o,
                                   int threads) {
  const std::size_t n = seq.frames.size();
  std::vector<Eigen::Isometry3d> device(n);
  for (std::size_t i = 0; i < n; ++i) device[i] = seq.frames[i].camera_to_world;
  const std::vector<Frame> frames = load_frames(seq, fusion, o.points, threads);
  const auto neighbours = find_neighbours(frames, device, o.neighbours, threads);

  JointAlignResult r;
  std::vector<bool> linked(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    r.links += neighbours[i].size();
    for (std::size_t j : neighbours[i]) linked[i] = linked[j] = true;
  }
  r.unlinked = static_cast<std::size_t>(std::count(linked.begin(), linked.end(), false));

  std::vector<Correction> x(n, Correction{});
  BiasBasis k{};
  r.poses = device;
  for (int round = 0; round < kRounds; ++round) {
    const std::vector<Match> matches = match_all(frames, device, r.poses, k, neighbours, threads);
    if (round == 0) r.residual_before = robust_spread(matches);
    r.terms = matches.size();
    solve(matches, o, threads, x, k);
    for (std::size_t i = 0; i < n; ++i) r.poses[i] = adjusted(device[i], x[i]);
  }
  r.range_bias_centre = k[0];
  const std::vector<Match> last = match_all(frames, device, r.poses, k, neighbours, threads);
  r.residual_after = robust_spread(last);
  r.residual_self = self_spread(frames, k, threads);
  if (n <= kTestFrames) {
    const TableTest t = spread_with_range_table(last, o, x, k, n);
    r.residual_after_table = t.after;
    r.residual_linear = t.before;
    // What the frames' noise explains is taken out of both: the share is of the disagreement beyond it.
    const double linear = std::pow(beyond_noise(t.before, r.residual_self), 2);
    r.range_share =
        linear > 0 ? std::clamp(1 - std::pow(beyond_noise(t.after, r.residual_self), 2) / linear, 0.0, 1.0) : 0.0;
    r.table_correlation = t.correlation;
    TableSolution solved = table_solution(t, n);
    r.table_moves = table_moves_map(frames, device, x, k, solved);
    if ((r.range_share > o.table_share || r.table_moves > o.table_moves) && t.correlation < o.table_correlation) {
      // The solution with the table: its corrections and field replace the alignment's, and the table goes on.
      x = std::move(solved.x);
      k = solved.k;
      r.range_table = std::move(solved.table);
      for (std::size_t i = 0; i < n; ++i) r.poses[i] = adjusted(device[i], x[i]);
      r.range_bias_centre = k[0];
      // What the frames disagree about now, measured again as before it: the frames loaded with the table taken
      // off, matched afresh at the new poses (the linear solve's own leftover, on the matches it was solved from
      // with 13 more unknowns, errs low). Their own noise is the one measured before: a smooth bias of the range
      // moves a frame's points along its rays together.
      FusionOptions with = fusion;
      with.range_table.add(r.range_table);
      const std::vector<Frame> again = load_frames(seq, with, o.points, threads);
      r.residual_before_table = r.residual_after;
      r.residual_after = robust_spread(match_all(again, device, r.poses, k, neighbours, threads));
    }
  }
  r.range_bias = field_per_pixel(seq, k);
  for (std::size_t i = 0; i < n; ++i) {
    r.translation.push_back(Eigen::Vector3d(x[i][3], x[i][4], x[i][5]).norm());
    r.angle.push_back(Eigen::Vector3d(x[i][0], x[i][1], x[i][2]).norm() * 180.0 / M_PI);
  }
  r.aligned = n;
  return r;
}

// At most `limit` of n frames, spread evenly from the first to the last (limit 0: all).
std::vector<std::size_t> spread(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> out;
  if (limit == 0 || limit >= n) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
  } else if (limit == 1) {
    out.push_back(n / 2);
  } else {
    for (std::size_t k = 0; k < limit; ++k) out.push_back((k * (n - 1) + (limit - 1) / 2) / (limit - 1));
  }
  return out;
}

}  // namespace

double beyond_noise(double spread, double self) { return std::sqrt(std::max(0.0, spread * spread - self * self)); }

JointAlignResult joint_align(const DepthSequence& seq, const FusionOptions& fusion, const JointAlignOptions& o,
                             int threads) {
  threads = std::max(1, threads);
  const std::vector<std::size_t> chosen = spread(seq.frames.size(), o.frames);
  if (chosen.size() == seq.frames.size()) return align_every_frame(seq, fusion, o, threads);
  DepthSequence some = seq;
  some.frames.clear();
  for (std::size_t i : chosen) some.frames.push_back(seq.frames[i]);
  some.load = [&seq, &chosen](std::size_t i, DepthImage& out) { seq.load(chosen.at(i), out); };
  JointAlignResult a = align_every_frame(some, fusion, o, threads);
  JointAlignResult r = a;
  r.poses.clear();
  for (const auto& f : seq.frames) r.poses.push_back(f.camera_to_world);
  r.translation.assign(seq.frames.size(), 0.0);
  r.angle.assign(seq.frames.size(), 0.0);
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    r.poses[chosen[k]] = a.poses[k];
    r.translation[chosen[k]] = a.translation[k];
    r.angle[chosen[k]] = a.angle[k];
  }
  return r;
}

}  // namespace cellmap::mapping
