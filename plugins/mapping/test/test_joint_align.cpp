// The joint alignment of a walk's frames, on a walk ray-cast here: a headset goes round two boxes (one turned) on a
// level floor (world y up, as HoloLens), with range noise and millimetre rounding, and every reported pose off the
// true one by a known error about the camera, as a head tracker's is.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "depth_fusion.hpp"
#include "joint_align.hpp"

namespace cellmap::mapping {
namespace {

constexpr double kFloorY = -1.6;
constexpr int kW = 160, kH = 128;

struct Box {
  Eigen::Isometry3d world_from_box;  // centred at the origin of its own frame
  Eigen::Vector3d half;
};

// Range along a unit ray `d` from `o` to the nearest of the floor and the boxes; 0 when nothing is hit.
double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const std::vector<Box>& boxes) {
  double best = d.y() < -1e-6 ? (kFloorY - o.y()) / d.y() : 0;
  for (const Box& b : boxes) {
    const Eigen::Vector3d lo = b.world_from_box.inverse() * o, ld = b.world_from_box.linear().transpose() * d;
    double t0 = 0, t1 = 1e9;
    bool miss = false;
    for (int k = 0; k < 3 && !miss; ++k) {
      if (std::abs(ld[k]) < 1e-12) {
        miss = std::abs(lo[k]) > b.half[k];
        continue;
      }
      double a = (-b.half[k] - lo[k]) / ld[k], c = (b.half[k] - lo[k]) / ld[k];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
    }
    if (!miss && t0 <= t1 && t0 > 0 && (best == 0 || t0 < best)) best = t0;
  }
  return best;
}

struct Walk {
  std::shared_ptr<DepthSequence> seq;  // with the reported poses
  std::vector<Eigen::Isometry3d> truth;
  std::vector<std::vector<double>> range;  // per frame and pixel, the true range (0: nothing hit)
};

// `frames` views from 2.2 m around the boxes, 300 degrees of a circle; reported = truth with a turn about the
// camera of `turn_deg` and a shift of `shift` m per axis (normal, seeded). Ranges read too long by `offset` plus a
// gradient from 0 at the top row to `rows` at the bottom one, and by `wiggle` sin(2 pi range / 1.2 m) (a
// time-of-flight camera's wiggling error, the same at every pixel), and by `scale` times the range.
// `swing`: the walk's distance from the boxes swings by this (m) about its 2.2 m, and its height by half of it.
Walk walk(int frames, double turn_deg, double shift, double offset = 0, double rows = 0, std::uint64_t seed = 3,
          double wiggle = 0, double swing = 0, double scale = 0) {
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  turned.translation() = Eigen::Vector3d(0.45, kFloorY + 0.6, 0.3);
  Eigen::Isometry3d upright = Eigen::Isometry3d::Identity();
  upright.translation() = Eigen::Vector3d(-0.2, kFloorY + 0.3, -0.1);
  const std::vector<Box> boxes = {{upright, {0.3, 0.3, 0.4}}, {turned, {0.12, 0.6, 0.2}}};
  auto seq = std::make_shared<DepthSequence>();
  seq->width = kW;
  seq->height = kH;
  const double fx = (kW / 2.0) / std::tan(35.0 * M_PI / 180), fy = (kH / 2.0) / std::tan(28.0 * M_PI / 180);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u)
      seq->rays.push_back(
          Eigen::Vector3d((u + 0.5 - kW / 2.0) / fx, (v + 0.5 - kH / 2.0) / fy, 1).normalized().cast<float>());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  auto images = std::make_shared<std::vector<std::vector<std::uint16_t>>>();
  Walk w;
  for (int f = 0; f < frames; ++f) {
    const double a = (300.0 * f / frames) * M_PI / 180;
    const double radius = 2.2 + swing * std::sin(5 * a);
    const Eigen::Vector3d head(radius * std::cos(a), 0.05 * std::sin(3 * a) + 0.5 * swing * std::cos(4 * a),
                               radius * std::sin(a));
    const Eigen::Vector3d target(0, kFloorY + 0.4, 0), up(0, 1, 0);
    const Eigen::Vector3d z = (target - head).normalized(), x = z.cross(-up).normalized(), y = z.cross(x);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = y;
    T.linear().col(2) = z;
    T.translation() = head;
    std::vector<std::uint16_t> depth(static_cast<std::size_t>(kW) * kH, 0);
    std::vector<double>& truth_range = w.range.emplace_back(depth.size(), 0.0);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const double t = cast(head, T.linear() * seq->rays[i].cast<double>(), boxes);
      truth_range[i] = t;
      const double bias = offset + rows * static_cast<double>(i / kW) / (kH - 1) +
                          wiggle * std::sin(2 * M_PI * t / 1.2) + scale * t;
      if (t > 0)
        depth[i] = static_cast<std::uint16_t>(std::clamp(std::lround((t + bias + 0.002 * g(rng)) * 1000), 0L, 65535L));
    }
    images->push_back(std::move(depth));
    Eigen::Isometry3d reported = T;
    const Eigen::Vector3d e(g(rng), g(rng), g(rng));
    reported.linear() =
        Eigen::AngleAxisd(turn_deg * M_PI / 180 * e.norm(), e.normalized()).toRotationMatrix() * T.linear();
    reported.translation() += shift * Eigen::Vector3d(g(rng), g(rng), g(rng));
    w.truth.push_back(T);
    seq->frames.push_back({f, reported, "frame " + std::to_string(f)});
  }
  seq->load = [images](std::size_t i, DepthImage& out) { out.depth = (*images)[i]; };
  w.seq = seq;
  return w;
}

