#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "cellmap/kit/icp.hpp"
#include "cellmap/kit/kdtree.hpp"

namespace cellmap::kit {
namespace {

// One point-to-plane Gauss-Newton step of a noisy, shifted plane-and-box scene onto itself, with `threads`.
NormalEquations step(int threads) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> noise(0, 0.003f);
  std::vector<Eigen::Vector3f> target, normals, source;
  for (int i = 0; i < 60000; ++i) {
    const bool floor = i % 3 != 0;
    target.emplace_back(floor ? Eigen::Vector3f(2 * u(rng), 2 * u(rng), 0) : Eigen::Vector3f(0, 2 * u(rng), u(rng)));
    normals.push_back(floor ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX());
  }
  for (const auto& p : target)
    source.push_back(p + Eigen::Vector3f(0.01f, -0.02f, 0.005f) + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
  const KdTree tree(target);
  return accumulate(static_cast<std::int64_t>(source.size()), threads, [&](std::int64_t i, NormalEquations& acc) {
    const auto hit = tree.nearest(source[i], 0.05f * 0.05f);
    if (hit.index < 0) return;
    const Eigen::Vector3d x = source[i].cast<double>(), n = normals[hit.index].cast<double>();
    const Eigen::Vector3d e = x - target[hit.index].cast<double>();
    acc.add_plane(x, n, n.dot(e), 1.0 / (1.0 + e.squaredNorm() / 1e-4));
    acc.add_point(x, e, 0.1);
  });
}

TEST(Icp, NormalEquationsAreBitIdenticalForOneAndTwoThreads) {
  const NormalEquations one = step(1), two = step(2);
  ASSERT_GT(one.pairs, 50000u);
  EXPECT_EQ(one.pairs, two.pairs);
  EXPECT_EQ(std::memcmp(one.H.data(), two.H.data(), sizeof(double) * 36), 0);
  EXPECT_EQ(std::memcmp(one.g.data(), two.g.data(), sizeof(double) * 6), 0);
  // And the step points back along the (0.01, -0.02, 0.005) shift's constrained directions (x and z: the floor
  // and the wall leave y free).
  Mat6 H = one.H;
  H.diagonal().array() += 1e-9;
  const Vec6 x = H.ldlt().solve(-one.g);
  EXPECT_LT(x[3], -0.004);
  EXPECT_LT(x[5], -0.002);
}

TEST(Icp, StepTransformIsExactForLargeAngles) {
  Vec6 x;
  x << 0, 0, M_PI / 2, 1, 2, 3;
  const Eigen::Isometry3d T = step_transform(x);
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(step_transform(Vec6::Zero()).isApprox(Eigen::Isometry3d::Identity()));
}

}  // namespace
}  // namespace cellmap::kit
