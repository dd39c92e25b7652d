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
#include "floor_fit.hpp"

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

// The calibration's samples, its fit and its checks speak the fit's types.
using namespace floor_fit;

RangeTable::Knot RangeTable::knot(double range) {
  const double s = std::clamp((range - kFirst) / kStep, 0.0, double(kKnots - 1));
  const int k = std::min(static_cast<int>(s), kKnots - 2);
  return {k, s - k};
}

double RangeTable::at(double range) const {
  if (bias.empty()) return 0;
  const auto [k, w] = knot(range);
  return (1 - w) * bias[static_cast<std::size_t>(k)] + w * bias[static_cast<std::size_t>(k) + 1];
}

void RangeTable::add(const RangeTable& other) {
  if (other.bias.empty()) return;
  if (bias.empty()) bias.assign(other.bias.size(), 0.0);
  for (std::size_t k = 0; k < bias.size() && k < other.bias.size(); ++k) bias[k] += other.bias[k];
}

namespace {

// What a step found that stops the calibration: why (one clause) and what to do.
struct Refused {
  std::string reason, advice;
};
const char* const kOff = "set calibrate_range: off and give range_offset and range_edge";

// A long walk keeps at least this many samples in every frame, so that each frame can carry its own floor plane.
constexpr std::size_t kPerFrame = 300;
// The misfit test's image cells per side and range bands.
constexpr int kCells = 8;
constexpr double kBandEdges[] = {1.75, 2.5};
constexpr std::size_t kBands = 3;

struct Axes {
  Vec3 up, e1, e2;  // e1, e2: across `up`
};

// The candidates' grid: about three per sample the fit may use (most pixels are not floor), but never fewer than
// kPerFrame per frame.
int candidate_stride(const DepthSequence& seq, const FloorCalibrationOptions& o, std::size_t frames) {
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  const double want = 3.0 * static_cast<double>(std::max(o.max_samples, kPerFrame * frames));
  const int coarsest = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(px) / (8.0 * kPerFrame))));
  return std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(px) * frames / want))), 1, coarsest);
}

// Frame f's pixels, on a grid of `s` (its rows offset by the frame), that look down at a point below `top`.
void frame_candidates(const DepthSequence& seq, std::size_t f, const DepthImage& im, const FloorCalibrationOptions& o,
                      const Axes& ax, double top, int s, const std::vector<Eigen::Vector2f>& uv,
                      const std::vector<float>& norms, std::vector<Sample>& out) {
  const std::size_t px = static_cast<std::size_t>(seq.width) * seq.height;
  if (im.depth.size() != px)
    throw Error(fmt::format("{}: {} depth pixels, expected {}x{}", seq.frames[f].source, im.depth.size(), seq.width,
                            seq.height));
  const Eigen::Isometry3d& pose = seq.frames[f].camera_to_world;
  const float ou = static_cast<float>(ax.up.dot(pose.translation()));
  out.reserve(static_cast<std::size_t>(seq.width / s + 1) * static_cast<std::size_t>(seq.height / s + 1) / 2);
  for (int v = (static_cast<int>(f) % s); v < seq.height; v += s)
    for (int u = 0; u < seq.width; u += s) {
      const std::size_t i = static_cast<std::size_t>(v) * seq.width + u;
      if (im.depth[i] == 0 || norms[i] == 0) continue;
      const double measured = im.depth[i] * seq.depth_scale * norms[i];
      if (measured < o.min_range || measured > o.max_range) continue;
      const double range = measured * (1.0 - o.range_scale);
      const Vec3 d = pose.linear() * (seq.rays[i].cast<double>() / norms[i]);
      const double du = ax.up.dot(d);
      if (du > -0.05) continue;  // a floor below is seen looking down
      if (ou + range * du >= top) continue;
      const auto cell = static_cast<std::uint8_t>((v * kCells / seq.height) * kCells + u * kCells / seq.width);
      out.push_back({ou, static_cast<float>(du), static_cast<float>(range), uv[i].x(), uv[i].y(),
                     static_cast<float>(ax.e1.dot(d) / du), static_cast<float>(ax.e2.dot(d) / du),
                     static_cast<std::uint32_t>(f), cell});
    }
}