FusionOptions near() {
  FusionOptions f;
  f.min_range = 0.5;
  f.max_range = 4.0;
  return f;
}

// The poses' error against the truth, RMS over the frames: where a point 2 m ahead of the camera lands (so the
// turn counts in), and the turn alone.
struct Error {
  double ahead_mm = 0, turn_deg = 0;
};
Error pose_error(const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Isometry3d>& truth) {
  Error e;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d ahead = truth[i] * Eigen::Vector3d(0, 0, 2);
    e.ahead_mm += (poses[i] * (truth[i].inverse() * ahead) - ahead).squaredNorm();
    const double turn = Eigen::AngleAxisd(poses[i].linear() * truth[i].linear().transpose()).angle() * 180 / M_PI;
    e.turn_deg += turn * turn;
  }
  e.ahead_mm = 1000 * std::sqrt(e.ahead_mm / poses.size());
  e.turn_deg = std::sqrt(e.turn_deg / poses.size());
  return e;
}

TEST(JointAlign, BringsAWalksFramesBackTogether) {
  // 0.2 deg and 3 mm per axis: about twice the sim's per-frame jitter.
  const Walk w = walk(24, 0.2, 0.003);
  std::vector<Eigen::Isometry3d> reported;
  for (const auto& f : w.seq->frames) reported.push_back(f.camera_to_world);
  const Error before = pose_error(reported, w.truth);
  const JointAlignResult r = joint_align(*w.seq, near(), JointAlignOptions{}, 2);
  const Error after = pose_error(r.poses, w.truth);
  // Measured: 11.3 mm / 0.39 deg before, 3.3 mm / 0.052 deg after; the frames' disagreement 8.4 mm -> 1.7 mm.
  EXPECT_GT(before.ahead_mm, 8.0);
  EXPECT_LT(after.ahead_mm, 0.5 * before.ahead_mm);
  EXPECT_LT(after.turn_deg, 0.5 * before.turn_deg);
  EXPECT_LT(r.residual_after, 0.8 * r.residual_before);
  EXPECT_EQ(r.unlinked, 0u);
  EXPECT_EQ(r.links, 24u * JointAlignOptions{}.neighbours);
  std::printf("pose error %.2f mm / %.3f deg -> %.2f mm / %.3f deg; disagreement %.2f -> %.2f mm\n", before.ahead_mm,
              before.turn_deg, after.ahead_mm, after.turn_deg, 1000 * r.residual_before, 1000 * r.residual_after);
}

