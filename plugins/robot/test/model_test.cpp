#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mesh_io.hpp"
#include "model_node.hpp"
#include "sampling.hpp"
#include "synthetic_cell.hpp"
#include "cellmap/testing.hpp"
#include "uri.hpp"

namespace cellmap::robot::test {
namespace {
using cellmap::testing::make_node;
using cellmap::testing::TestContext;
namespace fs = std::filesystem;

const RobotLink& link(const RobotModel& m, const std::string& name) {
  for (const auto& l : m.links)
    if (l.name == name) return l;
  throw std::runtime_error("no link " + name);
}

std::size_t count_kind(const RobotModel& m, LinkShape::Kind k) {
  std::size_t n = 0;
  for (const auto& l : m.links)
    for (const auto& s : l.shapes) n += s.kind == k;
  return n;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// One folder per name and process, removed when the tests end (each run left its own behind).
fs::path temp_dir(const std::string& name) {
  struct Made {
    std::vector<fs::path> dirs;
    ~Made() {
      std::error_code ec;
      for (const auto& d : dirs) fs::remove_all(d, ec);
    }
  };
  static Made made;
  const fs::path d = fs::temp_directory_path() / ("cellmap_robot_" + name + "_" + std::to_string(::getpid()));
  if (fs::create_directories(d)) made.dirs.push_back(d);
  return d;
}

TEST(Model, Ur5LoadsEveryMeshBothGeometries) {
  for (Geometry g : {Geometry::Collision, Geometry::Visual}) {
    const auto d = load_urdf(ur5_urdf(), g, example_packages());
    auto m = pose_robot(d, {});
    EXPECT_EQ(m->links.size(), 11u);
    EXPECT_EQ(m->joints.size(), 6u);
    EXPECT_EQ(count_kind(*m, LinkShape::Kind::Mesh), 7u);
    for (const auto& l : m->links)
      for (const auto& s : l.shapes)
        if (s.kind == LinkShape::Kind::Mesh) {
          EXPECT_TRUE(fs::is_regular_file(s.source)) << s.source;
          EXPECT_GT(s.mesh->triangles.size(), 50u) << s.source;
        }
  }
  // ee_link's only collision geometry is a 1 cm box.
  auto m = pose_robot(load_urdf(ur5_urdf(), Geometry::Collision, example_packages()), {});
  EXPECT_EQ(count_kind(*m, LinkShape::Kind::Box), 1u);
  EXPECT_NEAR(link(*m, "ee_link").shapes.at(0).size.x(), 0.01, 1e-12);
}

TEST(Model, PandaLoadsEveryMeshAndBoxes) {
  auto c = pose_robot(load_urdf(panda_urdf(), Geometry::Collision, example_packages()), {});
  EXPECT_EQ(c->links.size(), 13u);
  EXPECT_EQ(c->joints.size(), 9u);  // 7 arm + 2 fingers (one mimic)
  EXPECT_EQ(count_kind(*c, LinkShape::Kind::Mesh), 9u);
  EXPECT_EQ(count_kind(*c, LinkShape::Kind::Box), 8u);
  auto v = pose_robot(load_urdf(panda_urdf(), Geometry::Visual, example_packages()), {});
  EXPECT_EQ(count_kind(*v, LinkShape::Kind::Mesh), 11u);
  // panda_joint4's limits exclude 0: the default sits on the nearer limit.
  EXPECT_NEAR(c->joints.at("panda_joint4"), -0.0698, 1e-12);
}

TEST(Model, ColladaAndStlOfTheSameLinkAgree) {
  // COLLADA's Z_UP must not be rotated to Y-up: the visual and collision meshes of a link overlap.
  auto c = pose_robot(load_urdf(ur5_urdf(), Geometry::Collision, example_packages()), {});
  auto v = pose_robot(load_urdf(ur5_urdf(), Geometry::Visual, example_packages()), {});
  for (const char* name : {"upper_arm_link", "forearm_link", "base_link"}) {
    Eigen::AlignedBox3f bc, bv;
    for (const auto& p : link(*c, name).shapes.at(0).mesh->vertices) bc.extend(p);
    for (const auto& p : link(*v, name).shapes.at(0).mesh->vertices) bv.extend(p);
    EXPECT_LT((bc.min() - bv.min()).cwiseAbs().maxCoeff(), 0.02) << name;
    EXPECT_LT((bc.max() - bv.max()).cwiseAbs().maxCoeff(), 0.02) << name;
  }
}

// glTF is y-up by its specification: Drake's UR3e (glTF visual meshes, spheres and cylinders for collision) has its
// visual surface where its primitives are only with the meshes turned z-up. Unturned, the visual's y spans
// -0.35..0.40 m against the primitives' -0.11..0.23. Its base's mesh keeps a cable hanging 0.35 m below the mounting
// face, so the lowest z is not compared.
TEST(Model, DrakesGltfMeshesStandZUp) {
  const fs::path drake = robots_dir().parent_path() / "drake-ur3e/drake_models";
  const fs::path urdf = drake / "ur_description/urdf/ur3e_cylinders_collision.urdf";
  const PackageLookup packages{{{"drake_models", drake.string()}}, false};
  const auto box_of = [&](Geometry g) {
    SampleStats st;
    const auto cloud = sample_robot(*pose_robot(load_urdf(urdf, g, packages), {}), 20000, 1, &st);
    Eigen::AlignedBox3f b;
    for (const auto& p : cloud->points) b.extend(p);
    return b;
  };
  const Eigen::AlignedBox3f v = box_of(Geometry::Visual), c = box_of(Geometry::Collision);
  for (int axis : {0, 1}) {
    EXPECT_NEAR(v.min()(axis), c.min()(axis), 0.015) << "axis " << axis;
    EXPECT_NEAR(v.max()(axis), c.max()(axis), 0.015) << "axis " << axis;
  }
  EXPECT_NEAR(v.max().z(), c.max().z(), 0.015);
}

// Expected positions worked out by hand from the URDF joint origins (see the README's FK note):
// at zero, ee_link = (0, 0, 0.089159) + (0, 0.13585, 0) + Ry(90°)(0, -0.1197, 0.425) + Ry(90°)(0, 0, 0.39225)
//                    + Ry(180°)(0, 0.093, 0) + Ry(180°)(0, 0, 0.09465) + Ry(180°)(0, 0.0823, 0)
//                  = (0.81725, 0.19145, -0.005491).
TEST(Model, Ur5ForwardKinematicsMatchesHandComputation) {
  const auto d = load_urdf(ur5_urdf(), Geometry::Collision, example_packages());
  const Eigen::Vector3d zero(0.81725, 0.19145, 0.089159 - 0.09465);
  auto m0 = pose_robot(d, {});
  EXPECT_LT((link(*m0, "ee_link").pose.translation() - zero).norm(), 1e-6);
  // Panning by 90° turns (x, y) into (-y, x); the lift by -90° points the arm straight up.
  auto m1 = pose_robot(d, {{"shoulder_pan_joint", M_PI / 2}});
  EXPECT_LT((link(*m1, "ee_link").pose.translation() - Eigen::Vector3d(-zero.y(), zero.x(), zero.z())).norm(), 1e-6);
  auto m2 = pose_robot(d, {{"shoulder_lift_joint", -M_PI / 2}});
  // Lifted: upper arm and forearm along +z, then the wrist offsets: wrist_1 at z = 0.089159 + 0.425 + 0.39225,
  // wrist_2's 0.093 along y, wrist_3's 0.09465 along x (Ry(90°) after the lift), ee's 0.0823 along y.
  const Eigen::Vector3d up(0.09465, 0.13585 - 0.1197 + 0.093 + 0.0823, 0.089159 + 0.425 + 0.39225);
  EXPECT_LT((link(*m2, "ee_link").pose.translation() - up).norm(), 1e-6) << link(*m2, "ee_link").pose.translation().transpose();
}

TEST(Model, MimicJointFollowsItsLeader) {
  const auto d = load_urdf(panda_urdf(), Geometry::Collision, example_packages());
  auto m = pose_robot(d, {{"panda_finger_joint1", 0.03}, {"panda_joint4", -1.5}});
  EXPECT_NEAR(m->joints.at("panda_finger_joint2"), 0.03, 1e-12);
  const Eigen::Isometry3d hand = link(*m, "panda_hand").pose;
  const Eigen::Vector3d l = hand.inverse() * link(*m, "panda_leftfinger").pose.translation();
  const Eigen::Vector3d r = hand.inverse() * link(*m, "panda_rightfinger").pose.translation();
  EXPECT_LT((l - Eigen::Vector3d(0, 0.03, 0.0584)).norm(), 1e-9);
  EXPECT_LT((r - Eigen::Vector3d(0, -0.03, 0.0584)).norm(), 1e-9);
}

TEST(Model, JointErrorsNameTheJoint) {
  const auto d = load_urdf(panda_urdf(), Geometry::Collision, example_packages());
  const auto unknown = error_of([&] { pose_robot(d, {{"panda_joint9", 0.1}}); });
  EXPECT_NE(unknown.find("joint 'panda_joint9' does not exist"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("panda.urdf"), std::string::npos) << unknown;
  const auto limit = error_of([&] { pose_robot(d, {{"panda_joint4", 0.5}}); });
  EXPECT_NE(limit.find("joint 'panda_joint4': value 0.5 is outside its limits [-3.0718, -0.0698]"), std::string::npos)
      << limit;
  const auto finger = error_of([&] { pose_robot(d, {{"panda_finger_joint1", 0.05}}); });
  EXPECT_NE(finger.find("panda_finger_joint1"), std::string::npos) << finger;
  const auto mimic = error_of([&] { pose_robot(d, {{"panda_finger_joint2", 0.01}}); });
  EXPECT_NE(mimic.find("mimics 'panda_finger_joint1'"), std::string::npos) << mimic;
  const auto fixed = error_of([&] { pose_robot(d, {{"panda_joint8", 0.01}}); });
  EXPECT_NE(fixed.find("'panda_joint8' is fixed"), std::string::npos) << fixed;
}

// A URDF written by the test: ASCII STL and OBJ meshes, scale, file:// and relative URIs, primitives.
struct Handmade {
  fs::path dir = temp_dir("handmade");
  fs::path urdf = dir / "handmade.urdf";
  Handmade(const std::string& extra_mesh = "") {
    fs::create_directories(dir / "meshes");
    // A closed tetrahedron with a right-angled corner at the origin, legs 0.1 m.
    std::ofstream(dir / "meshes/tet.stl") << "solid tet\n"
        " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 0.1 0\n   vertex 0.1 0 0\n  endloop\n endfacet\n"
        " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 0.1 0 0\n   vertex 0 0 0.1\n  endloop\n endfacet\n"
        " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 0.1\n   vertex 0 0.1 0\n  endloop\n endfacet\n"
        " facet normal 1 1 1\n  outer loop\n   vertex 0.1 0 0\n   vertex 0 0.1 0\n   vertex 0 0 0.1\n  endloop\n endfacet\n"
        "endsolid tet\n";
    std::ofstream(dir / "meshes/quad.obj") << "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    std::ofstream(urdf) << "<robot name=\"handmade\">\n"
        "<link name=\"base\"><collision><geometry><mesh filename=\"meshes/tet.stl\" scale=\"2 2 2\"/></geometry></collision></link>\n"
        "<link name=\"plate\"><collision><geometry><mesh filename=\"file://" + (dir / "meshes/quad.obj").string() +
        "\" scale=\"0.5 0.2 1\"/></geometry></collision></link>\n"
        "<link name=\"prims\">\n"
        " <collision><origin xyz=\"0 0 0.5\"/><geometry><box size=\"0.1 0.2 0.3\"/></geometry></collision>\n"
        " <collision><origin xyz=\"0.5 0 0.5\"/><geometry><cylinder radius=\"0.05\" length=\"0.2\"/></geometry></collision>\n"
        " <collision><origin xyz=\"-0.5 0 0.5\"/><geometry><sphere radius=\"0.1\"/></geometry></collision>\n"
        + extra_mesh + "</link>\n"
        "<joint name=\"j1\" type=\"prismatic\"><parent link=\"base\"/><child link=\"plate\"/><axis xyz=\"0 0 1\"/>"
        "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
        "<joint name=\"j2\" type=\"continuous\"><parent link=\"plate\"/><child link=\"prims\"/><axis xyz=\"0 0 1\"/></joint>\n"
        "</robot>\n";
  }
  ~Handmade() { fs::remove_all(dir); }
};

TEST(Model, AsciiStlObjScalePrimitivesAndAreas) {
  Handmade h;
  const auto d = load_urdf(h.urdf, Geometry::Collision, {});
  auto m = pose_robot(d, {{"j1", 0.25}, {"j2", 1.0}});
  EXPECT_EQ(count_kind(*m, LinkShape::Kind::Mesh), 2u);
  // Tetrahedron with legs 0.2 after scale 2: three right triangles 0.02 m² each plus the slanted face.
  const double tet = 3 * 0.02 + std::sqrt(3.0) / 2 * 0.2 * 0.2;
  const double plate = 0.5 * 0.2;
  const double box = 2 * (0.1 * 0.2 + 0.2 * 0.3 + 0.1 * 0.3);
  const double cyl = 2 * M_PI * 0.05 * 0.2 + 2 * M_PI * 0.05 * 0.05;
  const double sph = 4 * M_PI * 0.01;
  SampleStats st;
  const double density = 200000;
  auto cloud = sample_robot(*m, density, 3, &st);
  EXPECT_NEAR(st.area, tet + plate + box + cyl + sph, 1e-6);
  const double expected = st.area * density;
  EXPECT_NEAR(static_cast<double>(cloud->size()), expected, 4 * std::sqrt(expected) + 10);
  // The plate rides the prismatic joint: its points lie at z = 0.25.
  const Eigen::Vector3d plate_pos = link(*m, "plate").pose.translation();
  EXPECT_NEAR(plate_pos.z(), 0.25, 1e-12);
  // Sphere points sit on the sphere, posed by both joints.
  const Eigen::Isometry3d prims = link(*m, "prims").pose;
  const Eigen::Vector3d centre = prims * Eigen::Vector3d(-0.5, 0, 0.5);
  std::size_t on_sphere = 0;
  for (const auto& p : cloud->points) on_sphere += std::abs((p.cast<double>() - centre).norm() - 0.1) < 1e-5;
  EXPECT_NEAR(static_cast<double>(on_sphere), sph * density, 4 * std::sqrt(sph * density) + 10);
}

TEST(Model, MissingMeshNamesUrdfLinkAndPath) {
  Handmade h("<collision><geometry><mesh filename=\"meshes/gone.stl\"/></geometry></collision>\n");
  const auto msg = error_of([&] { load_urdf(h.urdf, Geometry::Collision, {}); });
  EXPECT_NE(msg.find(h.urdf.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("link 'prims'"), std::string::npos) << msg;
  EXPECT_NE(msg.find((h.dir / "meshes/gone.stl").string()), std::string::npos) << msg;
  // An unknown package names the package.
  const auto pkg = error_of([&] { load_urdf(ur5_urdf(), Geometry::Collision, PackageLookup{{}, false}); });
  EXPECT_NE(pkg.find("package 'example-robot-data'"), std::string::npos) << pkg;
  EXPECT_NE(pkg.find("link 'base_link'"), std::string::npos) << pkg;
}

// A xacro file (what ROS-Industrial and many vendors ship) is named for what it is, at its first macro, with what
// to run; an expanded file that keeps the xmlns:xacro declaration loads as the URDF it is.
TEST(Model, AXacroFileIsRefusedWithWhatToRun) {
  const fs::path dir = temp_dir("xacro");
  fs::create_directories(dir);
  const fs::path xacro = dir / "arm.urdf.xacro";
  std::ofstream(xacro) << "<?xml version=\"1.0\"?>\n<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"arm\">\n"
                          "  <xacro:include filename=\"$(find arm_support)/urdf/arm_macro.xacro\"/>\n"
                          "  <xacro:arm prefix=\"\"/>\n</robot>\n";
  EXPECT_EQ(error_of([&] { load_urdf(xacro, Geometry::Collision, {}); }),
            xacro.string() + ": line 3: a xacro file, not a URDF ('<xacro:include' is not expanded): expand it first "
            "with ROS's xacro (`xacro arm.urdf.xacro > robot.urdf`, with its packages on ROS_PACKAGE_PATH) and give "
            "that file");
  const fs::path expanded = dir / "arm.urdf";
  std::ofstream(expanded) << "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"arm\">\n"
                             "<link name=\"base\"><collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision></link>\n"
                             "</robot>\n";
  EXPECT_EQ(load_urdf(expanded, Geometry::Collision, {}).root, "base");
}

// A binary STL cut short (a download or an export that stopped) says so with its figures; assimp's own word is
// only "Failed to determine STL storage representation". A binary file whose header starts "solid" still loads.
TEST(Model, ATruncatedStlSaysHowShort) {
  const fs::path dir = temp_dir("stl");
  const auto write = [&](const std::string& name, const std::string& header, std::uint32_t count, int tris) {
    std::string bytes = header;
    bytes.resize(80, ' ');
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    const float v[12] = {0, 0, 1, 0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
    for (int t = 0; t < tris; ++t) bytes.append(reinterpret_cast<const char*>(v), sizeof v).append(2, '\0');
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  const fs::path cut = write("cut.STL", "binary", 400, 4);
  EXPECT_EQ(error_of([&] { load_mesh(cut, Eigen::Vector3d::Ones()); }),
            cut.string() + ": a binary STL whose header counts 400 triangles (20084 bytes), but the file has 284 "
            "bytes: truncated");
  std::ofstream(dir / "stub.stl") << "not an stl";
  EXPECT_EQ(error_of([&] { load_mesh(dir / "stub.stl", Eigen::Vector3d::Ones()); }),
            (dir / "stub.stl").string() + ": 10 bytes, too short for a binary STL (84 bytes of header and count) and "
            "not ASCII text starting with 'solid'");
  EXPECT_EQ(load_mesh(write("sw.stl", "solid part exported as binary", 2, 2), Eigen::Vector3d::Ones())->triangles.size(),
            2u);
  const fs::path sw_cut = write("sw_cut.stl", "solid part exported as binary", 40, 2);
  EXPECT_EQ(error_of([&] { load_mesh(sw_cut, Eigen::Vector3d::Ones()); }),
            sw_cut.string() + ": a binary STL whose header counts 40 triangles (2084 bytes), but the file has 184 "
            "bytes: truncated");
  // An ASCII STL after a UTF-8 byte-order mark is read, as assimp reads it.
  std::ofstream(dir / "bom.stl") << "\xEF\xBB\xBFsolid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 0.1 0 0\nvertex 0 0.1 0\nendloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(load_mesh(dir / "bom.stl", Eigen::Vector3d::Ones())->triangles.size(), 1u);
}

// A URDF of frames only would run to robot.register's "cloud is empty"; it is refused where it is read.
TEST(Model, ARobotWithoutGeometryIsRefusedByItsUrdf) {
  const fs::path urdf = temp_dir("bare") / "bare.urdf";
  std::ofstream(urdf) << "<robot name=\"bare\"><link name=\"a\"/><link name=\"b\"/>\n"
                         "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>\n";
  const auto node = make_node<ModelNode>(std::map<std::string, ParamValue>{{"urdf", urdf.string()}});
  TestContext ctx;
  EXPECT_EQ(error_of([&] { node->run(ctx); }),
            urdf.string() + ": no link has visual or collision geometry: the robot has no surface to be found by in "
            "the map and no volume to keep free");
}

TEST(Model, RosPackagePathResolvesPackages) {
  const std::string parent = fs::absolute(robots_dir()).lexically_normal().parent_path().string();
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + parent).c_str(), 1);
  const auto p = resolve_uri("package://example-robot-data/robots/x.stl", "/tmp", {});
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(p, fs::path(parent) / "example-robot-data/robots/x.stl");
  // The `packages` map wins over ROS_PACKAGE_PATH; plain paths resolve against the URDF's folder.
  EXPECT_EQ(resolve_uri("package://pkg/a.stl", "/u/v", {{{"pkg", "/w"}}, true}), fs::path("/w/a.stl"));
  EXPECT_EQ(resolve_uri("../m/a.stl", "/u/v", {}), fs::path("/u/m/a.stl"));
  EXPECT_EQ(resolve_uri("file:///abs/a.stl", "/u/v", {}), fs::path("/abs/a.stl"));
}

TEST(Model, NodeOutputsRobotAndCloud) {
  const auto node = make_node<ModelNode>(std::map<std::string, ParamValue>{{"urdf", ur5_urdf().string()},
                {"packages", std::map<std::string, std::string>{{"example-robot-data", fs::absolute(robots_dir()).string()}}},
                {"joints", std::map<std::string, double>{{"shoulder_lift_joint", -1.2}, {"elbow_joint", 1.0}}},
                {"base_frame", std::string("base_link")},
                {"density", 5000.0}});
  TestContext ctx;
  node->run(ctx);
  auto robot = ctx.out(ModelNode::kRobot);
  auto cloud = ctx.out(ModelNode::kCloud);
  ASSERT_TRUE(robot && cloud);
  EXPECT_EQ(robot->base_frame, "base_link");
  EXPECT_EQ(cloud->frame, "base_link");
  EXPECT_TRUE(cloud->has_normals());
  EXPECT_EQ(ctx.real_metric("links"), 11);
  EXPECT_NEAR(ctx.real_metric("points"), ctx.real_metric("area") * 5000, 4 * std::sqrt(ctx.real_metric("area") * 5000));
  EXPECT_NEAR(robot->joints.at("elbow_joint"), 1.0, 1e-12);
}

// The Panda on a y-up `world` root (a bare link, one fixed joint turned and offset, as DART and Gazebo publish
// robots) stands on panda_link0: the model is the plain Panda's, link for link, and the log says why. A named
// base_frame still wins, and a root with geometry stays the base.
TEST(Model, WorldRootStandsOnItsOneFixedChild) {
  const fs::path wrapped = robots_dir().parent_path() / "panda_world/panda_world.urdf";
  const auto plain = pose_robot(load_urdf(panda_urdf(), Geometry::Collision, example_packages()), {});
  const auto d = load_urdf(wrapped, Geometry::Collision, example_packages());
  EXPECT_EQ(d.root, "world");
  std::string why;
  EXPECT_EQ(default_base(d, &why), "panda_link0");
  EXPECT_EQ(why, "the root 'world' has no geometry and holds only 'panda_link0' by the fixed joint 'world_joint': "
                 "the robot stands on 'panda_link0'");
  const auto m = pose_robot(d, {});
  EXPECT_EQ(m->base_frame, "panda_link0");
  EXPECT_EQ(plain->base_frame, "panda_link0");
  for (const auto& l : plain->links)
    EXPECT_TRUE(link(*m, l.name).pose.isApprox(l.pose, 1e-12)) << l.name;
  // The world link sits where the mount puts it: the base's z is the world's y (up), 0.5 m off.
  const Eigen::Isometry3d world = link(*m, "world").pose.inverse();
  EXPECT_TRUE((world.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(world.translation().isApprox(Eigen::Vector3d(0.5, 0.1, -0.3), 1e-12));
  EXPECT_EQ(pose_robot(d, {}, "world")->base_frame, "world");
  // example-robot-data's UR5 is published the same way (root 'world', fixed to base_link at the identity).
  std::string ur;
  EXPECT_EQ(default_base(load_urdf(ur5_urdf(), Geometry::Collision, example_packages()), &ur), "base_link");
  EXPECT_EQ(ur, "the root 'world' has no geometry and holds only 'base_link' by the fixed joint 'world_joint': the "
                "robot stands on 'base_link'");
  std::string root;
  EXPECT_EQ(default_base(load_urdf(panda_urdf(), Geometry::Collision, example_packages()), &root), "panda_link0");
  EXPECT_EQ(root, "the URDF's root 'panda_link0'");
}

// The body the robot stands on is its base link and what fixed joints hold below it, never the mount above it nor
// a link behind a movable joint: example-robot-data's UR5 has the frame 'base' fixed under base_link.
TEST(Model, TheBaseBodyIsTheBaseLinkAndItsFixedChildren) {
  const auto ur = pose_robot(load_urdf(ur5_urdf(), Geometry::Collision, example_packages()), {});
  std::vector<std::string> body;
  for (const auto& l : ur->links)
    if (l.on_base) body.push_back(l.name);
  EXPECT_EQ(body, (std::vector<std::string>{"base_link", "base"}));
  const auto held = pose_robot(load_urdf(ur5_urdf(), Geometry::Collision, example_packages()), {}, "forearm_link");
  body.clear();
  for (const auto& l : held->links)
    if (l.on_base) body.push_back(l.name);
  EXPECT_EQ(body, (std::vector<std::string>{"forearm_link"}));
  EXPECT_EQ(foot_point(*ur), lowest_point(*ur, "base_link"));
  // The y-up `world` mount the Panda hangs from by a fixed joint is above its base link, not part of what stands.
  const auto wrapped = pose_robot(load_urdf(robots_dir().parent_path() / "panda_world/panda_world.urdf",
                                            Geometry::Collision, example_packages()), {});
  EXPECT_EQ(wrapped->base_frame, "panda_link0");
  EXPECT_FALSE(link(*wrapped, "world").on_base);
  EXPECT_TRUE(link(*wrapped, "panda_link0").on_base);
  EXPECT_FALSE(link(*wrapped, "panda_link1").on_base);
}

// What robot.register reads the joint values with: each link's movable joints from the base, as motions in the
// base frame. A point on the link moves as the joint's motion says (against forward kinematics a hair further on),
// a mimic joint counts to its leader, and the mount above the base moves with nothing.
TEST(Model, EachLinkKnowsTheJointsThatMoveIt) {
  const auto d = load_urdf(ur5_urdf(), Geometry::Collision, example_packages());
  const std::map<std::string, double> q = {{"shoulder_lift_joint", -1.0}, {"elbow_joint", 1.2}, {"wrist_1_joint", -0.6}};
  const auto m = pose_robot(d, q);
  const RobotLink& ee = link(*m, "ee_link");
  ASSERT_EQ(ee.moved_by.size(), 6u);
  EXPECT_EQ(ee.moved_by.front().joint, "shoulder_pan_joint");
  EXPECT_EQ(ee.moved_by.back().joint, "wrist_3_joint");
  EXPECT_TRUE(link(*m, "base_link").moved_by.empty());
  const Eigen::Vector3d p = ee.pose * Eigen::Vector3d(0.02, -0.03, 0.05);
  constexpr double kStep = 1e-6;
  for (const auto& jm : ee.moved_by) {
    SCOPED_TRACE(jm.joint);
    EXPECT_FALSE(jm.prismatic);
    EXPECT_EQ(jm.multiplier, 1.0);
    auto on = q;
    on[jm.joint] += kStep;
    const Eigen::Vector3d moved = link(*pose_robot(d, on), "ee_link").pose * Eigen::Vector3d(0.02, -0.03, 0.05);
    EXPECT_LT(((moved - p) / kStep - jm.axis.cross(p - jm.origin)).norm(), 1e-4);
  }
  const auto panda = pose_robot(load_urdf(robots_dir().parent_path() / "panda_world/panda_world.urdf",
                                          Geometry::Collision, example_packages()),
                                {{"panda_finger_joint1", 0.02}});
  EXPECT_TRUE(link(*panda, "world").moved_by.empty());
  EXPECT_TRUE(link(*panda, "panda_link0").moved_by.empty());
  const auto& right = link(*panda, "panda_rightfinger").moved_by;
  ASSERT_EQ(right.size(), 8u);
  EXPECT_EQ(right.back().joint, "panda_finger_joint1");  // panda_finger_joint2 mimics it
  EXPECT_TRUE(right.back().prismatic);
  EXPECT_EQ(right.back().multiplier, 1.0);
  const Eigen::Vector3d hand_y = link(*panda, "panda_hand").pose.linear().col(1);
  EXPECT_LT((right.back().axis + hand_y).norm(), 1e-9);  // its axis is the hand's -y
  EXPECT_LT((link(*panda, "panda_leftfinger").moved_by.back().axis - hand_y).norm(), 1e-9);
}

// The foot is where the base spreads, not its lowest point: a cable hanging below a flat base does not lift the
// robot off its face, and a sphere's bottom is not a face. On Drake's UR3e the collision spheres alone put it
// 53 mm below the mounting face (their lowest point 58 mm) and the visual's cable 345 mm; robot.model finds it on
// the visual's underside and hands it on with the collision geometry.
TEST(Model, TheFootIsWhereTheBaseSpreadsNotWhatHangsBelowIt) {
  const auto primitive = [](LinkShape::Kind kind, const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
    LinkShape s;
    s.kind = kind;
    s.size = size;
    s.origin.translation() = at;
    return s;
  };
  const auto standing = [](const char* name, std::vector<LinkShape> shapes) {
    RobotLink l{name, Eigen::Isometry3d::Identity(), std::move(shapes)};
    l.on_base = true;
    return l;
  };
  RobotModel m;
  m.base_frame = "base";
  m.links = {standing("base", {primitive(LinkShape::Kind::Box, {0.2, 0.2, 0.1}, {0, 0, 0.05}),
                               primitive(LinkShape::Kind::Cylinder, {0.005, 0.3, 0}, {0.05, 0, -0.15})})};
  EXPECT_NEAR(*lowest_point(m, "base"), -0.3, 1e-12);
  EXPECT_NEAR(*foot_point(m), 0.0, 1e-12);
  // A cable's end meshed with 200k vertices in one layer: the layers are swept in one pass, not a pass each.
  auto end = std::make_shared<TriangleMesh>();
  for (int k = 0; k < 200000; ++k)
    end->vertices.emplace_back(0.05f + 0.004f * std::cos(k * 0.1f), 0.004f * std::sin(k * 0.1f),
                               -0.3f - 0.0005f * static_cast<float>(k % 2));
  LinkShape cap;
  cap.mesh = end;
  m.links[0].shapes.push_back(cap);
  EXPECT_NEAR(*foot_point(m), 0.0, 1e-12);
  // A wide part fixed high on a narrow base (a 2 m bar 0.5 m up on a base 0.28 m across) leaves the foot below.
  RobotModel tall;
  tall.links = {standing("post", {primitive(LinkShape::Kind::Cylinder, {0.1, 0.6, 0}, {0, 0, 0.3}),
                                  primitive(LinkShape::Kind::Box, {2.0, 0.05, 0.05}, {0, 0, 0.5})})};
  EXPECT_NEAR(*foot_point(tall), 0.0, 1e-12);
  m.foot = -0.01;  // found by robot.model on another geometry: it wins
  EXPECT_EQ(*foot_point(m), -0.01);

  const fs::path drake = robots_dir().parent_path() / "drake-ur3e/drake_models";
  const auto node = make_node<ModelNode>(std::map<std::string, ParamValue>{
      {"urdf", (drake / "ur_description/urdf/ur3e_cylinders_collision.urdf").string()},
      {"packages", std::map<std::string, std::string>{{"drake_models", drake.string()}}},
      {"density", 2000.0}});
  TestContext ctx;
  node->run(ctx);
  auto robot = ctx.out(ModelNode::kRobot);
  ASSERT_TRUE(robot && robot->foot);
  EXPECT_NEAR(*robot->foot, 0.0, 0.001);
  EXPECT_NEAR(ctx.real_metric("foot"), *robot->foot, 1e-12);
  RobotModel spheres = *robot;
  spheres.foot.reset();
  EXPECT_NEAR(*foot_point(spheres), -0.053, 0.002);
  EXPECT_NEAR(*lowest_point(spheres, "ur_base_link"), -0.058, 1e-9);
}

}  // namespace
}  // namespace cellmap::robot::test
