#include "cellmap/kit/robot_shapes.hpp"

#include <cmath>

namespace cellmap::kit {

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

InflatedShape::InflatedShape(const LinkShape& shape, const Eigen::Isometry3d& shape_in_base, double padding,
                             double scale)
    : kind_(shape.kind), base_to_shape_(shape_in_base.inverse()), padding_(padding) {
  switch (kind_) {
    case LinkShape::Kind::Box: half_ = shape.size * scale / 2 + Eigen::Vector3d::Constant(padding); break;
    case LinkShape::Kind::Cylinder:
      half_ = Eigen::Vector3d(shape.size[0] * scale + padding, shape.size[1] * scale / 2 + padding, 0);
      break;
    case LinkShape::Kind::Sphere: half_ = Eigen::Vector3d(shape.size[0] * scale + padding, 0, 0); break;
    case LinkShape::Kind::Mesh: {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& v : shape.mesh->vertices) centre += v.cast<double>();
      centre /= static_cast<double>(std::max<std::size_t>(1, shape.mesh->vertices.size()));
      for (const auto& v : shape.mesh->vertices) {
        vertices_.push_back(centre + (v.cast<double>() - centre) * scale);
        box_.extend(vertices_.back());
      }
      box_.min().array() -= padding;
      box_.max().array() += padding;
      triangles_ = &shape.mesh->triangles;
      break;
    }
  }
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  switch (kind_) {
    case LinkShape::Kind::Box: radius_ = half_.norm(); break;
    case LinkShape::Kind::Cylinder: radius_ = std::hypot(half_[0], half_[1]); break;
    case LinkShape::Kind::Sphere: radius_ = half_[0]; break;
    case LinkShape::Kind::Mesh:
      if (!box_.isEmpty()) {
        local = box_.center();
        radius_ = box_.diagonal().norm() / 2;
      }
      break;
  }
  centre_ = shape_in_base * local;
}

bool InflatedShape::contains(const Eigen::Vector3d& p_base) const {
  const Eigen::Vector3d p = base_to_shape_ * p_base;
  switch (kind_) {
    case LinkShape::Kind::Box: return (p.cwiseAbs() - half_).maxCoeff() <= 0;
    case LinkShape::Kind::Cylinder: return std::abs(p.z()) <= half_[1] && p.head<2>().norm() <= half_[0];
    case LinkShape::Kind::Sphere: return p.norm() <= half_[0];
    case LinkShape::Kind::Mesh: return box_.contains(p) && mesh_contains(p);
  }
  return false;
}

bool InflatedShape::mesh_contains(const Eigen::Vector3d& p) const {
  // Generalised winding number: robust to the small holes and flipped faces real collision meshes have.
  double solid = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& t : *triangles_) {
    const Eigen::Vector3d a = vertices_[t[0]] - p, b = vertices_[t[1]] - p, c = vertices_[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    solid += 2 * std::atan2(num, den);
    if (padding_ > 0 && nearest > padding_)
      nearest = std::min(nearest, point_triangle_distance(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]));
  }
  return std::abs(solid) / (4 * M_PI) > 0.5 || nearest <= padding_;
}

std::vector<InflatedShape> inflate_robot(const RobotModel& robot, double padding, double scale) {
  std::vector<InflatedShape> out;
  for (const auto& l : robot.links)
    for (const auto& s : l.shapes) out.emplace_back(s, l.pose * s.origin, padding, scale);
  return out;
}

Eigen::AlignedBox3d robot_bounds(const RobotModel& robot) {
  Eigen::AlignedBox3d box;
  for (const auto& l : robot.links)
    for (const auto& s : l.shapes) {
      const Eigen::Isometry3d T = l.pose * s.origin;
      if (s.kind == LinkShape::Kind::Mesh) {
        for (const auto& v : s.mesh->vertices) box.extend(T * v.cast<double>());
        continue;
      }
      const double r = s.kind == LinkShape::Kind::Box      ? s.size.norm() / 2
                       : s.kind == LinkShape::Kind::Cylinder ? std::hypot(s.size[0], s.size[1] / 2)
                                                             : s.size[0];
      box.extend(T.translation() + Eigen::Vector3d::Constant(r));
      box.extend(T.translation() - Eigen::Vector3d::Constant(r));
    }
  return box;
}

}  // namespace cellmap::kit