TEST(JointAlign, TruePosesStayWhereTheyAre) {
  const Walk w = walk(24, 0, 0);
  const JointAlignResult r = joint_align(*w.seq, near(), JointAlignOptions{}, 2);
  const Error after = pose_error(r.poses, w.truth);
  // Measured: 0.77 mm / 0.032 deg (the range noise and rounding move them that much).
  EXPECT_LT(after.ahead_mm, 1.5);
  EXPECT_LT(after.turn_deg, 0.05);
  std::printf("true poses moved %.2f mm / %.3f deg\n", after.ahead_mm, after.turn_deg);
}

TEST(JointAlign, TheResultDoesNotDependOnTheThreads) {
  const Walk w = walk(12, 0.2, 0.003);
  const JointAlignResult one = joint_align(*w.seq, near(), JointAlignOptions{}, 1);
  const JointAlignResult two = joint_align(*w.seq, near(), JointAlignOptions{}, 2);
  ASSERT_EQ(one.poses.size(), two.poses.size());
  for (std::size_t i = 0; i < one.poses.size(); ++i)
    EXPECT_EQ(one.poses[i].matrix(), two.poses[i].matrix()) << "frame " << i;
  EXPECT_EQ(one.range_bias, two.range_bias);
}

TEST(JointAlign, ARangeBiasIsNotTakenForPoseErrors) {
  // Ranges 6 mm too long, 6 to 16 mm from the top row to the bottom, which no fusion option took off: frames that see
  // a surface at other pixels disagree about it by several mm, which moving the frames would hide.
  const Walk w = walk(24, 0.2, 0.003, 0.006, 0.010);
  std::vector<Eigen::Isometry3d> reported;
  for (const auto& f : w.seq->frames) reported.push_back(f.camera_to_world);
  const Error before = pose_error(reported, w.truth);
  const JointAlignResult r = joint_align(*w.seq, near(), JointAlignOptions{}, 2);
  const Error after = pose_error(r.poses, w.truth);
  // Measured: 11.3 mm / 0.39 deg before, 3.5 mm / 0.063 deg after; the field at the image centre 11.6 mm (true 11),
  // at the top row 7.4 mm (6) and at the bottom 13.3 (16): a gradient down the image is partly a pitch of every frame,
  // which the poses' prior lets through, so it comes out weaker; the offset, which no turn or shift makes, does not.
  EXPECT_LT(after.ahead_mm, 0.5 * before.ahead_mm);
  EXPECT_LT(after.turn_deg, 0.5 * before.turn_deg);
  EXPECT_NEAR(r.range_bias_centre, 0.011, 0.0015);
  EXPECT_LT(r.range_bias[kW / 2], r.range_bias[(kH - 1) * kW + kW / 2] - 0.003);
  std::printf("pose error %.2f mm / %.3f deg -> %.2f mm / %.3f deg; bias centre %.2f mm, top %.2f, bottom %.2f\n",
              before.ahead_mm, before.turn_deg, after.ahead_mm, after.turn_deg, 1000 * r.range_bias_centre,
              1000 * r.range_bias[kW / 2], 1000 * r.range_bias[(kH - 1) * kW + kW / 2]);
}

