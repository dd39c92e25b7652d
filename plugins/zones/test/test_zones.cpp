// Zone files: every shape and kind, write/read round trip, and the schema's located errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "cellmap/error.hpp"
#include "zone_file.hpp"

using namespace cellmap;
using namespace cellmap::zones;

namespace {

const char* kFile = R"(frame: base_link
zones:
  - name: fence
    kind: keep_out
    shape: box
    position: [1.2, 0, 0.5]
    orientation: [0, 0, 0.7071068, 0.7071068]
    size: [0.1, 2.0, 1.0]
  - name: pillar
    kind: keep_out
    shape: cylinder
    position: [-0.8, 0.4, 1.0]
    radius: 0.15
    height: 2.0
  - name: operator
    kind: reduced_speed
    shape: sphere
    position: [0.0, -1.0, 1.0]
    radius: 0.6
    speed_limit: 0.25
  - name: cell_area
    kind: monitoring
    shape: prism
    rpy: [0, 0, 0.3]
    polygon: [[0, 0], [1.5, 0], [1.8, 1.0], [0.2, 1.4]]
    z_min: 0.0
    z_max: 2.2
    attributes: {kuka_area: "3", note: entrance}
  - name: floor
    kind: keep_out
    shape: half_space
    normal: [0, 0, 2]
    offset: -0.02
  - name: tabletop
    kind: allowed_contact
    shape: box
    frame: base_link
    position: [0.6, 0, 0.74]
    size: [0.4, 0.4, 0.04]
)";

std::string error_of(const std::string& text) {
  try {
    parse_zones(text, "z.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

void expect_same(const ZoneSet& a, const ZoneSet& b) {
  EXPECT_EQ(a.frame, b.frame);
  ASSERT_EQ(a.zones.size(), b.zones.size());
  for (std::size_t i = 0; i < a.zones.size(); ++i) {
    const Zone &x = a.zones[i], &y = b.zones[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.frame, y.frame);
    EXPECT_TRUE(x.pose.isApprox(y.pose, 1e-12)) << x.name;
    EXPECT_EQ(x.size, y.size);
    EXPECT_EQ(x.polygon, y.polygon);
    EXPECT_EQ(x.z_min, y.z_min);
    EXPECT_EQ(x.z_max, y.z_max);
    EXPECT_TRUE(x.normal.isApprox(y.normal, 1e-15));
    EXPECT_NEAR(x.offset, y.offset, 1e-15);
    EXPECT_EQ(x.speed_limit, y.speed_limit);
    EXPECT_EQ(x.attributes, y.attributes);
  }
}

}  // namespace

TEST(ZoneFile, ReadsEveryShapeAndKind) {
  const ZoneSet s = parse_zones(kFile, "z.yaml");
  ASSERT_EQ(s.zones.size(), 6u);
  EXPECT_EQ(s.frame, "base_link");
  EXPECT_EQ(s.zones[0].shape, Zone::Shape::Box);
  EXPECT_TRUE(s.zones[0].pose.linear().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-6));
  EXPECT_EQ(s.zones[1].size, Eigen::Vector3d(0.15, 2.0, 0));
  EXPECT_EQ(s.zones[2].kind, Zone::Kind::ReducedSpeed);
  EXPECT_EQ(s.zones[2].speed_limit, 0.25);
  EXPECT_EQ(s.zones[3].polygon.size(), 4u);
  EXPECT_EQ(s.zones[3].attributes.at("kuka_area"), "3");
  EXPECT_EQ(s.zones[4].normal, Eigen::Vector3d(0, 0, 1));  // normalised, offset scaled with it
  EXPECT_DOUBLE_EQ(s.zones[4].offset, -0.01);
  EXPECT_EQ(s.zones[5].kind, Zone::Kind::AllowedContact);
}

TEST(ZoneFile, WriteThenReadGivesTheSameZones) {
  const ZoneSet a = parse_zones(kFile, "z.yaml");
  const std::string text = zones_to_yaml(a);
  const ZoneSet b = parse_zones(text, "written.yaml");
  expect_same(a, b);
  expect_same(b, parse_zones(zones_to_yaml(b), "again.yaml"));
  // The controller file carries bounding boxes too and reads back the same.
  const std::string ctl = zones_to_yaml(a, true);
  std::size_t boxes = 0;
  for (auto at = ctl.find("aabb:"); at != std::string::npos; at = ctl.find("aabb:", at + 1)) ++boxes;
  EXPECT_EQ(boxes, 5u);  // every zone but the half-space
  Eigen::Vector3d lo, hi;
  ASSERT_TRUE(zone_bounds(a.zones[1], lo, hi));
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(-0.95, 0.25, 0), 1e-12));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(-0.65, 0.55, 2), 1e-12));
  expect_same(a, parse_zones(ctl, "ctl.yaml"));
}

