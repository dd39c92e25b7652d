#include "range_bias.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <exception>

#include "cellmap/error.hpp"
#include "depth_fusion.hpp"

namespace cellmap::mapping {

std::vector<float> edge_factors(const DepthSequence& seq) {
  // The optical axis is the camera frame's z (a ray table's frame); the field of view need not be centred on it
  // (HoloLens 2's long-throw rays average 4.6 deg off it). Some tables look along -z.
  double zsum = 0;
  for (const auto& r : seq.rays) zsum += r.z();
  const double sign = zsum < 0 ? -1.0 : 1.0;
  std::vector<float> f(seq.rays.size(), 0.0f);
  double widest = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double n = seq.rays[i].cast<double>().norm();
    if (n == 0) continue;
    const double a = std::acos(std::clamp(sign * seq.rays[i].z() / n, -1.0, 1.0));
    f[i] = static_cast<float>(a);
    widest = std::max(widest, a);
  }
  for (auto& v : f) v = widest > 0 ? static_cast<float>((v / widest) * (v / widest)) : 0.0f;
  return f;
}

std::vector<float> bias_table(const DepthSequence& seq, const RangeBias& bias) {
  const std::vector<float> f = edge_factors(seq);
  std::vector<float> t(f.size(), 0.0f);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const float n = seq.rays[i].norm();
    if (n > 0) t[i] = static_cast<float>((bias.offset + bias.edge * f[i]) / n);
  }
  return t;
}

namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// One floor-candidate pixel, reduced to what the height model needs.
struct Sample {
  float origin_up;     // up . sensor origin
  float ray_up;        // up . unit ray direction (world)
  float range;         // measured range, m
  float edge;          // (angle / widest)^2
  float x, y;          // the ray's slopes across `up` (e1.d / up.d, e2.d / up.d): where it meets a level floor
  std::uint32_t frame;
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

struct Axes {
  Vec3 up, e1, e2;  // e1, e2: across `up`
};

// The pixels that look down at a point below `top` (1 m below the headset), each frame's on a grid, in frame order.
std::vector<std::vector<Sample>> candidates(const DepthSequence& seq, const FloorCalibrationOptions& o, const Axes& ax,
                                            double top, int threads) {
  const std::size_t frames = seq.frames.size();
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  const std::vector<float> edge = edge_factors(seq), norms = ray_norms(seq);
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
          out.push_back({ou, static_cast<float>(du), static_cast<float>(range), edge[i],
                         static_cast<float>(ax.e1.dot(d) / du), static_cast<float>(ax.e2.dot(d) / du),
                         static_cast<std::uint32_t>(f)});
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
    throw Error(fmt::format("calibrate_range floor: no floor seen: {} pixels lie in the densest 3 cm band more than "
                            "1 m below the headset (median height {:.2f} m along up [{}, {}, {}]), {} needed; check `up` and "
                            "that the walk looks at the floor within max_range, or set calibrate_range: off and give "
                            "range_offset and range_edge",
                            best_count, head, ax.up.x(), ax.up.y(), ax.up.z(), kNeeded));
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

// The fit's result: the two terms, every frame's floor plane, and the normal equations per stretch of frames.
struct Fit {
  Vec2 theta = Vec2::Zero();                  // offset, edge
  std::vector<std::size_t> starts;            // samples of run j (one frame): [starts[j], starts[j + 1])
  std::vector<Eigen::Vector2d> centre;        // run j's mean slopes, the origin of its plane
  std::vector<Vec3> plane;                    // run j's floor: level at the centre, slope per x and y
  std::vector<char> fits;                     // run j carried a plane
  std::vector<Mat2> group_AtA;                // per stretch of frames, reduced normal equations
  std::vector<Vec2> group_Atb;
  Mat2 AtA = Mat2::Zero();
  Vec2 Atb = Vec2::Zero();
  std::size_t used = 0, frames_seen = 0;
  double sigma = 0;                           // 1.4826 x the median absolute residual
  std::uint32_t frame_of(std::size_t j, const std::vector<Sample>& s) const { return s[starts[j]].frame; }
};

// Corrected height = origin_up + (range - offset - edge * f) * ray_up = level_k + tx_k x + ty_k y, with x, y the
// ray's slopes across `up`.
// - One floor plane per frame: the reported poses jitter and drift (millimetres in height, a tenth of a degree in
//   tilt, several millimetres two metres out) as much as the bias moves the floor, and one plane for all frames
//   let that drift into the estimate. The two terms then come from how each frame's floor bends away from a
//   plane across its rays, which no pose error can mimic.
// - The slopes, not the points: a point across `up` is origin + (height - origin_up) * slope, so a tilted floor is
//   linear in them, and they carry no range noise. The noisy points' own coordinates put the noise on both sides
//   of the fit and biased the offset by 1.1 mm.
// - Each frame's plane is eliminated (Schur complement), leaving a 2x2 system. Pixels beyond 3 robust sigmas
//   (objects on the floor, flying pixels) leave the next of at most 8 solves.
Fit fit_floor(const std::vector<Sample>& floor, double level0, std::size_t frames, double gate, int threads) {
  const auto rhs = [](const Sample& p) { return p.origin_up + double(p.range) * p.ray_up; };
  const auto terms = [](const Sample& p) { return Vec2(p.ray_up, p.ray_up * p.edge); };
  Fit fit;
  // Samples are in frame order: each frame is one run.
  auto& starts = fit.starts;
  starts.push_back(0);
  for (std::size_t k = 1; k < floor.size(); ++k)
    if (floor[k].frame != floor[k - 1].frame) starts.push_back(k);
  starts.push_back(floor.size());
  const std::size_t runs = starts.size() - 1;
  auto& centre = fit.centre;
  centre.assign(runs, Eigen::Vector2d::Zero());
  for (std::size_t j = 0; j < runs; ++j) {
    for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) centre[j] += Eigen::Vector2d(floor[k].x, floor[k].y);
    centre[j] /= double(starts[j + 1] - starts[j]);
  }
  const auto across = [&centre](const Sample& p, std::size_t j) {
    return Vec3(1.0, p.x - centre[j].x(), p.y - centre[j].y());
  };
  auto& plane = fit.plane;
  auto& fits = fit.fits;
  auto& theta = fit.theta;
  plane.assign(runs, Vec3(level0, 0, 0));
  fits.assign(runs, 0);
  // Stretches of consecutive frames, for the delete-a-group jackknife: the pose drift is correlated in time, so a
  // group must be a stretch of the walk, not every 16th frame of all of it.
  const auto group_of = [&](std::size_t j) { return std::size_t(floor[starts[j]].frame) * kGroups / frames; };
  fit.group_AtA.assign(kGroups, Mat2::Zero());
  fit.group_Atb.assign(kGroups, Vec2::Zero());
  std::vector<char> keep(floor.size(), 0);
  std::vector<Mat3> M(runs);
  std::vector<Eigen::Matrix<double, 3, 2>> C(runs);
  std::vector<Vec3> wb(runs);
  // Per frame, its reduced normal equations (its plane eliminated) and how many pixels it kept.
  std::vector<Mat2> frame_AtA(runs);
  std::vector<Vec2> frame_Atb(runs);
  std::vector<std::size_t> kept(runs, 0);
  std::vector<float> resid(floor.size());
  const std::int64_t nruns = static_cast<std::int64_t>(runs);
  const int team = std::max(1, threads);
  for (int it = 0; it < 8; ++it) {
#pragma omp parallel for num_threads(team) schedule(dynamic, 4)
    for (std::int64_t jj = 0; jj < nruns; ++jj) {
      const std::size_t j = static_cast<std::size_t>(jj);
      M[j].setZero();
      C[j].setZero();
      wb[j].setZero();
      Mat2 A = Mat2::Zero();
      Vec2 ab = Vec2::Zero();
      std::size_t n = 0;
      for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) {
        const Sample& p = floor[k];
        const Vec3 w = across(p, j);
        const Vec2 a = terms(p);
        const double b = rhs(p);
        keep[k] = std::abs(b - a.dot(theta) - w.dot(plane[j])) <= gate;
        if (!keep[k]) continue;
        M[j] += w * w.transpose();
        C[j] += w * a.transpose();
        wb[j] += w * b;
        A += a * a.transpose();
        ab += a * b;
        ++n;
      }
      // A frame needs enough floor, spread enough to carry its own plane.
      fits[j] = n >= 50 && M[j].determinant() > 1e-12 * std::pow(double(n), 3);
      kept[j] = fits[j] ? n : 0;
      if (!fits[j]) {
        for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) keep[k] = 0;
        continue;
      }
      const Eigen::Matrix<double, 3, 2> MiC = M[j].ldlt().solve(C[j]);
      frame_AtA[j] = A - C[j].transpose() * MiC;
      frame_Atb[j] = ab - MiC.transpose() * wb[j];
    }
    std::fill(fit.group_AtA.begin(), fit.group_AtA.end(), Mat2::Zero());
    std::fill(fit.group_Atb.begin(), fit.group_Atb.end(), Vec2::Zero());
    fit.used = fit.frames_seen = 0;
    for (std::size_t j = 0; j < runs; ++j) {
      if (!fits[j]) continue;
      fit.group_AtA[group_of(j)] += frame_AtA[j];
      fit.group_Atb[group_of(j)] += frame_Atb[j];
      fit.used += kept[j];
      ++fit.frames_seen;
    }
    if (fit.used < kNeeded || fit.frames_seen < 3) break;
    fit.AtA.setZero();
    fit.Atb.setZero();
    for (std::size_t g = 0; g < kGroups; ++g) {
      fit.AtA += fit.group_AtA[g];
      fit.Atb += fit.group_Atb[g];
    }
    const Vec2 previous = theta;
    theta = fit.AtA.ldlt().solve(fit.Atb);
#pragma omp parallel for num_threads(team) schedule(dynamic, 4)
    for (std::int64_t jj = 0; jj < nruns; ++jj) {
      const std::size_t j = static_cast<std::size_t>(jj);
      if (fits[j]) plane[j] = M[j].ldlt().solve(wb[j] - C[j] * theta);
      for (std::size_t k = starts[j]; k < starts[j + 1]; ++k)
        resid[k] = keep[k] ? static_cast<float>(std::abs(rhs(floor[k]) - terms(floor[k]).dot(theta) -
                                                         across(floor[k], j).dot(plane[j])))
                           : -1.0f;
    }
    std::vector<double> res;
    res.reserve(fit.used);
    for (float r : resid)
      if (r >= 0) res.push_back(r);
    const double last_gate = gate;
    fit.sigma = 1.4826 * median(res);
    gate = std::max(3.0 * fit.sigma, 0.003);
    // Settled: the gate moved by under 2% and the terms by under 0.05 mm.
    if (std::abs(gate - last_gate) < 0.02 * last_gate && (theta - previous).cwiseAbs().maxCoeff() < 5e-5) break;
  }
  return fit;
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

