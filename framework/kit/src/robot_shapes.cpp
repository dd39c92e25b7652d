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
    : kind_(shape.kind), base_to_shape_(shape_in_base.inverse()) {
  switch (kind_) {
    case LinkShape::Kind::Box: unpadded_ = shape.size * scale / 2; break;
    case LinkShape::Kind::Cylinder: unpadded_ = Eigen::Vector3d(shape.size[0] * scale, shape.size[1] * scale / 2, 0); break;
    case LinkShape::Kind::Sphere: unpadded_ = Eigen::Vector3d(shape.size[0] * scale, 0, 0); break;
    case LinkShape::Kind::Mesh: {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const auto& v : shape.mesh->vertices) centre += v.cast<double>();
      centre /= static_cast<double>(std::max<std::size_t>(1, shape.mesh->vertices.size()));
      std::vector<Eigen::Vector3d> vertices;
      vertices.reserve(shape.mesh->vertices.size());
      for (const auto& v : shape.mesh->vertices) {
        vertices.push_back(centre + (v.cast<double>() - centre) * scale);
        bounds_.extend(vertices.back());
      }
      mesh_ = std::make_shared<TriangleBvh>(vertices, shape.mesh->triangles);
      break;
    }
  }
  grow(padding);
  // The bounding ball's centre does not move with the padding: the shape grows evenly about it.
  const bool mesh_centre = kind_ == LinkShape::Kind::Mesh && !bounds_.isEmpty();
  centre_ = shape_in_base * (mesh_centre ? Eigen::Vector3d(bounds_.center()) : Eigen::Vector3d::Zero());
}

void InflatedShape::grow(double padding) {
  padding_ = padding;
  switch (kind_) {
    case LinkShape::Kind::Box:
      half_ = unpadded_ + Eigen::Vector3d::Constant(padding);
      radius_ = half_.norm();
      break;
    case LinkShape::Kind::Cylinder:
      half_ = Eigen::Vector3d(unpadded_[0] + padding, unpadded_[1] + padding, 0);
      radius_ = std::hypot(half_[0], half_[1]);
      break;
    case LinkShape::Kind::Sphere:
      half_ = Eigen::Vector3d(unpadded_[0] + padding, 0, 0);
      radius_ = half_[0];
      break;
    case LinkShape::Kind::Mesh:
      box_ = bounds_;
      if (box_.isEmpty()) break;
      box_.min().array() -= padding;
      box_.max().array() += padding;
      radius_ = box_.diagonal().norm() / 2;
      break;
  }
}

InflatedShape InflatedShape::regrown(double padding) const {
  InflatedShape out = *this;
  out.grow(padding);
  return out;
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
  return (padding_ > 0 && mesh_->within(p, padding_)) || mesh_->winding_inside(p);
}

InflatedShape::Ball InflatedShape::ball(const Eigen::Vector3d& centre_base, double radius, BallMemo& memo) const {
  if (kind_ != LinkShape::Kind::Mesh) return Ball::Unsure;
  const Eigen::Vector3d c = base_to_shape_ * centre_base;
  if (box_.isEmpty() || box_.exteriorDistance(c) > radius) return Ball::Outside;
  for (int i = 0; i < memo.size; ++i) {
    const auto& e = memo.seen[i];
    const double g = (c - e.q).norm();
    if (e.exact && e.d + g + radius <= padding_) return Ball::Inside;
    // No triangle between q and the ball, so a closed mesh's side is the same through it: inside stays inside,
    // outside is outside when the padding does not reach the ball either.
    if (e.side > 0 && e.d - g - radius > 0) return Ball::Inside;
    if (e.side < 0 && e.d - g - radius > padding_) return Ball::Outside;
  }
  // Beyond this the distance only serves later balls' memos: a bounded search prunes most of the tree.
  const double bound = padding_ + 3 * radius;
  const double d = mesh_->distance(c, bound);  // `bound` when none is that near: then a lower bound
  auto& slot = memo.seen[memo.next];
  slot = {c, d, 0, d < bound};
  memo.next = (memo.next + 1) % static_cast<int>(memo.seen.size());
  memo.size = std::max(memo.size, memo.next == 0 ? static_cast<int>(memo.seen.size()) : memo.next);
  if (d + radius <= padding_) return Ball::Inside;
  // Nearer, the ball's samples decide: the padding reaches into it (asking the winding number there too, for the
  // few balls inside the mesh, cost more than it saved).
  if (d - radius <= padding_) return Ball::Unsure;
  // An open mesh's winding number moves off the surface too (near its holes), by as much as winding_side bounds.
  const int side = mesh_->winding_side(c, radius);
  if (mesh_->closed()) slot.side = side;
  return side > 0 ? Ball::Inside : side < 0 ? Ball::Outside : Ball::Unsure;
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
