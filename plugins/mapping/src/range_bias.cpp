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

}  // namespace

FloorCalibration calibrate_on_floor(const DepthSequence& seq, const FloorCalibrationOptions& o, int threads) {
  check_sequence(seq);
  const std::size_t frames = seq.frames.size();
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  const Eigen::Vector3d up = o.up.normalized();
  const Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  const std::vector<float> edge = edge_factors(seq);
  std::vector<float> norms(px);
  for (std::size_t i = 0; i < px; ++i) norms[i] = seq.rays[i].norm();
  // About three candidates per sample the fit may use (most pixels are not floor), but never so few per frame
  // that a frame cannot carry its own floor plane: a long walk keeps at least kPerFrame samples in every frame.
  constexpr std::size_t kPerFrame = 300;
  const double want = 3.0 * static_cast<double>(std::max(o.max_samples, kPerFrame * frames));
  const int coarsest = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(px) / (8.0 * kPerFrame))));
  const int s = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(px) * frames / want))), 1, coarsest);

  std::vector<double> heads(frames);
  for (std::size_t f = 0; f < frames; ++f) heads[f] = up.dot(seq.frames[f].camera_to_world.translation());
  const double head = median(heads), top = head - 1.0;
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
      const Eigen::Vector3d t = pose.translation();
      const float ou = static_cast<float>(up.dot(t));
      auto& out = per_frame[f];
      out.reserve(static_cast<std::size_t>(seq.width / s + 1) * static_cast<std::size_t>(seq.height / s + 1) / 2);
      for (int v = (static_cast<int>(f) % s); v < seq.height; v += s)
        for (int u = 0; u < seq.width; u += s) {
          const std::size_t i = static_cast<std::size_t>(v) * seq.width + u;
          if (im.depth[i] == 0 || norms[i] == 0) continue;
          const double range = im.depth[i] * seq.depth_scale * norms[i];
          if (range < o.min_range || range > o.max_range) continue;
          const Eigen::Vector3d d = pose.linear() * (seq.rays[i].cast<double>() / norms[i]);
          const double du = up.dot(d);
          if (du > -0.05) continue;  // a floor below is seen looking down
          if (ou + range * du >= top) continue;
          out.push_back({ou, static_cast<float>(du), static_cast<float>(range), edge[i], static_cast<float>(e1.dot(d) / du),
                         static_cast<float>(e2.dot(d) / du), static_cast<std::uint32_t>(f)});
        }
    } catch (...) {
      errors[f] = std::current_exception();
    }
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);

  // The floor: the 3 cm band with the most pixels, at least 1 m below the headset.
  const double bin = 0.01;
  double lowest = top;
  for (const auto& v : per_frame)
    for (const auto& p : v) lowest = std::min(lowest, static_cast<double>(p.height()));
  const std::size_t bins = static_cast<std::size_t>(std::floor((top - lowest) / bin)) + 1;
  if (bins > 100000)
    throw Error(fmt::format("calibrate_range floor: pixels reach {:.1f} m below the headset; is `up` right?", head - lowest));
  std::vector<std::size_t> hist(bins + 2, 0);
  for (const auto& v : per_frame)
    for (const auto& p : v)
      if (p.height() < top) ++hist[static_cast<std::size_t>((p.height() - lowest) / bin)];
  std::size_t best = 0, best_count = 0;
  for (std::size_t b = 0; b + 2 < hist.size(); ++b) {
    const std::size_t c = hist[b] + hist[b + 1] + hist[b + 2];
    if (c > best_count) best_count = c, best = b;
  }
  const std::size_t needed = 2000;
  if (best_count < needed)
    throw Error(fmt::format("calibrate_range floor: no floor seen: {} pixels lie in the densest 3 cm band more than "
                            "1 m below the headset (median height {:.2f} m along up [{}, {}, {}]), {} needed; check `up` and "
                            "that the walk looks at the floor within max_range, or set calibrate_range: off and give "
                            "range_offset and range_edge",
                            best_count, head, up.x(), up.y(), up.z(), needed));
  const double floor0 = lowest + (best + 1.5) * bin;

  std::vector<Sample> floor;
  floor.reserve(best_count + best_count / 2);
  for (const auto& v : per_frame)
    for (const auto& p : v)
      if (std::abs(p.height() - floor0) < o.gate) floor.push_back(p);
  per_frame.clear();
  const std::size_t budget = std::max(o.max_samples, kPerFrame * frames);
  if (floor.size() > budget) {
    // Every k-th, so each frame keeps its share.
    const double step = static_cast<double>(floor.size()) / budget;
    std::vector<Sample> thin;
    thin.reserve(budget);
    for (std::size_t k = 0; k < budget; ++k) thin.push_back(floor[static_cast<std::size_t>(k * step)]);
    floor.swap(thin);
  }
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
  //   (objects on the floor, flying pixels) leave the next solve.
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
  const auto rhs = [](const Sample& p) { return p.origin_up + double(p.range) * p.ray_up; };
  const auto terms = [](const Sample& p) { return Vec2(p.ray_up, p.ray_up * p.edge); };
  // Samples are in frame order: each frame is one run.
  std::vector<std::size_t> starts{0};
  for (std::size_t k = 1; k < floor.size(); ++k)
    if (floor[k].frame != floor[k - 1].frame) starts.push_back(k);
  starts.push_back(floor.size());
  const std::size_t runs = starts.size() - 1;
  std::vector<Eigen::Vector2d> centre(runs, Eigen::Vector2d::Zero());
  for (std::size_t j = 0; j < runs; ++j) {
    for (std::size_t k = starts[j]; k < starts[j + 1]; ++k) centre[j] += Eigen::Vector2d(floor[k].x, floor[k].y);
    centre[j] /= double(starts[j + 1] - starts[j]);
  }
  const auto across = [&centre](const Sample& p, std::size_t j) {
    return Vec3(1.0, p.x - centre[j].x(), p.y - centre[j].y());
  };
  std::vector<Vec3> plane(runs, Vec3(floor0, 0, 0));
  Vec2 theta = Vec2::Zero();
  double gate = o.gate, sigma = 0;
  std::size_t used = 0, frames_seen = 0;
  Mat2 AtA = Mat2::Zero();
  Vec2 Atb = Vec2::Zero();
  // The recording cut into 16 stretches of consecutive frames, for the delete-a-group jackknife below: the pose
  // drift is correlated in time, so a group must be a stretch of the walk, not every 16th frame of all of it.
  constexpr std::size_t kGroups = 16;
  const auto group_of = [&](std::size_t j) { return std::size_t(floor[starts[j]].frame) * kGroups / frames; };
  std::vector<Mat2> group_AtA(kGroups);
  std::vector<Vec2> group_Atb(kGroups);
  std::vector<char> keep(floor.size(), 0), fits(runs, 0);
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
    std::fill(group_AtA.begin(), group_AtA.end(), Mat2::Zero());
    std::fill(group_Atb.begin(), group_Atb.end(), Vec2::Zero());
    used = frames_seen = 0;
    for (std::size_t j = 0; j < runs; ++j) {
      if (!fits[j]) continue;
      group_AtA[group_of(j)] += frame_AtA[j];
      group_Atb[group_of(j)] += frame_Atb[j];
      used += kept[j];
      ++frames_seen;
    }
    if (used < needed || frames_seen < 3) break;
    AtA.setZero();
    Atb.setZero();
    for (std::size_t g = 0; g < kGroups; ++g) {
      AtA += group_AtA[g];
      Atb += group_Atb[g];
    }
    const Vec2 previous = theta;
    theta = AtA.ldlt().solve(Atb);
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
    res.reserve(used);
    for (float r : resid)
      if (r >= 0) res.push_back(r);
    const double last_gate = gate;
    sigma = 1.4826 * median(res);
    gate = std::max(3.0 * sigma, 0.003);
    // Settled: the gate moved by under 2% and the terms by under 0.05 mm.
    if (std::abs(gate - last_gate) < 0.02 * last_gate && (theta - previous).cwiseAbs().maxCoeff() < 5e-5) break;
  }
  if (used < needed || frames_seen < 3)
    throw Error(fmt::format("calibrate_range floor: the floor band at {:.3f} m kept {} pixels in {} frames; at least "
                            "{} pixels in 3 frames (each with 50 floor pixels) are needed; walk so the floor is in "
                            "view, or set calibrate_range: off and give range_offset and range_edge",
                            floor0, used, frames_seen, needed));
  std::vector<double> levels, tilts;
  for (std::size_t j = 0; j < runs; ++j)
    if (fits[j]) {
      levels.push_back(plane[j][0]);
      const double drop = std::max(0.1, double(floor[starts[j]].origin_up) - plane[j][0]);
      tilts.push_back(std::atan(std::hypot(plane[j][1], plane[j][2]) / drop) * 180.0 / M_PI);
    }

  FloorCalibration c;
  c.bias = {theta[0], theta[1]};
  c.floor_height = median(levels);
  c.tilt_deg = median(tilts);
  c.pixels = used;
  c.frames = frames_seen;
  c.rms = sigma;

  // Each frame's height error: its floor where the ray points straight down (slopes 0; a turn about the camera
  // moves that point sideways only), against a plane through all frames' such points (a floor may slope; that is
  // not the poses' error). Frames beyond 5 robust sigmas of the rest (a step, a ramp, a misread floor) keep
  // their pose.
  c.frame_height_error.assign(frames, 0.0);
  {
    std::vector<std::size_t> fitted;
    std::vector<double> below;
    Mat3 N = Mat3::Zero();
    Vec3 r = Vec3::Zero();
    for (std::size_t j = 0; j < runs; ++j) {
      if (!fits[j]) continue;
      const std::size_t f = floor[starts[j]].frame;
      const Eigen::Vector3d t = seq.frames[f].camera_to_world.translation();
      const Vec3 q(1.0, e1.dot(t), e2.dot(t));
      below.push_back(plane[j][0] - plane[j][1] * centre[j].x() - plane[j][2] * centre[j].y());
      fitted.push_back(j);
      N += q * q.transpose();
      r += q * below.back();
    }
    const auto ldlt = N.ldlt();
    const Vec3 g = ldlt.info() == Eigen::Success && N.determinant() > 1e-9 ? Vec3(ldlt.solve(r)) : Vec3(median(below), 0, 0);
    std::vector<double> err(below.size()), spread;
    for (std::size_t k = 0; k < fitted.size(); ++k) {
      const Eigen::Vector3d t = seq.frames[floor[starts[fitted[k]]].frame].camera_to_world.translation();
      err[k] = below[k] - g.dot(Vec3(1.0, e1.dot(t), e2.dot(t)));
      spread.push_back(std::abs(err[k]));
    }
    const double limit = std::max(0.005, 5 * 1.4826 * median(spread));
    for (std::size_t k = 0; k < fitted.size(); ++k)
      if (std::abs(err[k]) <= limit) c.frame_height_error[floor[starts[fitted[k]]].frame] = err[k];
  }

  // One frame's pixels share its pose error, so the pixels' own scatter would claim far too much: the spread
  // comes from leaving out one stretch of frames at a time (delete-a-group jackknife).
  Vec2 jack_mean = Vec2::Zero();
  std::vector<Vec2> jack;
  for (std::size_t g = 0; g < kGroups; ++g) {
    if (group_AtA[g].isZero()) continue;
    jack.push_back((AtA - group_AtA[g]).ldlt().solve(Atb - group_Atb[g]));
    jack_mean += jack.back();
  }
  const double groups = double(jack.size());
  jack_mean /= groups;
  Vec2 var = Vec2::Zero();
  for (const auto& t : jack) var += (t - jack_mean).cwiseAbs2();
  var *= (groups - 1) / groups;
  c.sigma_offset = std::sqrt(var[0]);
  c.sigma_edge = std::sqrt(var[1]);
  // Written so that a NaN fails each test.
  if (!(c.tilt_deg <= 1.0))
    throw Error(fmt::format("calibrate_range floor: the floor band at {:.3f} m is tilted {:.2f} deg (median over "
                            "frames) against up [{}, {}, {}]; the fit needs a floor within 1 deg of level (is `up` "
                            "the world's up?), or set calibrate_range: off and give range_offset and range_edge",
                            floor0, c.tilt_deg, up.x(), up.y(), up.z()));
  // Both terms must be told apart: the smaller eigenvalue of their normal matrix against the larger.
  const Eigen::SelfAdjointEigenSolver<Mat2> eig(AtA);
  const bool separable = jack.size() >= 3 && eig.eigenvalues()[0] > 1e-9 * eig.eigenvalues()[1];
  if (!separable || !(c.sigma_offset <= 0.002) || !(c.sigma_edge <= 0.005))
    throw Error(fmt::format("calibrate_range floor: the floor is seen from too few angles to tell the two terms apart "
                            "(offset {:.2f} ± {:.2f} mm, edge {:.2f} ± {:.2f} mm from {} pixels in {} frames; at most "
                            "2 and 5 mm); walk so the floor is seen near and far and across the image, or set "
                            "calibrate_range: off and give range_offset and range_edge",
                            c.bias.offset * 1000, c.sigma_offset * 1000, c.bias.edge * 1000, c.sigma_edge * 1000, used,
                            frames_seen));
  if (!(std::abs(c.bias.offset) <= 0.1) || !(std::abs(c.bias.edge) <= 0.2))
    throw Error(fmt::format("calibrate_range floor: the fit gives an offset of {:.1f} mm and an edge term of {:.1f} mm, "
                            "beyond what a long-throw sensor shows (100 and 200 mm); the band at {:.3f} m is likely "
                            "not a floor: check `up` and the recording",
                            c.bias.offset * 1000, c.bias.edge * 1000, floor0));
  return c;
}

}  // namespace cellmap::mapping
