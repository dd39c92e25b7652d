// The floor calibration of the long-throw range bias, on a floor ray-cast here: a headset walks around a box
// standing on a level floor (world y up, as HoloLens), its ranges too long by a known field (computed here, from
// the ray and the pixel, not by the fit's own functions), with range noise, millimetre rounding and per-frame pose
// errors like a head tracker's.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "depth_fusion.hpp"
#include "range_bias.hpp"
#include "test_util.hpp"

namespace cellmap::mapping {
namespace {

constexpr double kFloorY = -1.6;  // the floor, 1.6 m below the world origin (the first head position)
constexpr int kW = 120, kH = 96;

// How much a pixel's range reads too long: from its unit ray in the camera frame, its column and row, and the true
// range.
using Truth = std::function<double(const Eigen::Vector3d& ray, int col, int row, double range)>;

// The paper's form: offset + edge * (angle / widest)^2, the widest of this test's pinhole being its corner ray.
Truth radial(double offset, double edge) {
  // The corner pixel's centre, half a pixel in from the corner.
  const double widest = std::atan(std::hypot(std::tan(35.0 * M_PI / 180) * (1 - 1.0 / kW),
                                             std::tan(28.0 * M_PI / 180) * (1 - 1.0 / kH)));
  return [=](const Eigen::Vector3d& d, int, int, double) {
    const double a = std::acos(d.z()) / widest;
    return offset + edge * a * a;
  };
}

struct Recording {
  std::shared_ptr<DepthSequence> seq;
  std::vector<double> height_error;  // per frame: how far the reported pose is above the true one
};

// A pinhole camera looking along +z (x right, y down), 120 x 96 pixels, 70 x 56 degrees.
std::vector<Eigen::Vector3f> pinhole_rays(int w, int h) {
  std::vector<Eigen::Vector3f> rays;
  const double fx = (w / 2.0) / std::tan(35.0 * M_PI / 180), fy = (h / 2.0) / std::tan(28.0 * M_PI / 180);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      rays.push_back(Eigen::Vector3d((u + 0.5 - w / 2.0) / fx, (v + 0.5 - h / 2.0) / fy, 1.0).normalized().cast<float>());
  return rays;
}

// Range along a unit ray `d` from `o` to the floor (sloping up along x by `slope`) or to a 0.5 m box on it at the
// origin; 0 when nothing is hit.
double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double slope) {
  double best = 0;
  // Floor: y = kFloorY + slope * x.
  const double den = d.y() - slope * d.x();
  if (den < -1e-6) best = (kFloorY + slope * o.x() - o.y()) / den;
  // Slab test against the box [-0.25, 0.25] x [floor, floor + 0.5] x [-0.25, 0.25].
  const Eigen::Vector3d lo(-0.25, kFloorY, -0.25), hi(0.25, kFloorY + 0.5, 0.25);
  double t0 = 0, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return best;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 <= t1 && t0 > 0 && (best == 0 || t0 < best)) best = t0;
  return best;
}

