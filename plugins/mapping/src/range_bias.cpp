#include "range_bias.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <tuple>

#include "cellmap/error.hpp"
#include "depth_fusion.hpp"

namespace cellmap::mapping {

std::vector<Eigen::Vector2f> ray_angles(const DepthSequence& seq) {
  // The optical axis is the camera frame's z (a ray table's frame); the field of view need not be centred on it
  // (HoloLens 2's long-throw rays average 4.6 deg off it). Some tables look along -z.
  double zsum = 0;
  for (const auto& r : seq.rays) zsum += r.z();
  const double sign = zsum < 0 ? -1.0 : 1.0;
  std::vector<Eigen::Vector2f> uv(seq.rays.size(), Eigen::Vector2f::Zero());
  double widest = 0;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    const Eigen::Vector3d d = seq.rays[i].cast<double>();
    const double n = d.norm(), across = std::hypot(d.x(), d.y());
    if (n == 0) continue;
    const double a = std::acos(std::clamp(sign * d.z() / n, -1.0, 1.0));
    if (across > 0) uv[i] = Eigen::Vector2f(static_cast<float>(a * d.x() / across), static_cast<float>(a * d.y() / across));
    widest = std::max(widest, a);
  }
  if (widest > 0)
    for (auto& p : uv) p /= static_cast<float>(widest);
  return uv;
}

std::vector<float> bias_table(const DepthSequence& seq, const std::vector<float>& bias) {
  std::vector<float> t(seq.rays.size(), 0.0f);
  for (std::size_t i = 0; i < t.size() && i < bias.size(); ++i) {
    const float n = seq.rays[i].norm();
    if (n > 0) t[i] = bias[i] / n;
  }
  return t;
}

const char* field_term_name(std::size_t k) {
  static const char* const names[kFieldTerms] = {"1", "u", "v", "u2", "uv", "v2", "u3", "u2v", "uv2", "v3"};
  return k < kFieldTerms ? names[k] : "?";
}

std::array<double, kFieldTerms> field_basis(double u, double v) {
  return {1.0, u, v, u * u, u * v, v * v, u * u * u, u * u * v, u * v * v, v * v * v};
}

namespace {

}  // namespace

double BiasField::at(double u, double v) const {
  const auto f = field_basis(u, v);
  double b = 0;
  for (std::size_t k = 0; k < kFieldTerms; ++k) b += terms[k] * f[k];
  return b;
}

double BiasField::sigma_at(double u, double v) const {
  const auto f = field_basis(u, v);
  const Eigen::Map<const Eigen::Matrix<double, kFieldTerms, 1>> x(f.data());
  return std::sqrt(std::max(0.0, x.dot(covariance * x)));
}

std::vector<float> BiasField::per_pixel(const DepthSequence& seq) const {
  const std::vector<Eigen::Vector2f> uv = ray_angles(seq);
  std::vector<float> b(uv.size(), 0.0f);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (seq.rays[i].squaredNorm() > 0) b[i] = static_cast<float>(at(uv[i].x(), uv[i].y()));
  return b;
}

BiasField radial_field(const RangeBias& bias) {
  BiasField f;
  f.terms[0] = bias.offset;
  f.terms[3] = f.terms[5] = bias.edge;
  return f;
}


namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr std::size_t K = kFieldTerms;
using VecK = Eigen::Matrix<double, K, 1>;
using MatK = Eigen::Matrix<double, K, K>;

// What a step found that stops the calibration: why (one clause) and what to do.
struct Refused {
  std::string reason, advice;
};
const char* const kOff = "set calibrate_range: off and give range_offset and range_edge";

