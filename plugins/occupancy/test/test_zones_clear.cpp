// Allowed-contact zones clear exactly the voxels whose centres they contain.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>

#include "cellmap/error.hpp"
#include "tree_ops.hpp"
#include "zone_clear.hpp"

using namespace cellmap;
using namespace cellmap::occupancy;

TEST(ZoneContains, EveryShape) {
  Zone box;
  box.shape = Zone::Shape::Box;
  box.size = {0.4, 0.2, 0.1};
  box.pose = Eigen::Translation3d(1, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(zone_contains(box, {1.09, 0.19, 0.04}));  // rotated: x extent is now along y
  EXPECT_FALSE(zone_contains(box, {1.19, 0.0, 0.0}));
  Zone cyl;
  cyl.shape = Zone::Shape::Cylinder;
  cyl.size = {0.5, 1.0, 0};
  EXPECT_TRUE(zone_contains(cyl, {0.3, 0.3, 0.49}));
  EXPECT_FALSE(zone_contains(cyl, {0.4, 0.4, 0.0}));
  EXPECT_FALSE(zone_contains(cyl, {0.0, 0.0, 0.51}));
  Zone sph;
  sph.shape = Zone::Shape::Sphere;
  sph.size = {0.3, 0, 0};
  EXPECT_TRUE(zone_contains(sph, {0.1, 0.2, 0.15}));
  EXPECT_FALSE(zone_contains(sph, {0.2, 0.2, 0.2}));
  Zone prism;
  prism.shape = Zone::Shape::Prism;
  prism.polygon = {{0, 0}, {0, 1}, {1, 1}};  // clockwise on purpose
  prism.z_min = 0.2;
  prism.z_max = 0.4;
  EXPECT_TRUE(zone_contains(prism, {0.2, 0.8, 0.3}));
  EXPECT_FALSE(zone_contains(prism, {0.8, 0.2, 0.3}));
  EXPECT_FALSE(zone_contains(prism, {0.2, 0.8, 0.5}));
  Zone half;
  half.shape = Zone::Shape::HalfSpace;
  half.normal = {0, 0, -1};
  half.offset = -0.1;  // z >= 0.1
  EXPECT_TRUE(zone_contains(half, {5, 5, 0.2}));
  EXPECT_FALSE(zone_contains(half, {0, 0, 0.05}));
}

TEST(ClearZones, ClearsOnlyAllowedContactCells) {
  auto tree = make_tree(0.05, {});
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y) tree->updateNode(0.05 * x + 0.025, 0.05 * y + 0.025, 0.025, true);
  ZoneSet zones;
  zones.frame = "base_link";
  Zone contact;
  contact.name = "tabletop";
  contact.kind = Zone::Kind::AllowedContact;
  contact.shape = Zone::Shape::Box;
  contact.size = {0.2, 0.1, 0.1};
  contact.pose = Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.0));
  Zone keep = contact;
  keep.name = "fence";
  keep.kind = Zone::Kind::KeepOut;
  keep.pose = Eigen::Isometry3d(Eigen::Translation3d(0.2, 0.2, 0.0));
  zones.zones = {contact, keep};
  ClearStats st;
  clear_zones(*tree, zones, "base_link", {Zone::Kind::AllowedContact}, &st);
  EXPECT_EQ(st.zones, 1u);
  EXPECT_EQ(st.cleared, 4u * 2u);  // centres 0.425..0.575 in x (4), 0.475, 0.525 in y (2)
  EXPECT_EQ(count_cells(*tree).occupied, 400u - 8u);
  EXPECT_FALSE(tree->isNodeOccupied(tree->search(0.51, 0.51, 0.02)));
  EXPECT_TRUE(tree->isNodeOccupied(tree->search(0.21, 0.21, 0.02)));
  zones.zones[0].frame = "world";
  EXPECT_THROW(clear_zones(*tree, zones, "base_link", {Zone::Kind::AllowedContact}), Error);
}