Recording record(const Truth& bias, int frames, double pose_height_std, double pose_turn_deg, bool look_up = false,
                 double floor_slope_deg = 0, std::uint64_t seed = 7) {
  const double slope = std::tan(floor_slope_deg * M_PI / 180);
  const int W = kW, H = kH;
  auto seq = std::make_shared<DepthSequence>();
  seq->width = W;
  seq->height = H;
  seq->rays = pinhole_rays(W, H);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  Recording r;
  auto images = std::make_shared<std::vector<std::vector<std::uint16_t>>>();
  for (int f = 0; f < frames; ++f) {
    // Around the box at 2 m, head height wobbling by 5 cm, looking at it from 25 to 55 degrees down.
    const double a = 2 * M_PI * f / frames;
    const Eigen::Vector3d head(2.0 * std::cos(a), 0.05 * std::sin(3 * a), 2.0 * std::sin(a));
    const double pitch = (look_up ? -20.0 : 25.0 + 30.0 * (0.5 + 0.5 * std::sin(5 * a))) * M_PI / 180;
    const double yaw = std::atan2(-head.x(), -head.z()) + 0.3 * std::sin(7 * a);
    // Camera z forward, y down, x = y cross z.
    const Eigen::Vector3d up(0, 1, 0), heading(std::sin(yaw), 0, std::cos(yaw));
    const Eigen::Vector3d z = std::cos(pitch) * heading - std::sin(pitch) * up;
    const Eigen::Vector3d y = (-up + up.dot(z) * z).normalized();
    Eigen::Matrix3d R;
    R.col(0) = y.cross(z);
    R.col(1) = y;
    R.col(2) = z;
    std::vector<std::uint16_t> depth(static_cast<std::size_t>(W) * H, 0);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const Eigen::Vector3d d = R * seq->rays[i].cast<double>();
      const double t = cast(head, d, slope);
      if (t <= 0) continue;
      const int col = static_cast<int>(i % W), row = static_cast<int>(i / W);
      const double measured = t + bias(seq->rays[i].cast<double>(), col, row, t) + 0.0025 * g(rng);
      depth[i] = static_cast<std::uint16_t>(std::clamp(std::lround(measured * 1000), 0L, 65535L));
    }
    images->push_back(std::move(depth));
    Eigen::Isometry3d reported = Eigen::Isometry3d::Identity();
    const double dy = pose_height_std * g(rng);
    const Eigen::Vector3d turn(g(rng), 0, g(rng));
    reported.linear() = Eigen::AngleAxisd(pose_turn_deg * M_PI / 180 * turn.norm(),
                                          turn.norm() > 0 ? turn.normalized() : Eigen::Vector3d::UnitX())
                            .toRotationMatrix() *
                        R;
    reported.translation() = head + Eigen::Vector3d(0, dy, 0);
    r.height_error.push_back(dy);
    seq->frames.push_back({f, reported, "frame " + std::to_string(f)});
  }
  seq->load = [images](std::size_t i, DepthImage& out) { out.depth = (*images)[i]; };
  r.seq = seq;
  return r;
}

// RMS of the estimated per-frame height errors against the ones put on the poses (both about their mean: the
// estimate is relative to the median floor).
double levelling_residual(const Recording& rec, const FloorCalibration& c) {
  double mean = 0;
  for (double e : rec.height_error) mean += e;
  mean /= rec.height_error.size();
  double sq = 0;
  for (std::size_t f = 0; f < rec.height_error.size(); ++f)
    sq += std::pow(c.frame_height_error[f] - (rec.height_error[f] - mean), 2);
  return std::sqrt(sq / rec.height_error.size());
}

// The recovered field against the truth over the pixels in the lower half of the image (the floor fills it; the
// upper half sees it only at the steepest pitch): RMS and worst, m, and how many lie beyond 3 sigma + 0.5 mm.
struct Recovery {
  double rms = 0, worst = 0;
  std::size_t beyond = 0, pixels = 0;
};
Recovery recovery(const Recording& rec, const FloorCalibration& c, const Truth& truth) {
  const std::vector<float> est = c.field.per_pixel(*rec.seq);
  const std::vector<Eigen::Vector2f> uv = ray_angles(*rec.seq);
  Recovery r;
  double sq = 0;
  for (int row = kH / 2; row < kH; ++row)
    for (int col = 0; col < kW; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * kW + col;
      const double e = est[i] - truth(rec.seq->rays[i].cast<double>(), col, row, 2.0);
      sq += e * e;
      r.worst = std::max(r.worst, std::abs(e));
      r.beyond += std::abs(e) > 3 * c.field.sigma_at(uv[i].x(), uv[i].y()) + 0.0005;
      ++r.pixels;
    }
  r.rms = std::sqrt(sq / r.pixels);
  return r;
}