// How far the walk's points, fused as the alignment says (its poses, its field and its table taken off the ranges),
// lie from where they are: RMS over every pixel of every frame, in mm.
double map_error_mm(const Walk& w, const JointAlignResult& r) {
  FusionOptions o = near();
  o.range_table = r.range_table;
  const std::vector<float> norms = ray_norms(*w.seq), bias = bias_table(*w.seq, r.range_bias);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < w.seq->frames.size(); ++f) {
    DepthImage im;
    w.seq->load(f, im);
    std::vector<Eigen::Vector3f> points;
    unproject_frame(*w.seq, f, im, o, norms, bias, r.poses[f], points);
    std::size_t at = 0;  // the points come pixel by pixel, those in range
    for (std::size_t i = 0; i < im.depth.size(); ++i) {
      const double range = im.depth[i] * w.seq->depth_scale * norms[i];
      if (im.depth[i] == 0 || range < o.min_range || range > o.max_range) continue;
      const Eigen::Vector3d truth = w.truth[f] * (w.range[f][i] * w.seq->rays[i].cast<double>());
      const double e2 = (points.at(at++).cast<double>() - truth).squaredNorm();
      sum += e2;
      ++n;
    }
  }
  return 1000 * std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, n)));
}

TEST(JointAlign, ABiasOfTheRangeAloneIsTakenOffAsATableWhereTheWalkTellsIt) {
  // A 4 mm wiggle over a 1.2 m period of the range, which no field over the image holds, on a walk whose distance
  // from the boxes swings from 1.7 to 2.7 m.
  const auto truth = [](double range) { return 0.004 * std::sin(2 * M_PI * range / 1.2); };
  const Walk w = walk(24, 0.2, 0.003, 0, 0, 3, 0.004, 0.5);
  JointAlignOptions test_only;  // table_share 1: the test is made, its table never taken
  const JointAlignResult plain = joint_align(*w.seq, near(), test_only, 2);
  JointAlignOptions taken;
  taken.table_share = 0.15;
  const JointAlignResult r = joint_align(*w.seq, near(), taken, 2);
  EXPECT_TRUE(plain.range_table.empty());
  EXPECT_EQ(r.range_share, plain.range_share);  // the same test either way
  EXPECT_GT(r.range_share, 0.15);
  EXPECT_LT(r.table_correlation, 0.93);
  ASSERT_EQ(r.range_table.bias.size(), static_cast<std::size_t>(RangeTable::kKnots));
  // The table follows the wiggle where the walk's ranges lie: its steps between knots, since its mean and slope
  // over those ranges are held at zero.
  for (double a = 2.0; a < 2.85; a += 0.2)
    EXPECT_NEAR(r.range_table.at(a + 0.2) - r.range_table.at(a), truth(a + 0.2) - truth(a), 0.002) << a << " m";
  // And the map comes out nearer the truth than the alignment's own, which took a share of the wiggle into the
  // poses and the field (measured: 6.51 mm RMS against 7.35).
  const double with = map_error_mm(w, r), without = map_error_mm(w, plain);
  EXPECT_LT(with, without);
  std::printf("swinging walk: range share %.2f, correlation %.3f; the map %.2f mm RMS from the truth with the "
              "table, %.2f mm without\n", r.range_share, r.table_correlation, with, without);
}

TEST(JointAlign, ARangeBiasAWalkCannotTellFromTheFieldIsLeftToTheDoubt) {
  // The same wiggle on the walk that keeps its 2.2 m: every frame sees each range at one row, and the table traded
  // against the field's terms in the rows (taken, the map came out 8.64 mm RMS from the truth, against 6.76 mm).
  // The test still finds the bias, for robot.register's max_range_share; the table is not taken. Measured over the
  // walk's swing (table_correlation 1.1: always taken): 0 m, correlation 0.961, the map 8.64 mm with the table and
  // 6.76 without; 0.2 m, 0.951, 6.91 and 5.65; 0.3 m, 0.939, 6.44 and 5.76; 0.4 m, 0.929, 4.53 and 5.43; 0.5 m,
  // 0.924, 6.51 and 7.35. The bound, 0.93, is where the table begins to help.
  const Walk w = walk(24, 0.2, 0.003, 0, 0, 3, 0.004);
  JointAlignOptions taken;
  taken.table_share = 0.15;
  const JointAlignResult r = joint_align(*w.seq, near(), taken, 2);
  EXPECT_GT(r.range_share, 0.15);
  EXPECT_GE(r.table_correlation, 0.93);
  EXPECT_TRUE(r.range_table.empty());
  // A walk without such a bias: the test finds little, and the alignment stays its own.
  const Walk clean = walk(24, 0.2, 0.003, 0.006, 0.010, 3, 0, 0.5);
  const JointAlignResult c = joint_align(*clean.seq, near(), taken, 2);
  EXPECT_LT(c.range_share, 0.15);
  EXPECT_TRUE(c.range_table.empty());
  std::printf("a walk at one distance: share %.2f, correlation %.3f; without the wiggle: share %.2f\n",
              r.range_share, r.table_correlation, c.range_share);
}

