#include <fmt/format.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "cellmap/types/depth.hpp"
#include "cellmap/types/edits.hpp"
#include "cellmap/types/metrics.hpp"
#include "cellmap/types/occupancy.hpp"
#include "cellmap/types/robot.hpp"
#include "cellmap/types/zones.hpp"

namespace cellmap {

std::size_t DepthSequence::bytes() const {
  return rays.capacity() * sizeof(Eigen::Vector3f) + frames.capacity() * sizeof(Frame);
}

std::string DepthSequence::summary() const {
  return fmt::format("{} frames of {}x{}", frames.size(), width, height);
}

std::size_t RobotModel::bytes() const {
  std::size_t b = 0;
  for (const auto& l : links) {
    for (const auto& s : l.shapes) b += s.mesh ? s.mesh->bytes() : 0;
    for (const auto& s : l.surface) b += s.mesh ? s.mesh->bytes() : 0;
  }
  return b;
}

namespace {
// Points enough to see where a shape spreads across z (not its area): a mesh's vertices, a box's corners, a
// cylinder's rims, a sphere's circles of latitude.
template <class Emit>
void shape_points(const LinkShape& s, const Eigen::Isometry3d& T, Emit emit) {
  constexpr int kRound = 32;
  switch (s.kind) {
    case LinkShape::Kind::Mesh:
      if (s.mesh)
        for (const auto& v : s.mesh->vertices) emit(T * v.cast<double>());
      break;
    case LinkShape::Kind::Box:
      for (int k = 0; k < 8; ++k)
        emit(T * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * s.size.x(), (k & 2 ? 0.5 : -0.5) * s.size.y(),
                                 (k & 4 ? 0.5 : -0.5) * s.size.z()));
      break;
    case LinkShape::Kind::Cylinder:
      for (int k = 0; k < kRound; ++k) {
        const double a = 2 * M_PI * k / kRound;
        for (double h : {-0.5, 0.5})
          emit(T * Eigen::Vector3d(s.size[0] * std::cos(a), s.size[0] * std::sin(a), h * s.size[1]));
      }
      break;
    case LinkShape::Kind::Sphere:
      for (int i = 0; i <= kRound / 2; ++i) {
        const double polar = M_PI * i / (kRound / 2);
        for (int k = 0; k < kRound; ++k) {
          const double a = 2 * M_PI * k / kRound;
          emit(T * (s.size[0] * Eigen::Vector3d(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                                                std::cos(polar))));
        }
      }
      break;
  }
}

// A shape's frame in the base frame turned by `turn` (a robot placed turned in a cell).
Eigen::Isometry3d posed(const RobotLink& l, const LinkShape& s, const Eigen::Matrix3d& turn) {
  Eigen::Isometry3d T = l.pose * s.origin;
  T.linear() = turn * T.linear();
  T.translation() = turn * T.translation();
  return T;
}

// Across-axis extent of points: the diagonal of their bounding box in x and y.
double spread(const std::vector<Eigen::Vector3d>& p) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& q : p) lo = lo.cwiseMin(q.head<2>()), hi = hi.cwiseMax(q.head<2>());
  return p.empty() ? 0.0 : (hi - lo).norm();
}

// The extremes of one coordinate over a window that only moves forward (both ends), in O(1) amortised a step: a
// mesh with a million vertices within a layer must not cost a million squared.
class WindowExtremes {
 public:
  WindowExtremes(const std::vector<Eigen::Vector3d>& p, int axis) : p_(p), axis_(axis) {}
  void push(std::size_t i) {
    while (!lo_.empty() && at(lo_.back()) >= at(i)) lo_.pop_back();
    while (!hi_.empty() && at(hi_.back()) <= at(i)) hi_.pop_back();
    lo_.push_back(i), hi_.push_back(i);
  }
  void drop_before(std::size_t i) {
    while (!lo_.empty() && lo_.front() < i) lo_.pop_front();
    while (!hi_.empty() && hi_.front() < i) hi_.pop_front();
  }
  double extent() const { return at(hi_.front()) - at(lo_.front()); }

 private:
  double at(std::size_t i) const { return p_[i][axis_]; }
  const std::vector<Eigen::Vector3d>& p_;
  int axis_;
  std::deque<std::size_t> lo_, hi_;
};
}  // namespace

