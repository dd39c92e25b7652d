// Editor roles (cellmap/roles.hpp): the registry refuses a role on what it is not for, with the node type named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cellmap/sdk.hpp"
#include "registry.hpp"

using namespace cellmap;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

namespace {

class Reader final : public Node {
 public:
  static constexpr Input<PointCloud> kMap{"map"};
  static constexpr Output<RigidTransform> kTransform{"transform"};
  static NodeSpec spec() {
    return NodeSpec("test.reader", "roles where they belong")
        .input(kMap, "map", Role::Map)
        .output(kTransform, "result", Role::MapToBase)
        .figure("rmse", "rmse", "mm", 1e3, 1)
        .doubt("sigma", "σ position", "mm", 1e3, 1, 10)
        .metric_role(Role::FreeSpace, "free");
  }
  void params(ParamBinder& b) { b.input_path("path", path_).make_required().role(Role::ZonesFile).describe("zones"); }
  void run(Context&) override {}
  std::filesystem::path path_;
};

class Misplaced final : public Node {
 public:
  static constexpr Input<PointCloud> kA{"a"};
  static constexpr Input<PointCloud> kB{"b"};
  static constexpr Input<RigidTransform> kSeed{"seed"};
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static NodeSpec spec() {
    return NodeSpec("test.misplaced", "roles where they do not belong")
        .input(kA, "a", Role::Map)
        .input(kB, "b", Role::Map)
        .input(kSeed, "not a cloud", Role::RobotSurface)
        .output(kCloud, "an input's role", Role::Map)
        .figure("fitness", "")
        .doubt("sigma", "σ", "mm", 1, 1, 0)
        .metric_role(Role::EditsFile, "free");
  }
  void params(ParamBinder& b) { b.string("name", name_, "x").role(Role::EditsFile).describe("not a path"); }
  void run(Context&) override {}
  std::string name_;
};

}  // namespace

TEST(Roles, TableInEnumOrder) {
  for (std::size_t i = 0; i < role_table().size(); ++i) EXPECT_EQ(static_cast<std::size_t>(role_table()[i].role), i);
  EXPECT_EQ(role_table().size(), static_cast<std::size_t>(Role::RangeCalibration) + 1);
}

TEST(Roles, DeclaredWhereTheyBelong) {
  engine::EngineRegistry r;
  r.add<Reader>();
  EXPECT_THAT(r.take_spec_errors(), IsEmpty());
  const NodeSpec& s = r.find("test.reader")->spec;
  EXPECT_EQ(s.params.at(0).role, Role::ZonesFile);
  EXPECT_EQ(s.inputs.at(0).role, Role::Map);
  ASSERT_EQ(s.metric_roles.size(), 3u);
  EXPECT_EQ(s.metric_roles[1].limit, 10);
}

TEST(Roles, RefusedWhereTheyDoNotBelong) {
  engine::EngineRegistry r;
  r.add<Misplaced>();
  EXPECT_THAT(r.take_spec_errors(),
              ElementsAre("node type 'test.misplaced': role edits_file needs an input_path parameter, not 'name' (string)",
                          "node type 'test.misplaced': role map declared twice",
                          "node type 'test.misplaced': role robot_surface needs a cloud port, not input 'seed' (transform)",
                          "node type 'test.misplaced': role map cannot be on output 'cloud'",
                          "node type 'test.misplaced': figure 'fitness' has no label",
                          "node type 'test.misplaced': doubt 'sigma' needs a limit above 0",
                          "node type 'test.misplaced': role edits_file cannot be on metric 'free'"));
  EXPECT_EQ(r.find("test.misplaced"), nullptr);
}