TEST(JointAlign, ARangeScaleTheFramesExplainEitherWayIsTakenOffByHowFarItWouldMoveTheMap) {
  // Every range 1% too long (a time-of-flight clock's scale error), on the walk that swings from 1.7 to 2.7 m, with
  // two seeds of its noise and pose errors: the table of the range explains little more of the frames'
  // disagreement than the alignment's own field and poses do, but the two solutions put the map several mm apart,
  // and the table's is the better one. Measured over seeds 3, 5, 7 and 11: share 0.03-0.04, the move 6.15-6.67 mm,
  // the map 7.2-7.8 mm RMS from the truth with the table against 11.8-13.3 mm. At 0.7% the move is 4.74-5.18 mm,
  // at the bound: taken on seed 3 alone (5.32 against 7.92 mm).
  JointAlignOptions shipped;  // mapping.depth_fuser's defaults
  shipped.table_share = 0.15;
  shipped.table_moves = 0.005;
  JointAlignOptions by_share = shipped;
  by_share.table_moves = std::numeric_limits<double>::infinity();
  for (const std::uint64_t seed : {3, 7}) {
    const Walk w = walk(24, 0.2, 0.003, 0, 0, seed, 0, 0.5, 0.01);
    const JointAlignResult r = joint_align(*w.seq, near(), shipped, 2);
    const JointAlignResult plain = joint_align(*w.seq, near(), by_share, 2);
    EXPECT_LT(r.range_share, 0.15) << "seed " << seed;
    EXPECT_GT(r.table_moves, 0.0055) << "seed " << seed;
    EXPECT_EQ(r.table_moves, plain.table_moves) << "seed " << seed;  // the same test either way
    EXPECT_FALSE(r.range_table.empty()) << "seed " << seed;
    EXPECT_TRUE(plain.range_table.empty()) << "seed " << seed;
    const double with = map_error_mm(w, r), without = map_error_mm(w, plain);
    EXPECT_LT(with, 0.75 * without) << "seed " << seed;
    // Without the scale error the table would move the map by about 1 mm, and is left out (measured: 0.46-0.96 mm
    // over the four seeds).
    const Walk clean = walk(24, 0.2, 0.003, 0, 0, seed, 0, 0.5);
    const JointAlignResult c = joint_align(*clean.seq, near(), shipped, 2);
    EXPECT_LT(c.table_moves, 0.002) << "seed " << seed;
    EXPECT_TRUE(c.range_table.empty()) << "seed " << seed;
    std::printf("seed %d, a 1%% range scale: share %.2f, the table moves the map %.2f mm, the map %.2f mm RMS from "
                "the truth with it, %.2f without; without the scale error it moves it %.2f mm\n",
                static_cast<int>(seed), r.range_share, 1e3 * r.table_moves, with, without, 1e3 * c.table_moves);
  }
  // On the walk that keeps its distance the move is as large (measured: 6.99 mm), but the walk cannot tell the table
  // from the field (correlation 0.96), and the table is not taken.
  const Walk level = walk(24, 0.2, 0.003, 0, 0, 3, 0, 0, 0.01);
  const JointAlignResult l = joint_align(*level.seq, near(), shipped, 2);
  EXPECT_GT(l.table_moves, 0.005);
  EXPECT_GE(l.table_correlation, 0.93);
  EXPECT_TRUE(l.range_table.empty());
  std::printf("at one distance: the move %.2f mm, correlation %.3f\n", 1e3 * l.table_moves, l.table_correlation);
}