std::optional<double> lowest_point(const RobotModel& robot, const std::string& link, const Eigen::Matrix3d& turn) {
  std::optional<double> lowest;
  const auto low = [&](double z) { lowest = lowest ? std::min(*lowest, z) : z; };
  for (const auto& l : robot.links) {
    if (l.name != link) continue;
    for (const auto& s : l.shapes) {
      const Eigen::Isometry3d T = posed(l, s, turn);
      switch (s.kind) {
        case LinkShape::Kind::Mesh:
        case LinkShape::Kind::Box: shape_points(s, T, [&](const Eigen::Vector3d& p) { low(p.z()); }); break;
        case LinkShape::Kind::Cylinder: {  // its axis tilted by a: the rim's lowest point, exactly
          const double az = std::abs(T.linear().col(2).z());
          low(T.translation().z() - s.size[1] / 2 * az - s.size[0] * std::sqrt(std::max(0.0, 1 - az * az)));
          break;
        }
        case LinkShape::Kind::Sphere: low(T.translation().z() - s.size[0]); break;
      }
    }
  }
  return lowest;
}

std::optional<double> foot_point(const RobotModel& robot, const Eigen::Matrix3d& turn) {
  if (robot.foot && turn.isIdentity(1e-12)) return robot.foot;
  std::vector<Eigen::Vector3d> pts;
  for (const auto& l : robot.links) {
    if (!l.on_base) continue;
    for (const auto& s : l.shapes)
      shape_points(s, posed(l, s, turn), [&](const Eigen::Vector3d& p) { pts.push_back(p); });
  }
  if (pts.empty()) return std::nullopt;
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.z() < b.z(); });
  // A layer is the points within kLayer above one: a flat underside is one layer as wide as the base, a cable's
  // end a narrow one, and a rounded bottom widens layer by layer. Wide is a quarter of the whole body's spread,
  // but never more than kWide: a base 0.28 m across under a 2 m bar fixed to it stands on its own underside.
  constexpr double kLayer = 0.001, kShare = 0.25, kWide = 0.05;
  const double wide = std::min(kShare * spread(pts), kWide);
  WindowExtremes x(pts, 0), y(pts, 1);
  std::size_t top = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (; top < pts.size() && pts[top].z() <= pts[i].z() + kLayer; ++top) x.push(top), y.push(top);
    x.drop_before(i), y.drop_before(i);
    if (std::hypot(x.extent(), y.extent()) >= wide) return pts[i].z();
  }
  return pts.front().z();  // never wide enough (a line): its lowest point
}

std::string RobotModel::summary() const {
  return fmt::format("{}: {} links, {} joints, base {}", name, links.size(), joints.size(), base_frame);
}

std::size_t OccupancyMap::bytes() const { return tree ? tree->memoryUsage() : 0; }

std::string OccupancyMap::summary() const {
  if (!tree) return "empty";
  return fmt::format("{} leaves at {} m, frame {}", tree->getNumLeafNodes(), tree->getResolution(), frame);
}

std::size_t ZoneSet::bytes() const { return zones.capacity() * sizeof(Zone); }

std::string ZoneSet::summary() const { return fmt::format("{} zones, frame {}", zones.size(), frame); }

std::string_view to_string(Zone::Kind k) {
  switch (k) {
    case Zone::Kind::KeepOut: return "keep_out";
    case Zone::Kind::ReducedSpeed: return "reduced_speed";
    case Zone::Kind::AllowedContact: return "allowed_contact";
    case Zone::Kind::Monitoring: return "monitoring";
  }
  return "?";
}

std::string_view to_string(Zone::Shape s) {
  switch (s) {
    case Zone::Shape::Box: return "box";
    case Zone::Shape::Cylinder: return "cylinder";
    case Zone::Shape::Sphere: return "sphere";
    case Zone::Shape::Prism: return "prism";
    case Zone::Shape::HalfSpace: return "half_space";
  }
  return "?";
}

std::string VoxelEditSet::summary() const { return fmt::format("{} edits, frame {}", edits.size(), frame); }

std::string_view to_string(VoxelEdit::Op op) {
  switch (op) {
    case VoxelEdit::Op::Add: return "add";
    case VoxelEdit::Op::Remove: return "remove";
    case VoxelEdit::Op::Move: return "move";
    case VoxelEdit::Op::FillBox: return "fill_box";
    case VoxelEdit::Op::ClearBox: return "clear_box";
  }
  return "?";
}

std::string MetricReport::summary() const { return fmt::format("{} metrics", values.size()); }

}  // namespace cellmap