TEST(RangeBias, TheFloorTellsTheRadialField) {
  const Truth truth = radial(0.005, 0.03);
  const Recording rec = record(truth, 60, 0.003, 0.1);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 2);
  ASSERT_EQ(c.refusal, "");
  const Recovery r = recovery(rec, c, truth);
  EXPECT_LT(r.rms, 0.0005);
  EXPECT_LT(r.worst, 0.002);
  EXPECT_EQ(r.beyond, 0u);
  EXPECT_EQ(c.frames, 60u);
  EXPECT_LT(c.tilt_deg, 0.5);
  EXPECT_LT(std::abs(c.misfit), 0.001);
  // Each frame's height error is read off its floor: what is left is under a millimetre.
  EXPECT_LT(levelling_residual(rec, c), 0.001);
}

TEST(RangeBias, AFrameTheFitDidNotSeeIsLevelledAsItsOwn) {
  // A live walk levels the frames after its last fit with that fit (mapping.depth_fuser's live add): fitted on the
  // first 40 frames of 60, the other 20 are levelled by it.
  const Truth truth = radial(0.005, 0.03);
  const Recording rec = record(truth, 60, 0.003, 0.1);
  auto first = std::make_shared<DepthSequence>(*rec.seq);
  first->frames.resize(40);
  const FloorCalibration part = calibrate_on_floor(*first, {}, 2);
  ASSERT_EQ(part.refusal, "");
  ASSERT_TRUE(part.level.valid);
  double mean = 0;
  for (double e : rec.height_error) mean += e;
  mean /= rec.height_error.size();
  DepthImage im;
  double own = 0, sq_levelled = 0, sq_raw = 0;
  for (std::size_t f = 0; f < 60; ++f) {
    rec.seq->load(f, im);
    const double e = frame_height_error(*rec.seq, f, im, part.level, {});
    const double truth = rec.height_error[f] - mean;
    if (f < 40) {
      own = std::max(own, std::abs(e - part.frame_height_error[f]));
      continue;
    }
    sq_levelled += std::pow(truth - e, 2);
    sq_raw += truth * truth;
  }
  // The fit's own frames get its own figures: the same pixels, the same plane.
  EXPECT_LT(own, 5e-5);
  // The later frames: 1.39 mm RMS from the truth, where their poses were 2.76 mm off (the fit's own frames:
  // 0.3-1.4 mm; a floor plane fitted over where the first 40 frames stood leans as the walk goes on).
  EXPECT_LT(std::sqrt(sq_levelled / 20), 0.0015);
  EXPECT_GT(std::sqrt(sq_raw / 20), 1.5 * std::sqrt(sq_levelled / 20));
  // Without a fit there is nothing to level by.
  EXPECT_EQ(frame_height_error(*rec.seq, 50, im, FloorLevel{}, {}), 0.0);
}

TEST(RangeBias, TheFloorTellsARowGradient) {
  // 0 at the top row, 14 mm at the bottom: not radial, not symmetric.
  const Truth truth = [](const Eigen::Vector3d&, int, int row, double) { return 0.014 * (row + 0.5) / kH; };
  const Recording rec = record(truth, 60, 0.003, 0.1);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 2);
  ASSERT_EQ(c.refusal, "");
  // The walk determines the cubic (its weakest component 1.7 mm RMS); the row gradient, linear in the pinhole's
  // tangent, not in the angle, is recovered to 1.16 mm RMS, within its sigma everywhere.
  EXPECT_EQ(c.field.degree, 3);
  const Recovery r = recovery(rec, c, truth);
  EXPECT_LT(r.rms, 0.0015);
  EXPECT_EQ(r.beyond, 0u);
}

