#include "cellmap/engine/node_cache.hpp"

#include "harness.hpp"
#include "node_key.hpp"
#include "staging.hpp"
#include "value_codec.hpp"
#include "cellmap/types/robot.hpp"

using cellmap::testing::Harness;
namespace fs = std::filesystem;
namespace eng = cellmap::engine;

// Runs the graph as Engine::run does with a cache: keys first, values from the cache where the key matches,
// the new values remembered once the files are committed.
class NodeCacheTest : public Harness {
 protected:
  eng::RunResult run(std::vector<eng::Override> sets = {}) {
    auto e = errors("g.yaml", sets);
    EXPECT_TRUE(e.empty()) << (e.empty() ? "" : e[0]);
    const auto keys = eng::node_keys(*plan);
    eng::ExecOptions eo{2, false};
    eo.cache = &cache;
    eo.keys = &keys;
    eng::Staging st(dir / "out");
    auto rr = eng::execute(*plan, eo, st);
    EXPECT_TRUE(rr.ok) << rr.error;
    st.commit();
    eng::remember(*plan, rr, cache);
    return rr;
  }
  static std::vector<bool> cached(const eng::RunResult& rr) {
    std::vector<bool> c;
    for (const auto& n : rr.nodes) c.push_back(n.cached);
    return c;
  }
  eng::NodeCache cache;
};

const char* kGraph =
    "params: {n: 100}\n"
    "nodes:\n  - id: a\n    type: test.line\n    params: {n: \"${n}\", step: 1}\n"
    "  - id: b\n    type: test.sum_x\n    inputs: {cloud: a.cloud}\n"
    "  - id: c\n    type: test.line\n    params: {n: 5}\n"
    "  - id: w\n    type: test.write_count\n    inputs: {cloud: c.cloud}\n";

TEST_F(NodeCacheTest, SecondRunTakesEveryNodeFromTheCacheWithItsFigures) {
  write("g.yaml", kGraph);
  auto first = run();
  EXPECT_EQ(cached(first), (std::vector<bool>{false, false, false, false}));
  auto second = run();
  EXPECT_EQ(cached(second), (std::vector<bool>{true, true, true, true}));
  ASSERT_EQ(second.nodes[1].metrics.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<double>(second.nodes[1].metrics[0].second), 4950.0);
}

TEST_F(NodeCacheTest, AChangedParameterRunsItsNodeAndWhatItFeedsOnly) {
  write("g.yaml", kGraph);
  run();
  auto rr = run({{"n", "10"}});
  EXPECT_EQ(cached(rr), (std::vector<bool>{false, false, true, true}));
  EXPECT_DOUBLE_EQ(std::get<double>(rr.nodes[1].metrics[0].second), 45.0);
}

TEST_F(NodeCacheTest, AWriterWhoseFileWasRemovedRunsAgain) {
  write("g.yaml", kGraph);
  run();
  ASSERT_TRUE(fs::exists(dir / "out" / "count.txt"));
  fs::remove(dir / "out" / "count.txt");
  auto rr = run();
  EXPECT_EQ(cached(rr), (std::vector<bool>{true, true, true, false}));
  EXPECT_TRUE(fs::exists(dir / "out" / "count.txt"));
}

// A robot model read back from its cache entry is the one written, the links that stand it (on_base) too: without
// them its foot is lost, and robot.register looks for the support under the wrong point.
TEST(ValueCodec, ARobotModelComesBackWithItsFoot) {
  cellmap::RobotModel m;
  m.name = "arm";
  m.base_frame = "base_link";
  m.urdf_path = "/r/arm.urdf";
  m.joints = {{"j1", 0.5}};
  cellmap::RobotLink base{"base_link", Eigen::Isometry3d::Identity(), {}};
  base.on_base = true;
  cellmap::LinkShape plate;
  plate.kind = cellmap::LinkShape::Kind::Box;
  plate.size = {0.3, 0.3, 0.04};
  cellmap::RobotLink pedestal{"pedestal", Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.4)), {plate}};
  pedestal.on_base = true;
  cellmap::RobotLink arm{"arm", Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.3)), {plate}};
  // What robot.register reads the joint values with: the link's seen surface and the joint that turns it.
  arm.surface = {plate, plate};
  arm.moved_by = {{"j1", false, Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, 0, 0.2), -0.5}};
  m.links = {base, pedestal, arm};
  std::string bytes;
  ASSERT_TRUE(eng::encode_value(m, bytes));
  const auto back = std::dynamic_pointer_cast<const cellmap::RobotModel>(eng::decode_value(cellmap::RobotModel::kType, bytes));
  ASSERT_TRUE(back);
  ASSERT_EQ(back->links.size(), 3u);
  EXPECT_TRUE(back->links[0].on_base);
  EXPECT_TRUE(back->links[1].on_base);
  EXPECT_FALSE(back->links[2].on_base);
  EXPECT_EQ(back->links[2].surface.size(), 2u);
  EXPECT_TRUE(back->links[0].surface.empty());
  ASSERT_EQ(back->links[2].moved_by.size(), 1u);
  const auto& jm = back->links[2].moved_by[0];
  EXPECT_EQ(jm.joint, "j1");
  EXPECT_FALSE(jm.prismatic);
  EXPECT_TRUE(jm.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(jm.origin.isApprox(Eigen::Vector3d(0, 0, 0.2)));
  EXPECT_EQ(jm.multiplier, -0.5);
  EXPECT_TRUE(back->links[1].pose.isApprox(m.links[1].pose));
  EXPECT_EQ(back->joints, m.joints);
  EXPECT_NEAR(*cellmap::foot_point(*back), -0.42, 1e-12);
  EXPECT_FALSE(back->foot);
  // A foot robot.model found on another geometry than the links hold comes back as it went.
  m.foot = -0.395;
  bytes.clear();
  ASSERT_TRUE(eng::encode_value(m, bytes));
  const auto with = std::dynamic_pointer_cast<const cellmap::RobotModel>(eng::decode_value(cellmap::RobotModel::kType, bytes));
  ASSERT_TRUE(with && with->foot);
  EXPECT_EQ(*with->foot, -0.395);
  EXPECT_EQ(*cellmap::foot_point(*with), -0.395);
}