// The spread of the two terms from leaving out one stretch of frames at a time (delete-a-group jackknife): one
// frame's pixels share its pose error, so the pixels' own scatter would claim far too much. Returns the sigmas
// and how many stretches took part.
std::pair<Vec2, std::size_t> jackknife(const Fit& fit) {
  Vec2 mean = Vec2::Zero();
  std::vector<Vec2> jack;
  for (std::size_t g = 0; g < kGroups; ++g) {
    if (fit.group_AtA[g].isZero()) continue;
    jack.push_back((fit.AtA - fit.group_AtA[g]).ldlt().solve(fit.Atb - fit.group_Atb[g]));
    mean += jack.back();
  }
  const double groups = double(jack.size());
  mean /= groups;
  Vec2 var = Vec2::Zero();
  for (const auto& t : jack) var += (t - mean).cwiseAbs2();
  var *= (groups - 1) / groups;
  return {var.cwiseSqrt(), jack.size()};
}

}  // namespace

FloorCalibration calibrate_on_floor(const DepthSequence& seq, const FloorCalibrationOptions& o, int threads) {
  check_sequence(seq);
  const std::size_t frames = seq.frames.size();
  Axes ax;
  ax.up = o.up.normalized();
  ax.e1 = ax.up.unitOrthogonal();
  ax.e2 = ax.up.cross(ax.e1);
  std::vector<double> heads(frames);
  for (std::size_t f = 0; f < frames; ++f) heads[f] = ax.up.dot(seq.frames[f].camera_to_world.translation());
  const double head = median(heads), top = head - 1.0;
  const Band band = floor_band(candidates(seq, o, ax, top, threads), o, ax, head, top);
  const Fit fit = fit_floor(band.samples, band.height, frames, o.gate, threads);
  if (fit.used < kNeeded || fit.frames_seen < 3)
    throw Error(fmt::format("calibrate_range floor: the floor band at {:.3f} m kept {} pixels in {} frames; at least "
                            "{} pixels in 3 frames (each with 50 floor pixels) are needed; walk so the floor is in "
                            "view, or set calibrate_range: off and give range_offset and range_edge",
                            band.height, fit.used, fit.frames_seen, kNeeded));
  std::vector<double> tilts;
  for (std::size_t j = 0; j < fit.plane.size(); ++j)
    if (fit.fits[j]) {
      const Vec3& p = fit.plane[j];
      const double drop = std::max(0.1, double(band.samples[fit.starts[j]].origin_up) - p[0]);
      tilts.push_back(std::atan(std::hypot(p[1], p[2]) / drop) * 180.0 / M_PI);
    }

  FloorCalibration c;
  c.bias = {fit.theta[0], fit.theta[1]};
  c.tilt_deg = median(tilts);
  c.pixels = fit.used;
  c.frames = fit.frames_seen;
  c.rms = fit.sigma;
  c.frame_height_error = height_errors(seq, fit, band.samples, ax);
  const auto [sigma, stretches] = jackknife(fit);
  c.sigma_offset = sigma[0];
  c.sigma_edge = sigma[1];
  // Written so that a NaN fails each test.
  if (!(c.tilt_deg <= 1.0))
    throw Error(fmt::format("calibrate_range floor: the floor band at {:.3f} m is tilted {:.2f} deg (median over "
                            "frames) against up [{}, {}, {}]; the fit needs a floor within 1 deg of level (is `up` "
                            "the world's up?), or set calibrate_range: off and give range_offset and range_edge",
                            band.height, c.tilt_deg, ax.up.x(), ax.up.y(), ax.up.z()));
  // Both terms must be told apart: the smaller eigenvalue of their normal matrix against the larger.
  const Eigen::SelfAdjointEigenSolver<Mat2> eig(fit.AtA);
  const bool separable = stretches >= 3 && eig.eigenvalues()[0] > 1e-9 * eig.eigenvalues()[1];
  if (!separable || !(c.sigma_offset <= 0.002) || !(c.sigma_edge <= 0.005))
    throw Error(fmt::format("calibrate_range floor: the floor is seen from too few angles to tell the two terms apart "
                            "(offset {:.2f} ± {:.2f} mm, edge {:.2f} ± {:.2f} mm from {} pixels in {} frames; at most "
                            "2 and 5 mm); walk so the floor is seen near and far and across the image, or set "
                            "calibrate_range: off and give range_offset and range_edge",
                            c.bias.offset * 1000, c.sigma_offset * 1000, c.bias.edge * 1000, c.sigma_edge * 1000,
                            c.pixels, c.frames));
  if (!(std::abs(c.bias.offset) <= 0.1) || !(std::abs(c.bias.edge) <= 0.2))
    throw Error(fmt::format("calibrate_range floor: the fit gives an offset of {:.1f} mm and an edge term of {:.1f} mm, "
                            "beyond what a long-throw sensor shows (100 and 200 mm); the band at {:.3f} m is likely "
                            "not a floor: check `up` and the recording",
                            c.bias.offset * 1000, c.bias.edge * 1000, band.height));
  return c;
}

}  // namespace cellmap::mapping
