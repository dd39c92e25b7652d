#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "cellmap/kit/kdtree.hpp"

namespace cellmap::kit {
namespace {

struct Cloud {
  std::vector<Eigen::Vector3f> ref, queries;
};

// A flat slab (far from cubic, like a floor scan) and queries around and beyond it.
Cloud cloud() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  Cloud c;
  c.ref.resize(3000);
  c.queries.resize(400);
  for (auto& p : c.ref) p = {u(rng), u(rng), u(rng) * 0.1f};
  for (auto& p : c.queries) p = {u(rng) * 1.5f, u(rng) * 1.5f, u(rng)};
  return c;
}

std::vector<float> sorted_distances(const Cloud& c, const Eigen::Vector3f& q) {
  std::vector<float> d;
  for (const auto& r : c.ref) d.push_back((r - q).squaredNorm());
  std::sort(d.begin(), d.end());
  return d;
}

TEST(KdTree, NearestMatchesBruteForceWithAndWithoutABound) {
  const Cloud c = cloud();
  const KdTree tree(c.ref);
  for (const auto& q : c.queries) {
    const float best = sorted_distances(c, q).front();
    const auto hit = tree.nearest(q);
    ASSERT_FLOAT_EQ(hit.dist2, best);
    ASSERT_FLOAT_EQ((c.ref[hit.index] - q).squaredNorm(), best);
    const auto bounded = tree.nearest(q, 0.01f);
    if (best < 0.01f) ASSERT_FLOAT_EQ(bounded.dist2, best);
    else ASSERT_EQ(bounded.index, -1);
  }
}

TEST(KdTree, RadiusAndKnnMatchBruteForce) {
  const Cloud c = cloud();
  const KdTree tree(c.ref, 8);
  std::vector<std::int32_t> in;
  std::vector<KdTree::Hit> knn;
  for (const auto& q : c.queries) {
    const auto d = sorted_distances(c, q);
    in.clear();
    tree.radius(q, 0.2f, in);
    ASSERT_EQ(in.size(), static_cast<std::size_t>(std::upper_bound(d.begin(), d.end(), 0.04f) - d.begin()));
    tree.knn(q, 10, knn);
    ASSERT_EQ(knn.size(), 10u);
    for (int k = 0; k < 10; ++k) {
      ASSERT_FLOAT_EQ(knn[k].dist2, d[k]);
      ASSERT_FLOAT_EQ((c.ref[knn[k].index] - q).squaredNorm(), d[k]);
    }
  }
}

TEST(KdTree, EmptyAndTinyTrees) {
  const KdTree none(std::vector<Eigen::Vector3f>{});
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.nearest(Eigen::Vector3f::Zero()).index, -1);
  std::vector<KdTree::Hit> knn;
  none.knn(Eigen::Vector3f::Zero(), 3, knn);
  EXPECT_TRUE(knn.empty());
  const KdTree two({{0, 0, 0}, {1, 0, 0}});
  two.knn(Eigen::Vector3f(0.9f, 0, 0), 5, knn);
  ASSERT_EQ(knn.size(), 2u);
  EXPECT_EQ(knn[0].index, 1);
  EXPECT_EQ(knn[1].index, 0);
}

}  // namespace
}  // namespace cellmap::kit