TEST(RangeBias, ABiasVaryingWithRangeIsRefused) {
  // Table I's bottom point: 112 mm short at 1 m, 46 mm long at 2 m; linear between, in the lower half only.
  const Truth truth = [](const Eigen::Vector3d&, int, int row, double range) {
    const double w = std::clamp(range - 1.0, 0.0, 1.0);
    return row > kH / 2 ? (1 - w) * -0.112 + w * 0.046 : 0.0;
  };
  const Recording rec = record(truth, 60, 0.003, 0.1);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 2);
  // It tilts the frames' floors by 2.4 deg and leaves 41 mm after the fit.
  EXPECT_EQ(c.refusal.rfind("the floor band at ", 0), 0u) << c.refusal;
  EXPECT_NE(c.refusal.find("mm after the fit in image cell row"), std::string::npos) << c.refusal;
  EXPECT_GT(std::abs(c.misfit), 0.02);
}

TEST(RangeBias, TheCorrectedFloorIsWhereItIs) {
  const Recording rec = record(radial(0.005, 0.03), 40, 0, 0);
  FusionOptions o;
  // The floor's mean height and its RMS about the truth.
  const auto floor_of = [&](const FusionOptions& opt) {
    const FusionResult r = fuse_depth(*rec.seq, opt, 2);
    double sum = 0, sq = 0;
    std::size_t n = 0;
    for (const auto& p : r.cloud->points)
      if (std::abs(p.y() - kFloorY) < 0.05 && (std::abs(p.x()) > 0.3 || std::abs(p.z()) > 0.3))
        sum += p.y() - kFloorY, sq += std::pow(p.y() - kFloorY, 2), ++n;
    return std::pair<double, double>(sum / n, std::sqrt(sq / n));
  };
  const auto [raw, raw_rms] = floor_of(o);
  o.range_bias = calibrate_on_floor(*rec.seq, {}, 2).field.per_pixel(*rec.seq);
  const auto [corrected, corrected_rms] = floor_of(o);
  EXPECT_LT(raw, -0.008);  // the bias puts the floor centimetres low towards the image edges
  EXPECT_NEAR(corrected, 0.0, 0.0005);
  // Not a mean that cancels: the floor is flat again, down to the range noise along the rays (2.5 mm).
  EXPECT_GT(raw_rms, 0.01);
  EXPECT_LT(corrected_rms, 0.0025);
}

TEST(RangeBias, NoFloorInViewIsSaid) {
  const Recording rec = record(radial(0.005, 0.03), 20, 0, 0, /*look_up=*/true);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 1);
  EXPECT_EQ(c.refusal.rfind("no floor seen: ", 0), 0u) << c.refusal;
}

TEST(RangeBias, AWrongUpIsSaid) {
  const Recording rec = record(radial(0.005, 0.03), 20, 0, 0);
  FloorCalibrationOptions o;
  o.up = {1, 0, 0};
  const FloorCalibration c = calibrate_on_floor(*rec.seq, o, 1);
  EXPECT_EQ(c.refusal.rfind("no floor seen: ", 0), 0u) << c.refusal;
  EXPECT_NE(c.advice.find("check `up`"), std::string::npos) << c.advice;
}

TEST(RangeBias, ASlopingFloorIsNotTakenForPoseErrors) {
  // 0.6 degrees up along x: the floor under the walk's 2 m circle rises and falls by 2 cm.
  const Truth truth = radial(0.005, 0.03);
  const Recording rec = record(truth, 60, 0.003, 0.1, false, 0.6);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 2);
  ASSERT_EQ(c.refusal, "");
  EXPECT_LT(recovery(rec, c, truth).rms, 0.0005);
  EXPECT_LT(levelling_residual(rec, c), 0.001);
}

TEST(RangeBias, ATiltedFloorIsRefused) {
  const Recording rec = record(radial(0.005, 0.03), 30, 0, 0, false, 2.0);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 1);
  EXPECT_NE(c.refusal.find("deg (median over frames) against up [0, 1, 0]; the fit needs a floor within 1 deg of level"),
            std::string::npos) << c.refusal;
}