// One floor-candidate pixel, reduced to what the height model needs.
struct Sample {
  float origin_up;     // up . sensor origin
  float ray_up;        // up . unit ray direction (world)
  float range;         // measured range, m
  float u, v;          // the ray's angles (ray_angles)
  float x, y;          // the ray's slopes across `up` (e1.d / up.d, e2.d / up.d): where it meets a level floor
  std::uint32_t frame;
  std::uint8_t cell;   // image cell, of 8 x 8: row * 8 + column
  float height() const { return origin_up + range * ray_up; }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// A long walk keeps at least this many samples in every frame, so that each frame can carry its own floor plane.
constexpr std::size_t kPerFrame = 300;
// Floor pixels the fit needs in all.
constexpr std::size_t kNeeded = 2000;
// The recording is cut into this many stretches of consecutive frames for the jackknife.
constexpr std::size_t kGroups = 16;
// The misfit test's image cells per side and range bands.
constexpr int kCells = 8;
constexpr double kBandEdges[] = {1.75, 2.5};
constexpr std::size_t kBands = 3;

struct Axes {
  Vec3 up, e1, e2;  // e1, e2: across `up`
};

// The pixels that look down at a point below `top` (1 m below the headset), each frame's on a grid, in frame order.
std::vector<std::vector<Sample>> candidates(const DepthSequence& seq, const FloorCalibrationOptions& o, const Axes& ax,
                                            double top, int threads) {
  const std::size_t frames = seq.frames.size();
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  const std::vector<Eigen::Vector2f> uv = ray_angles(seq);
  const std::vector<float> norms = ray_norms(seq);
  // About three candidates per sample the fit may use (most pixels are not floor), but never fewer than
  // kPerFrame per frame.
  const double want = 3.0 * static_cast<double>(std::max(o.max_samples, kPerFrame * frames));
  const int coarsest = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(px) / (8.0 * kPerFrame))));
  const int s = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(px) * frames / want))), 1, coarsest);
  std::vector<std::vector<Sample>> per_frame(frames);
  std::vector<std::exception_ptr> errors(frames);
  const std::int64_t nf = static_cast<std::int64_t>(frames);
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 1)
  for (std::int64_t k = 0; k < nf; ++k) {
    const std::size_t f = static_cast<std::size_t>(k);
    try {
      thread_local DepthImage im;
      seq.load(f, im);
      if (im.depth.size() != px)
        throw Error(fmt::format("{}: {} depth pixels, expected {}x{}", seq.frames[f].source, im.depth.size(),
                                seq.width, seq.height));
      const Eigen::Isometry3d& pose = seq.frames[f].camera_to_world;
      const float ou = static_cast<float>(ax.up.dot(pose.translation()));
      auto& out = per_frame[f];
      out.reserve(static_cast<std::size_t>(seq.width / s + 1) * static_cast<std::size_t>(seq.height / s + 1) / 2);
      for (int v = (static_cast<int>(f) % s); v < seq.height; v += s)
        for (int u = 0; u < seq.width; u += s) {
          const std::size_t i = static_cast<std::size_t>(v) * seq.width + u;
          if (im.depth[i] == 0 || norms[i] == 0) continue;
          const double range = im.depth[i] * seq.depth_scale * norms[i];
          if (range < o.min_range || range > o.max_range) continue;
          const Vec3 d = pose.linear() * (seq.rays[i].cast<double>() / norms[i]);
          const double du = ax.up.dot(d);
          if (du > -0.05) continue;  // a floor below is seen looking down
          if (ou + range * du >= top) continue;
          const auto cell = static_cast<std::uint8_t>((v * kCells / seq.height) * kCells + u * kCells / seq.width);
          out.push_back({ou, static_cast<float>(du), static_cast<float>(range), uv[i].x(), uv[i].y(),
                         static_cast<float>(ax.e1.dot(d) / du), static_cast<float>(ax.e2.dot(d) / du),
                         static_cast<std::uint32_t>(f), cell});
        }
    } catch (...) {
      errors[f] = std::current_exception();
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return per_frame;
}

struct Band {
  double height = 0;             // m along up, before the correction
  std::vector<Sample> samples;   // within the gate of it, thinned to the budget, in frame order
};

// The floor: the 3 cm band with the most pixels below `top` (1 m below the headset).
Band floor_band(const std::vector<std::vector<Sample>>& per_frame, const FloorCalibrationOptions& o, const Axes& ax,
                double head, double top) {
  const double bin = 0.01;
  double lowest = top;
  for (const auto& v : per_frame)
    for (const auto& p : v) lowest = std::min(lowest, static_cast<double>(p.height()));
  // The ranges are capped by max_range, so the band spans at most a few hundred bins.
  std::vector<std::size_t> hist(static_cast<std::size_t>(std::floor((top - lowest) / bin)) + 3, 0);
  for (const auto& v : per_frame)
    for (const auto& p : v)
      if (p.height() < top) ++hist[static_cast<std::size_t>((p.height() - lowest) / bin)];
  std::size_t best = 0, best_count = 0;
  for (std::size_t b = 0; b + 2 < hist.size(); ++b) {
    const std::size_t c = hist[b] + hist[b + 1] + hist[b + 2];
    if (c > best_count) best_count = c, best = b;
  }
  if (best_count < kNeeded)
    throw Refused{fmt::format("no floor seen: {} pixels lie in the densest 3 cm band more than 1 m below the headset "
                              "(median height {:.2f} m along up [{}, {}, {}]), {} needed",
                              best_count, head, ax.up.x(), ax.up.y(), ax.up.z(), kNeeded),
                  fmt::format("check `up` and that the walk looks at the floor within max_range, or {}", kOff)};
  Band band;
  band.height = lowest + (best + 1.5) * bin;
  auto& floor = band.samples;
  floor.reserve(best_count + best_count / 2);
  for (const auto& v : per_frame)
    for (const auto& p : v)
      if (std::abs(p.height() - band.height) < o.gate) floor.push_back(p);
  const std::size_t budget = std::max(o.max_samples, kPerFrame * per_frame.size());
  if (floor.size() > budget) {
    // Every k-th, so each frame keeps its share.
    const double step = static_cast<double>(floor.size()) / budget;
    std::vector<Sample> thin;
    thin.reserve(budget);
    for (std::size_t k = 0; k < budget; ++k) thin.push_back(floor[static_cast<std::size_t>(k * step)]);
    floor.swap(thin);
  }
  return band;
}

// The field's normal equations with every frame's plane eliminated, summed per stretch of frames.
struct Normal {
  std::vector<MatK> group_AtA;
  std::vector<VecK> group_Atb;
  MatK AtA = MatK::Zero();
  VecK Atb = VecK::Zero();
};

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

// One degree's field: the terms, each stretch of frames' leave-one-out terms, and how well the walk tells it.
struct Solution {
  int degree = 0;
  VecK theta = VecK::Zero();
  std::vector<VecK> jack;          // delete-a-group jackknife: the terms without stretch g
  MatK covariance = MatK::Zero();  // jackknife, of theta
  std::pair<VecK, double> weakest{VecK::Zero(), 0.0};  // the field's least determined component, its RMS sigma
};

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

// The fields of every degree, the one used and how far the next degree would move it.
struct Solutions {
  std::vector<Solution> by_degree;  // degrees 1, 2, 3
  std::size_t chosen = 0;           // index of the degree used: the highest whose weakest component is within the limit
  double change = 0, change_sigma = 0;  // m RMS over the image: the next degree's field less the chosen, its sigma
  std::size_t stretches = 0;
  const Solution& used() const { return by_degree[chosen]; }
};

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

// The mean of basis * basis^T over the rays of the image.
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

// A component of the field as its chief terms (those at least a quarter of the largest; coefficients of a field
// of RMS 1 over the image): "+0.71 1 -0.62 v +0.30 v2 (± 9.1 mm RMS)".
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

// The fit's result: the field's terms, every frame's floor plane, and the normal equations per stretch of frames.
struct Fit {
  VecK theta = VecK::Zero();
  Solutions solution;
  std::vector<std::size_t> starts;            // samples of run j (one frame): [starts[j], starts[j + 1])
  std::vector<Eigen::Vector2d> centre;        // run j's mean slopes, the origin of its plane
  std::vector<Vec3> plane;                    // run j's floor: level at the centre, slope per x and y
  std::vector<char> fits;                     // run j carried a plane
  std::vector<Mat3> M;                        // run j's plane's normal equations, coupling to the terms, rhs
  std::vector<Eigen::Matrix<double, 3, K>> C;
  std::vector<Vec3> wb;
  Normal normal;
  std::size_t used = 0, frames_seen = 0;
  double sigma = 0;                           // 1.4826 x the median absolute residual
  std::uint32_t frame_of(std::size_t j, const std::vector<Sample>& s) const { return s[starts[j]].frame; }
};

double rhs(const Sample& p) { return p.origin_up + double(p.range) * p.ray_up; }
VecK terms(const Sample& p) {
  const auto f = field_basis(p.u, p.v);
  return Eigen::Map<const VecK>(f.data()) * double(p.ray_up);
}
Vec3 across(const Sample& p, const Eigen::Vector2d& centre) { return Vec3(1.0, p.x - centre.x(), p.y - centre.y()); }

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
      gate = std::max(3.0 * fit_.sigma, 0.003);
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
    fit_.fits[j] = count >= 50 && M.determinant() > 1e-12 * std::pow(double(count), 3);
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

// Corrected height = origin_up + (range - field(u, v)) * ray_up = level_k + tx_k x + ty_k y, with x, y the
// ray's slopes across `up`.
// - One floor plane per frame: the reported poses jitter and drift (millimetres in height, a tenth of a degree in
//   tilt, several millimetres two metres out) as much as the bias moves the floor, and one plane for all frames
//   let that drift into the estimate. The field then comes from how each frame's floor bends away from a
//   plane across its rays, which no pose error can mimic.
// - The slopes, not the points: a point across `up` is origin + (height - origin_up) * slope, so a tilted floor is
//   linear in them, and they carry no range noise. The noisy points' own coordinates put the noise on both sides
//   of the fit and biased the offset by 1.1 mm.
// - Each frame's plane is eliminated (Schur complement), leaving a 10x10 system. Pixels beyond 3 robust sigmas
//   (objects on the floor, flying pixels) leave the next of at most 8 solves.
Fit fit_floor(const std::vector<Sample>& floor, double level0, std::size_t frames, const MatK& gram, double gate,
              double term_sigma, int threads) {
  return FloorFitter(floor, level0, frames, threads).run(gram, gate, term_sigma);
}

// The model's misfit: what the fitted floor leaves, along the ray, per image cell and range band, as the median
// over every frame's floor pixels within `gate` of its plane (objects on the floor and flying pixels are few in a
// cell). A bias of the model's form leaves noise there; one of another form (varying with range, or faster across
// the image than a cubic) leaves its remainder. Cells with under 100 pixels or 3 frames are not judged.
std::pair<double, std::string> misfit(const Fit& fit, const std::vector<Sample>& floor, double gate) {
  std::vector<std::vector<float>> off(kCells * kCells * kBands);
  std::vector<std::vector<std::uint32_t>> seen(off.size());
  for (std::size_t j = 0; j + 1 < fit.starts.size(); ++j) {
    if (!fit.fits[j]) continue;
    for (std::size_t k = fit.starts[j]; k < fit.starts[j + 1]; ++k) {
      const Sample& p = floor[k];
      const double e = rhs(p) - terms(p).dot(fit.theta) - across(p, fit.centre[j]).dot(fit.plane[j]);
      if (!(std::abs(e) <= gate)) continue;
      const std::size_t band = std::upper_bound(std::begin(kBandEdges), std::end(kBandEdges), p.range) -
                               std::begin(kBandEdges);
      const std::size_t b = p.cell * kBands + band;
      off[b].push_back(static_cast<float>(e / p.ray_up));  // a range too long by d puts the floor d * ray_up lower
      if (seen[b].empty() || seen[b].back() != p.frame) seen[b].push_back(p.frame);
    }
  }
  double worst = 0;
  std::string where = "none";
  for (std::size_t b = 0; b < off.size(); ++b) {
    if (off[b].size() < 100 || seen[b].size() < 3) continue;
    auto& v = off[b];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    const double m = v[v.size() / 2];
    if (std::abs(m) <= std::abs(worst)) continue;
    worst = m;
    const std::size_t cell = b / kBands, band = b % kBands;
    const double lo = band == 0 ? 1.0 : kBandEdges[band - 1];
    where = fmt::format("image cell row {} column {} (of {}), ranges {:.2f}{} m", cell / kCells + 1, cell % kCells + 1,
                        kCells, lo, band + 1 < kBands ? fmt::format("-{:.2f}", kBandEdges[band]) : std::string("+"));
  }
  return {worst, where};
}

// Each frame's height error: its floor where the ray points straight down (slopes 0; a turn about the camera
// moves that point sideways only), against a plane through all frames' such points (a floor may slope; that is
// not the poses' error). Frames beyond 5 robust sigmas of the rest (a step, a ramp, a misread floor) keep
// their pose (0).
std::vector<double> height_errors(const DepthSequence& seq, const Fit& fit, const std::vector<Sample>& floor,
                                  const Axes& ax) {
  std::vector<std::size_t> frame;
  std::vector<Vec3> at;
  std::vector<double> below;
  Mat3 N = Mat3::Zero();
  Vec3 r = Vec3::Zero();
  for (std::size_t j = 0; j + 1 < fit.starts.size(); ++j) {
    if (!fit.fits[j]) continue;
    frame.push_back(fit.frame_of(j, floor));
    const Eigen::Vector3d t = seq.frames[frame.back()].camera_to_world.translation();
    at.emplace_back(1.0, ax.e1.dot(t), ax.e2.dot(t));
    const Vec3& p = fit.plane[j];
    below.push_back(p[0] - p[1] * fit.centre[j].x() - p[2] * fit.centre[j].y());
    N += at.back() * at.back().transpose();
    r += at.back() * below.back();
  }
  const auto ldlt = N.ldlt();
  const Vec3 g = ldlt.info() == Eigen::Success && N.determinant() > 1e-9 ? Vec3(ldlt.solve(r)) : Vec3(median(below), 0, 0);
  std::vector<double> err(below.size()), spread(below.size());
  for (std::size_t k = 0; k < below.size(); ++k) {
    err[k] = below[k] - g.dot(at[k]);
    spread[k] = std::abs(err[k]);
  }
  const double limit = std::max(0.005, 5 * 1.4826 * median(spread));
  std::vector<double> out(seq.frames.size(), 0.0);
  for (std::size_t k = 0; k < below.size(); ++k)
    if (spread[k] <= limit) out[frame[k]] = err[k];
  return out;
}

// The largest |field| over the image's rays.
double largest(const BiasField& f, const std::vector<Eigen::Vector2f>& uv, const DepthSequence& seq) {
  double m = 0;
  for (std::size_t i = 0; i < uv.size(); ++i)
    if (seq.rays[i].squaredNorm() > 0) m = std::max(m, std::abs(f.at(uv[i].x(), uv[i].y())));
  return m;
}

// The gates on a finished fit, in order; each written so that a NaN fails it. A bias of another form also tilts
// the frames' planes (sim's Table I by 2 deg), so the tilt's message says whether the floor fits the field.
void judge(const FloorCalibration& c, const Fit& fit, double band_height,
           const FloorCalibrationOptions& o, const Axes& ax, double extent) {
  if (!(c.tilt_deg <= 1.0))
    throw Refused{fmt::format("the floor band at {:.3f} m is tilted {:.2f} deg (median over frames) against up "
                              "[{}, {}, {}]; the fit needs a floor within 1 deg of level{}",
                              band_height, c.tilt_deg, ax.up.x(), ax.up.y(), ax.up.z(),
                              std::abs(c.misfit) <= o.misfit
                                  ? std::string()
                                  : fmt::format(" (and it leaves {:.1f} mm after the fit in {}: a bias of another form "
                                                "than the field's tilts it too)",
                                                c.misfit * 1000, c.misfit_where)),
                  fmt::format("is `up` the world's up? or {}", kOff)};
  if (fit.solution.stretches < 3 || !fit.theta.allFinite() || !(fit.solution.used().weakest.second <= o.term_sigma))
    throw Refused{fmt::format("the floor is seen from too few angles to tell the field: even the linear one's {} from "
                              "{} pixels in {} frames (at most ± {:.0f} mm RMS over the image)",
                              c.field.weakest, c.pixels, c.frames, o.term_sigma * 1000),
                  fmt::format("walk so the floor is seen near and far and across the image, or {}", kOff)};
  if (!(extent <= 0.15))
    throw Refused{fmt::format("the fitted field reaches {:.1f} mm, beyond what a long-throw sensor shows (150 mm); "
                              "the band at {:.3f} m is likely not a floor", extent * 1000, band_height),
                  "check `up` and the recording"};
  if (!(std::abs(c.misfit) <= o.misfit))
    throw Refused{fmt::format("the floor does not fit the field's form: {:.1f} mm off after the fit in {} (at most "
                              "{:.0f} mm); the bias varies with range or faster across the image than a cubic",
                              c.misfit * 1000, c.misfit_where, o.misfit * 1000),
                  "give the device's bias with calibrate_range: off, or calibrate_range: auto to go on uncalibrated"};
  if (!(c.change <= o.change * c.change_sigma + 0.0005))
    throw Refused{fmt::format("the bias is not of the field's form: degree {} moves the degree-{} field by {:.1f} mm RMS "
                              "over the image, {:.1f} sigmas (at most {:.0f} sigmas + 0.5 mm)",
                              c.field.degree + 1, c.field.degree, c.change * 1000, c.change / c.change_sigma,
                              o.change),
                  "give the device's bias with calibrate_range: off, or calibrate_range: auto to go on uncalibrated"};
}

}  // namespace

