// The floor calibration of the long-throw range bias, on a floor ray-cast here: a headset walks around a box
// standing on a level floor (world y up, as HoloLens), its ranges too long by a known offset and edge term, with
// range noise, millimetre rounding and per-frame pose errors like a head tracker's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "depth_fusion.hpp"
#include "range_bias.hpp"
#include "test_util.hpp"

namespace cellmap::mapping {
namespace {

constexpr double kFloorY = -1.6;  // the floor, 1.6 m below the world origin (the first head position)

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

Recording record(const RangeBias& bias, int frames, double pose_height_std, double pose_turn_deg, bool look_up = false,
                 double floor_slope_deg = 0, std::uint64_t seed = 7) {
  const double slope = std::tan(floor_slope_deg * M_PI / 180);
  const int W = 120, H = 96;
  auto seq = std::make_shared<DepthSequence>();
  seq->width = W;
  seq->height = H;
  seq->rays = pinhole_rays(W, H);
  const std::vector<float> edge = edge_factors(*seq);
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
      const double measured = t + bias.offset + bias.edge * edge[i] + 0.0025 * g(rng);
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

TEST(RangeBias, TheFloorTellsTheOffsetAndTheEdgeTerm) {
  const RangeBias truth{0.005, 0.03};
  const Recording rec = record(truth, 60, 0.003, 0.1);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 2);
  EXPECT_NEAR(c.bias.offset, truth.offset, 0.0005);
  EXPECT_NEAR(c.bias.edge, truth.edge, 0.001);
  EXPECT_LT(c.sigma_offset, 0.001);
  EXPECT_EQ(c.frames, 60u);
  EXPECT_LT(c.tilt_deg, 0.5);
  // Each frame's height error is read off its floor: what is left is under a millimetre.
  EXPECT_LT(levelling_residual(rec, c), 0.001);
}

TEST(RangeBias, TheCorrectedFloorIsWhereItIs) {
  const RangeBias truth{0.005, 0.03};
  const Recording rec = record(truth, 40, 0, 0);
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
  o.range_bias = calibrate_on_floor(*rec.seq, {}, 2).bias;
  const auto [corrected, corrected_rms] = floor_of(o);
  EXPECT_LT(raw, -0.008);  // the bias puts the floor centimetres low towards the image edges
  EXPECT_NEAR(corrected, 0.0, 0.0005);
  // Not a mean that cancels: the floor is flat again, down to the range noise along the rays (2.5 mm).
  EXPECT_GT(raw_rms, 0.01);
  EXPECT_LT(corrected_rms, 0.0025);
}

TEST(RangeBias, NoFloorInViewIsSaid) {
  const Recording rec = record({0.005, 0.03}, 20, 0, 0, /*look_up=*/true);
  EXPECT_EQ(test::error_of([&] { calibrate_on_floor(*rec.seq, {}, 1); }).rfind("calibrate_range floor: no floor seen: ", 0),
            0u);
}

TEST(RangeBias, AWrongUpIsSaid) {
  const Recording rec = record({0.005, 0.03}, 20, 0, 0);
  FloorCalibrationOptions o;
  o.up = {1, 0, 0};
  const std::string e = test::error_of([&] { calibrate_on_floor(*rec.seq, o, 1); });
  EXPECT_EQ(e.rfind("calibrate_range floor: no floor seen: ", 0), 0u) << e;
  EXPECT_NE(e.find("check `up`"), std::string::npos) << e;
}

TEST(RangeBias, ASlopingFloorIsNotTakenForPoseErrors) {
  // 0.6 degrees up along x: the floor under the walk's 2 m circle rises and falls by 2 cm.
  const Recording rec = record({0.005, 0.03}, 60, 0.003, 0.1, false, 0.6);
  const FloorCalibration c = calibrate_on_floor(*rec.seq, {}, 2);
  EXPECT_NEAR(c.bias.offset, 0.005, 0.0005);
  EXPECT_NEAR(c.bias.edge, 0.03, 0.001);
  EXPECT_LT(levelling_residual(rec, c), 0.001);
}

TEST(RangeBias, ATiltedFloorIsRefused) {
  const Recording rec = record({0.005, 0.03}, 30, 0, 0, false, 2.0);
  const std::string e = test::error_of([&] { calibrate_on_floor(*rec.seq, {}, 1); });
  EXPECT_NE(e.find("deg (median over frames) against up [0, 1, 0]; the fit needs a floor within 1 deg of level"),
            std::string::npos) << e;
}

TEST(RangeBias, ATableLookingAlongMinusZHasTheSameEdge) {
  DepthSequence seq;
  seq.width = 3;
  seq.height = 1;
  seq.rays = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0.3f, 0, 1).normalized(), Eigen::Vector3f(0.6f, 0, 1).normalized()};
  const std::vector<float> plus = edge_factors(seq);
  for (auto& r : seq.rays) r.z() = -r.z();
  const std::vector<float> minus = edge_factors(seq);
  for (std::size_t i = 0; i < plus.size(); ++i) EXPECT_FLOAT_EQ(plus[i], minus[i]);
  EXPECT_FLOAT_EQ(plus[2], 1.0f);
}

TEST(RangeBias, TheTableCorrectsAlongTheRayForZDepthToo) {
  DepthSequence seq;
  seq.width = 2;
  seq.height = 1;
  // An axis ray and one 30 degrees off it, stored unnormalised as a z-depth table would (z = 1).
  seq.rays = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(std::tan(M_PI / 6), 0, 1)};
  const std::vector<float> f = edge_factors(seq);
  EXPECT_FLOAT_EQ(f[0], 0.0f);
  EXPECT_FLOAT_EQ(f[1], 1.0f);
  const std::vector<float> t = bias_table(seq, {0.005, 0.03});
  // metres * |ray| is the range: taking t off the depth takes 5 mm and 35 mm off the ranges.
  EXPECT_NEAR(t[0] * seq.rays[0].norm(), 0.005, 1e-7);
  EXPECT_NEAR(t[1] * seq.rays[1].norm(), 0.035, 1e-7);
}

}  // namespace
}  // namespace cellmap::mapping
