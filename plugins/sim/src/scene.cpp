#include "scene.hpp"

#include <cmath>

#include "cellmap/error.hpp"

namespace cellmap::sim {
namespace {

void sphere(double r, const Eigen::Isometry3d& T, TriangleMesh& m) {
  const int nu = 16, nv = 8;
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
      m.vertices.push_back(
          (T * Eigen::Vector3d(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th))).cast<float>());
    }
  auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
}

// How far the base frame must move along its own z for the base's underside (foot_point: where the links held to
// the base link by fixed joints spread along that z, not a cable below them) to be at the position: a robot
// upright, hanging or on a wall stands on its mounting face, one whose pedestal is a link of its own on its foot.
double foot_lift(const RobotModel& robot, const CellDescription& cell) {
  const std::optional<double> foot = foot_point(robot);
  if (!foot)
    throw Error(cell.robot_where + ": robot.stand: foot, but neither the base link '" + robot.base_frame +
                "' nor a link fixed to it has geometry to stand on (stand: origin puts the base frame's origin at "
                "the position)");
  const double lowest = *foot;
  // A base whose underside is at its origin comes out a tenth of a micron off it through the meshes' float
  // vertices: it stands where `origin` puts it, so that the rendering (ranges rounded to the mm) is the same.
  return std::abs(lowest) < 1e-6 ? 0.0 : -lowest;
}

}  // namespace

TriangleMesh robot_triangles(const RobotModel& robot) {
  TriangleMesh m;
  for (const auto& link : robot.links)
    for (const auto& s : link.shapes) {
      const Eigen::Isometry3d T = link.pose * s.origin;
      switch (s.kind) {
        case LinkShape::Kind::Mesh:
          if (!s.mesh) throw Error("robot link '" + link.name + "': mesh shape without a mesh (" + s.source + ")");
          append_mesh(*s.mesh, T, m, 0);
          break;
        case LinkShape::Kind::Box: {
          Solid b;
          b.pose = T;
          b.size = s.size;
          tessellate(b, 10.0, m, 0);
          break;
        }
        case LinkShape::Kind::Cylinder: {
          Solid c;
          c.kind = Solid::Kind::Cylinder;
          c.pose = T;
          c.size = {s.size.x(), s.size.y(), 0};
          tessellate(c, 0.02, m, 0);
          break;
        }
        case LinkShape::Kind::Sphere:
          sphere(s.size.x(), T, m);
          break;
      }
    }
  m.triangle_group.assign(m.triangles.size(), 0);
  return m;
}

Scene build_scene(const CellDescription& cell, const RobotModel* robot, double max_edge) {
  Scene sc;
  sc.cell = cell;
  if (robot) sc.base_frame = robot->base_frame;
  for (std::size_t o = 0; o < cell.objects.size(); ++o) {
    sc.mesh.group_names.push_back(cell.objects[o].name);
    for (const auto& part : cell.objects[o].parts) {
      const auto before = sc.mesh.triangles.size();
      // Boxes stay 12 triangles whatever their size: flat faces lose nothing.
      tessellate(part, part.kind == Solid::Kind::Box ? 1e3 : max_edge, sc.mesh, static_cast<std::uint32_t>(o));
      sc.triangle_solid.resize(sc.mesh.triangles.size(), static_cast<int>(sc.solids.size()));
      (void)before;
      sc.solids.push_back(part);
      sc.solid_object.push_back(static_cast<int>(o));
    }
  }
  if (robot) {
    if (!cell.has_robot)
      throw Error(cell.file + ": a robot is wired into sim.cell but the description has no 'robot' section to place it");
    const auto g = static_cast<std::uint32_t>(sc.mesh.group_names.size());
    sc.mesh.group_names.push_back("robot");
    const TriangleMesh rm = robot_triangles(*robot);
    if (rm.triangles.empty()) throw Error(cell.robot_where + ": the wired robot '" + robot->name + "' has no geometry");
    if (cell.robot_on_foot)
      sc.cell.cell_from_base.translation() += sc.cell.cell_from_base.linear().col(2) * foot_lift(*robot, cell);
    append_mesh(rm, sc.cell.cell_from_base, sc.mesh, g);
    sc.triangle_solid.resize(sc.mesh.triangles.size(), -1);
  }
  sc.mesh.frame = "cell";
  return sc;
}

}  // namespace cellmap::sim
