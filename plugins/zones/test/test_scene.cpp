// The MoveIt .scene export: exact text of MoveIt 1 noetic's format, a reader round trip, and the geometry
// of the prism mesh and the half-space box.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

#include "cellmap/error.hpp"
#include "moveit_scene.hpp"
#include "zone_file.hpp"

using namespace cellmap;
using namespace cellmap::zones;

namespace {

ZoneSet sample() {
  return parse_zones(R"(frame: base_link
zones:
  - {name: fence, kind: keep_out, shape: box, position: [1, 2, 3], size: [0.5, 0.25, 2]}
  - {name: pillar, kind: keep_out, shape: cylinder, radius: 0.15, height: 2}
  - {name: ball, kind: keep_out, shape: sphere, radius: 0.3}
  - {name: area, kind: keep_out, shape: prism, polygon: [[0, 0], [0, 1], [1, 1], [1, 0]], z_min: 0.5, z_max: 1.5}
  - {name: wall, kind: keep_out, shape: half_space, normal: [1, 0, 0], offset: 2}
  - {name: touch, kind: allowed_contact, shape: sphere, radius: 1}
)", "z.yaml");
}

}  // namespace

TEST(Scene, BoxTextIsMoveitNoeticFormat) {
  ZoneSet s = sample();
  s.zones.resize(1);
  const std::string text = scene_to_text(scene_from_zones(s, "cell", {}));
  EXPECT_EQ(text, "cell\n* fence\n1 2 3\n0 0 0 1\n1\nbox\n0.5 0.25 2\n0 0 0\n0 0 0 1\n0 0 0 0\n0\n.\n");
}

TEST(Scene, WriteReadRoundTrip) {
  const Scene a = scene_from_zones(sample(), "cell", {});
  ASSERT_EQ(a.objects.size(), 5u);  // the allowed-contact zone is not an obstacle
  const Scene b = parse_scene(scene_to_text(a), "z.scene");
  EXPECT_EQ(b.name, "cell");
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const auto &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_TRUE(x.pose.isApprox(y.pose, 1e-12));
    ASSERT_EQ(x.shapes.size(), 1u);
    ASSERT_EQ(y.shapes.size(), 1u);
    EXPECT_EQ(x.shapes[0].type, y.shapes[0].type);
    EXPECT_EQ(x.shapes[0].dims, y.shapes[0].dims);
    EXPECT_EQ(x.shapes[0].vertices, y.shapes[0].vertices);
    EXPECT_EQ(x.shapes[0].triangles, y.shapes[0].triangles);
    EXPECT_TRUE(x.shapes[0].pose.isApprox(y.shapes[0].pose, 1e-12));
  }
  EXPECT_EQ(scene_to_text(b), scene_to_text(a));
}

TEST(Scene, PrismMeshIsClosedAndFacesOutwards) {
  const Scene sc = scene_from_zones(sample(), "cell", {});
  const SceneShape& m = sc.objects[3].shapes[0];
  ASSERT_EQ(m.type, "mesh");
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  std::map<std::pair<unsigned, unsigned>, int> edges;
  double volume = 0;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) edges[{t[k], t[(k + 1) % 3]}] += 1;
    volume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);  // every edge shared with a neighbour, reversed
  }
  EXPECT_NEAR(volume, 1.0 * 1.0 * 1.0, 1e-12);  // positive: outward (the polygon was given clockwise)
}

TEST(Scene, HalfSpaceBoxLiesOnThePlaneInside) {
  ExportOptions opt;
  opt.half_space_size = 8;
  opt.half_space_thickness = 0.2;
  const Scene sc = scene_from_zones(sample(), "cell", opt);
  const SceneShape& b = sc.objects[4].shapes[0];
  ASSERT_EQ(b.type, "box");
  EXPECT_EQ(b.dims, (std::vector<double>{8, 8, 0.2}));
  const Eigen::Isometry3d p = sc.objects[4].pose * b.pose;
  EXPECT_NEAR((p * Eigen::Vector3d(0, 0, 0.1)).x(), 2.0, 1e-12);   // top face centre on x = 2
  EXPECT_NEAR((p * Eigen::Vector3d(3, -3, -0.1)).x(), 1.8, 1e-12);  // bottom face inside x <= 2
}

TEST(Scene, ReadsWhatMoveitWritesAndReportsLines) {
  // As MoveIt's saveGeometryToStream writes it: default stream precision, a colour, one subframe.
  const std::string moveit = "scene\n* obj one\n0.1 0.2 0.3\n0 0 0.382683 0.92388\n1\ncylinder\n0.05 0.4\n"
                             "0 0 0.2\n0 0 0 1\n1 0 0 1\n1\ntip\n0 0 0.4\n0 0 0 1\n.\n";
  const Scene s = parse_scene(moveit, "m.scene");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].id, "obj one");
  EXPECT_EQ(s.objects[0].shapes[0].dims, (std::vector<double>{0.05, 0.4}));
  EXPECT_EQ(s.objects[0].shapes[0].color[0], 1.0f);
  try {
    parse_scene("scene\n* a\n0 0 0\n0 0 0 1\n1\ncone\n1 2\n", "bad.scene");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "bad.scene:6: unknown shape 'cone' (expected box, cylinder, sphere or mesh)");
  }
  EXPECT_THROW(parse_scene("scene\n* a\n0 0 0\n0 0 0 1\n1\nbox\n1 2\n", "t.scene"), Error);
}