TEST(RangeBias, ATableLookingAlongMinusZHasTheSameAngles) {
  DepthSequence seq;
  seq.width = 3;
  seq.height = 1;
  seq.rays = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0.3f, 0, 1).normalized(), Eigen::Vector3f(0.6f, 0, 1).normalized()};
  const std::vector<Eigen::Vector2f> plus = ray_angles(seq);
  for (auto& r : seq.rays) r.z() = -r.z();
  const std::vector<Eigen::Vector2f> minus = ray_angles(seq);
  for (std::size_t i = 0; i < plus.size(); ++i) EXPECT_FLOAT_EQ(plus[i].x(), minus[i].x());
  EXPECT_FLOAT_EQ(plus[2].x(), 1.0f);
  // atan(0.3) / atan(0.6): the angle itself, not its tangent.
  EXPECT_NEAR(plus[1].x(), std::atan(0.3) / std::atan(0.6), 1e-6);
}

TEST(RangeBias, TheTableCorrectsAlongTheRayForZDepthToo) {
  DepthSequence seq;
  seq.width = 2;
  seq.height = 1;
  // An axis ray and one 30 degrees off it, stored unnormalised as a z-depth table would (z = 1).
  seq.rays = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(std::tan(M_PI / 6), 0, 1)};
  const std::vector<float> t = bias_table(seq, radial_field({0.005, 0.03}).per_pixel(seq));
  // metres * |ray| is the range: taking t off the depth takes 5 mm and 35 mm off the ranges.
  EXPECT_NEAR(t[0] * seq.rays[0].norm(), 0.005, 1e-7);
  EXPECT_NEAR(t[1] * seq.rays[1].norm(), 0.035, 1e-7);
}

TEST(RangeTable, LinearBetweenItsKnotsAndHeldBeyondItsEnds) {
  RangeTable t;
  EXPECT_EQ(t.at(2.0), 0.0);  // none: no bias
  for (int k = 0; k < RangeTable::kKnots; ++k) t.bias.push_back(0.002 + 0.001 * k);
  EXPECT_NEAR(t.at(1.0), 0.002, 1e-12);
  EXPECT_NEAR(t.at(1.3), 0.0035, 1e-12);  // halfway from the 1.2 m knot to the 1.4 m one
  EXPECT_NEAR(t.at(3.4), 0.014, 1e-12);
  EXPECT_NEAR(t.at(0.5), 0.002, 1e-12);  // the end knots' values beyond them
  EXPECT_NEAR(t.at(9.0), 0.014, 1e-12);
  RangeTable sum;
  sum.add(t);
  sum.add(t);
  EXPECT_NEAR(sum.at(1.3), 0.007, 1e-12);
}

TEST(RangeTable, TheFusionTakesItOffAlongTheRayForZDepthToo) {
  DepthSequence seq;
  seq.width = 2;
  seq.height = 1;
  seq.depth_scale = 0.001;
  seq.rays = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(std::tan(M_PI / 6), 0, 1)};  // z-depth: z = 1
  seq.frames.push_back({0, Eigen::Isometry3d::Identity(), "frame 0"});
  DepthImage im;
  im.depth = {2000, 2000};  // 2 m deep: ranges 2 m and 2.309 m
  FusionOptions o;
  o.min_range = 0.5;
  o.max_range = 4;
  o.range_table.bias.assign(RangeTable::kKnots, 0.004);  // every range 4 mm too long
  o.range_table.bias[7] = 0.010;                          // but 10 mm at 2.4 m
  std::vector<Eigen::Vector3f> out;
  unproject_frame(seq, 0, im, o, ray_norms(seq), {}, Eigen::Isometry3d::Identity(), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].norm(), 2.0 - 0.004, 1e-5);
  // 2.309 m falls between the 2.2 m knot (4 mm) and the 2.4 m one (10 mm), 0.547 of the way: 7.28 mm.
  const double range = 2.0 / std::cos(M_PI / 6), w = (range - 2.2) / 0.2;
  EXPECT_NEAR(out[1].norm(), range - ((1 - w) * 0.004 + w * 0.010), 2e-5);
}

}  // namespace
}  // namespace cellmap::mapping