TEST(ZoneFile, LocatedErrors) {
  auto with = [](const std::string& zone) { return "frame: base_link\nzones:\n  - name: x\n" + zone; };
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: prism\n    polygon: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]\n"
                          "    z_min: 0\n    z_max: 1\n")),
            "z.yaml:6:31: zone 'x': polygon is not convex (turns the other way at vertex 3)");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: prism\n    polygon: [[0, 0], [1, 0], [2, 0], [0, 1]]\n"
                          "    z_min: 0\n    z_max: 1\n")),
            "z.yaml:6:23: zone 'x': polygon is not strictly convex (straight or folded at vertex 2)");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: cylinder\n    radius: 0.1\n")),
            "z.yaml:3:5: zone 'x': missing 'height'");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: sphere\n    radius: -1\n")),
            "z.yaml:6:13: zone 'x': radius must be > 0, got -1");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: sphere\n    radius: 1\n    size: [1, 1, 1]\n")),
            "z.yaml:7:5: zone 'x': unknown key 'size' (expected one of: aabb, attributes, frame, kind, name, "
            "orientation, position, radius, rpy, shape, speed_limit)");
  EXPECT_EQ(error_of(with("    kind: reduced_speed\n    shape: sphere\n    radius: 1\n")),
            "z.yaml:3:5: zone 'x': kind reduced_speed needs speed_limit (m/s)");
  EXPECT_EQ(error_of(with("    kind: keep_in\n    shape: sphere\n    radius: 1\n")),
            "z.yaml:4:11: zone 'x': unknown kind 'keep_in' (expected keep_out, reduced_speed, allowed_contact or monitoring)");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: sphere\n    radius: 1\n    orientation: [0, 0, 0, 2]\n")),
            "z.yaml:7:18: zone 'x': orientation is not a unit quaternion (norm 2.000000)");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: sphere\n    radius: 1\n    frame: world\n")),
            "z.yaml:7:12: zone 'x': frame 'world' differs from the file's frame 'base_link'");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: sphere\n    radius: 1\n  - name: x\n    kind: keep_out\n"
                          "    shape: sphere\n    radius: 2\n")),
            "z.yaml:7:11: zone 'x': name used twice");
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: half_space\n    normal: [0, 0, 0]\n    offset: 1\n")),
            "z.yaml:6:13: zone 'x': normal must not be zero");
  // A pentagram turns the same way at every vertex but winds twice.
  EXPECT_EQ(error_of(with("    kind: keep_out\n    shape: prism\n    polygon: [[0, 1], [0.588, -0.809], [-0.951, 0.309], "
                          "[0.951, 0.309], [-0.588, -0.809]]\n    z_min: 0\n    z_max: 1\n")),
            "z.yaml:6:14: zone 'x': polygon is not convex (it crosses itself)");
  EXPECT_EQ(error_of("zones: [ {name: a\n"), "z.yaml:2:1: end of map flow not found");
}

// The file's frame is the robot's base frame (data, whatever the URDF calls it): a file without one is in it,
// a file naming another is refused with its line and both names, and with no robot known a file must name one.
TEST(ZoneFile, FrameIsTheRobotsBase) {
  const std::string body = "zones:\n  - {name: a, kind: keep_out, shape: sphere, radius: 1}\n";
  EXPECT_EQ(parse_zones(body, "z.yaml", std::string("panda_link0")).frame, "panda_link0");
  EXPECT_EQ(parse_zones("frame: panda_link0\n" + body, "z.yaml", std::string("panda_link0")).frame, "panda_link0");
  EXPECT_EQ(parse_zones("frame: mount\n" + body, "z.yaml").frame, "mount");
  auto error = [](const std::string& text, const std::optional<std::string>& base) {
    try {
      parse_zones(text, "z.yaml", base);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error("# cell zones\nframe: base_link\n" + body, std::string("panda_link0")),
            "z.yaml:2:8: frame 'base_link' is not the robot's base frame 'panda_link0'");
  EXPECT_EQ(error(body, std::nullopt),
            "z.yaml:1:1: zone file names no frame: add `frame: LINK`, or wire the robot (robot.model), whose base "
            "frame a file without one is in");
  // A zone's own frame must still be the file's, now the robot's.
  EXPECT_EQ(error("zones:\n  - {name: a, kind: keep_out, shape: sphere, radius: 1, frame: world}\n",
                  std::string("panda_link0")),
            "z.yaml:2:64: zone 'a': frame 'world' differs from the file's frame 'panda_link0'");
}