// Every frame's candidates, in frame order.
std::vector<std::vector<Sample>> candidates(const DepthSequence& seq, const FloorCalibrationOptions& o, const Axes& ax,
                                            double top, int s, const std::vector<Eigen::Vector2f>& uv,
                                            const std::vector<float>& norms, int threads) {
  const std::size_t frames = seq.frames.size();
  std::vector<std::vector<Sample>> per_frame(frames);
  std::vector<std::exception_ptr> errors(frames);
  const std::int64_t nf = static_cast<std::int64_t>(frames);
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 1)
  for (std::int64_t k = 0; k < nf; ++k) {
    const std::size_t f = static_cast<std::size_t>(k);
    try {
      thread_local DepthImage im;
      seq.load(f, im);
      frame_candidates(seq, f, im, o, ax, top, s, uv, norms, per_frame[f]);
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
                                  const Axes& ax, FloorLevel& level) {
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
  level.heights = g;
  level.limit = limit;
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
    const int stride = candidate_stride(seq, o, frames);
    const auto uv = std::make_shared<const std::vector<Eigen::Vector2f>>(ray_angles(seq));
    const auto norms = std::make_shared<const std::vector<float>>(ray_norms(seq));
    const Band band = floor_band(candidates(seq, o, ax, top, stride, *uv, *norms, threads), o, ax, head, top);
    const MatK gram = gram_of(*uv, seq);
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
    FloorLevel level;
    c.frame_height_error = height_errors(seq, fit, band.samples, ax, level);
    judge(c, fit, band.height, o, ax, largest(c.field, *uv, seq));
    level.up = ax.up;
    level.e1 = ax.e1;
    level.e2 = ax.e2;
    level.top = top;
    level.band = band.height;
    level.gate = gate_after(fit.sigma);
    level.stride = stride;
    level.terms = c.field.terms;
    level.uv = uv;
    level.norms = norms;
    level.valid = true;
    c.level = level;
  } catch (const Refused& r) {
    c.refusal = r.reason;
    c.advice = r.advice;
  }
  return c;
}

double frame_height_error(const DepthSequence& seq, std::size_t f, const DepthImage& im, const FloorLevel& level,
                          const FloorCalibrationOptions& o) {
  if (!level.valid) return 0;
  const Axes ax{level.up, level.e1, level.e2};
  std::vector<Sample> all;
  frame_candidates(seq, f, im, o, ax, level.top, level.stride, *level.uv, *level.norms, all);
  std::vector<Sample> floor;
  for (const auto& p : all)
    if (std::abs(p.height() - level.band) < o.gate) floor.push_back(p);
  if (floor.empty()) return 0;
  const VecK theta = Eigen::Map<const VecK>(level.terms.data());
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : floor) centre += Eigen::Vector2d(p.x, p.y);
  centre /= double(floor.size());
  // The frame's plane with the field held, as the fit's passes find it: within the first gate, then the last one's.
  Vec3 plane(level.band, 0, 0);
  for (const double gate : {o.gate, level.gate, level.gate}) {
    Mat3 M = Mat3::Zero();
    Vec3 r = Vec3::Zero();
    std::size_t count = 0;
    for (const auto& p : floor) {
      const Vec3 w = across(p, centre);
      const double b = rhs(p) - terms(p).dot(theta);
      if (!(std::abs(b - w.dot(plane)) <= gate)) continue;
      M.noalias() += w * w.transpose();
      r += w * b;
      ++count;
    }
    if (!carries_plane(M, count)) return 0;
    plane = M.ldlt().solve(r);
  }
  const Eigen::Vector3d t = seq.frames[f].camera_to_world.translation();
  const double below = plane[0] - plane[1] * centre.x() - plane[2] * centre.y();
  const double e = below - level.heights.dot(Vec3(1.0, ax.e1.dot(t), ax.e2.dot(t)));
  return std::abs(e) <= level.limit ? e : 0.0;
}

}  // namespace cellmap::mapping