FloorCalibration calibrate_on_floor(const DepthSequence& seq, const FloorCalibrationOptions& o, int threads) {
  check_sequence(seq);
  FloorCalibration c;
  try {
    const std::size_t frames = seq.frames.size();
    Axes ax;
    ax.up = o.up.normalized();
    ax.e1 = ax.up.unitOrthogonal();
    ax.e2 = ax.up.cross(ax.e1);
    std::vector<double> heads(frames);
    for (std::size_t f = 0; f < frames; ++f) heads[f] = ax.up.dot(seq.frames[f].camera_to_world.translation());
    const double head = median(heads), top = head - 1.0;
    const Band band = floor_band(candidates(seq, o, ax, top, threads), o, ax, head, top);
    const std::vector<Eigen::Vector2f> uv = ray_angles(seq);
    const MatK gram = gram_of(uv, seq);
    const Fit fit = fit_floor(band.samples, band.height, frames, gram, o.gate, o.term_sigma, threads);
    if (fit.used < kNeeded || fit.frames_seen < 3)
      throw Refused{fmt::format("the floor band at {:.3f} m kept {} pixels in {} frames; at least {} pixels in 3 "
                                "frames (each with 50 floor pixels) are needed",
                                band.height, fit.used, fit.frames_seen, kNeeded),
                    fmt::format("walk so the floor is in view, or {}", kOff)};
    std::vector<double> tilts;
    for (std::size_t j = 0; j < fit.plane.size(); ++j)
      if (fit.fits[j]) {
        const Vec3& p = fit.plane[j];
        const double drop = std::max(0.1, double(band.samples[fit.starts[j]].origin_up) - p[0]);
        tilts.push_back(std::atan(std::hypot(p[1], p[2]) / drop) * 180.0 / M_PI);
      }
    for (std::size_t k = 0; k < K; ++k) c.field.terms[k] = fit.theta[k];
    const Solution& used = fit.solution.used();
    c.field.covariance = used.covariance;
    c.field.degree = used.degree;
    c.field.weakest = describe(used.weakest.first, used.weakest.second);
    if (fit.solution.chosen + 1 < fit.solution.by_degree.size()) {
      const auto& next = fit.solution.by_degree[fit.solution.chosen + 1].weakest;
      c.field.not_determined = describe(next.first, next.second);
    }
    c.change = fit.solution.change;
    c.change_sigma = fit.solution.change_sigma;
    c.tilt_deg = median(tilts);
    c.pixels = fit.used;
    c.frames = fit.frames_seen;
    c.rms = fit.sigma;
    std::tie(c.misfit, c.misfit_where) = misfit(fit, band.samples, o.gate);
    c.frame_height_error = height_errors(seq, fit, band.samples, ax);
    judge(c, fit, band.height, o, ax, largest(c.field, uv, seq));
  } catch (const Refused& r) {
    c.refusal = r.reason;
    c.advice = r.advice;
  }
  return c;
}

}  // namespace cellmap::mapping