TEST(JointAlign, AFewFramesSpreadOverTheWalkRecoverItsField) {
  // The biased walk above, 36 frames of which 9 are aligned: the field those show is the whole walk's.
  const Walk w = walk(36, 0.2, 0.003, 0.006, 0.010);
  JointAlignOptions o;
  o.frames = 9;
  const JointAlignResult r = joint_align(*w.seq, near(), o, 2);
  ASSERT_EQ(r.poses.size(), 36u);
  EXPECT_EQ(r.aligned, 9u);
  // 40 degrees apart, a frame overlaps fewer than six others enough (measured: 32 links).
  EXPECT_EQ(r.unlinked, 0u);
  EXPECT_GE(r.links, 9u * 3);
  // Every 35/8-th frame, rounded: 0, 4, 9, ..., 35. The others keep their device pose.
  std::vector<Eigen::Isometry3d> reported, aligned_truth, aligned_reported, aligned_poses;
  for (std::size_t i = 0; i < 36; ++i) {
    const Eigen::Isometry3d& device = w.seq->frames[i].camera_to_world;
    const bool chosen = i == 0 || i == 35 || i == 4 || i == 9 || i == 13 || i == 18 || i == 22 || i == 26 || i == 31;
    if (!chosen) {
      EXPECT_EQ(r.poses[i].matrix(), device.matrix()) << "frame " << i;
      EXPECT_EQ(r.translation[i], 0.0) << "frame " << i;
      continue;
    }
    EXPECT_NE(r.poses[i].matrix(), device.matrix()) << "frame " << i;
    aligned_truth.push_back(w.truth[i]);
    aligned_reported.push_back(device);
    aligned_poses.push_back(r.poses[i]);
  }
  ASSERT_EQ(aligned_poses.size(), 9u);
  const Error before = pose_error(aligned_reported, aligned_truth);
  const Error after = pose_error(aligned_poses, aligned_truth);
  // Measured: the 9 frames' error 12.0 mm / 0.35 deg -> 3.4 mm / 0.074 deg; the field 10.1 mm at the centre (true
  // 11; 11.6 with all 24 frames of the walk above), 6.4 at the top row (6) and 10.6 at the bottom (16).
  EXPECT_LT(after.ahead_mm, 0.5 * before.ahead_mm);
  EXPECT_NEAR(r.range_bias_centre, 0.011, 0.0015);
  EXPECT_LT(r.range_bias[kW / 2], r.range_bias[(kH - 1) * kW + kW / 2] - 0.003);
  // With the poses pinned, the field alone: on these poses the field would take up their errors, so on the true ones.
  o.sigma_translation = 1e-5;
  o.sigma_rotation_deg = 1e-4;
  const JointAlignResult pinned = joint_align(*walk(36, 0, 0, 0.006, 0.010).seq, near(), o, 2);
  // Measured: 10.3 mm at the centre, 5.6 at the top, 11.8 at the bottom.
  EXPECT_NEAR(pinned.range_bias_centre, 0.011, 0.0015);
  EXPECT_LT(pinned.range_bias[kW / 2], pinned.range_bias[(kH - 1) * kW + kW / 2] - 0.003);
  std::printf("9 of 36 aligned: pose error %.2f mm / %.3f deg -> %.2f mm / %.3f deg; bias centre %.2f mm, top %.2f, "
              "bottom %.2f; pinned: centre %.2f, top %.2f, bottom %.2f\n",
              before.ahead_mm, before.turn_deg, after.ahead_mm, after.turn_deg, 1000 * r.range_bias_centre,
              1000 * r.range_bias[kW / 2], 1000 * r.range_bias[(kH - 1) * kW + kW / 2],
              1000 * pinned.range_bias_centre, 1000 * pinned.range_bias[kW / 2],
              1000 * pinned.range_bias[(kH - 1) * kW + kW / 2]);
}

}  // namespace
}  // namespace cellmap::mapping

