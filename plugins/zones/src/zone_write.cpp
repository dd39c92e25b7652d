#include <fmt/format.h>

#include <Eigen/Geometry>
#include <sstream>

#include "cellmap/yaml_reader.hpp"
#include "zone_file.hpp"

namespace cellmap::zones {

bool zone_bounds(const Zone& z, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> corners;
  switch (z.shape) {
    case Zone::Shape::HalfSpace: return false;
    case Zone::Shape::Sphere: {
      lo = z.pose.translation() - Eigen::Vector3d::Constant(z.size.x());
      hi = z.pose.translation() + Eigen::Vector3d::Constant(z.size.x());
      return true;
    }
    case Zone::Shape::Box:
    case Zone::Shape::Cylinder: {
      const Eigen::Vector3d h = z.shape == Zone::Shape::Box ? Eigen::Vector3d(z.size / 2)
                                                            : Eigen::Vector3d(z.size.x(), z.size.x(), z.size.y() / 2);
      for (int i = 0; i < 8; ++i)
        corners.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
      break;
    }
    case Zone::Shape::Prism:
      for (const auto& p : z.polygon) {
        corners.emplace_back(p.x(), p.y(), z.z_min);
        corners.emplace_back(p.x(), p.y(), z.z_max);
      }
      break;
  }
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  hi = -lo;
  for (const auto& c : corners) {
    const Eigen::Vector3d w = z.pose * c;
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  return true;
}

std::string zones_to_yaml(const ZoneSet& set, bool with_aabb) {
  std::ostringstream o;
  o << "frame: " << yaml_quoted(set.frame) << "\nzones:" << (set.zones.empty() ? " []\n" : "\n");
  for (const Zone& z : set.zones) {
    o << "  - name: " << yaml_quoted(z.name) << "\n";
    o << "    kind: " << to_string(z.kind) << "\n";
    o << "    shape: " << to_string(z.shape) << "\n";
    if (!z.frame.empty()) o << "    frame: " << yaml_quoted(z.frame) << "\n";
    const Eigen::Quaterniond q(z.pose.linear());
    o << "    position: " << yaml_vector(z.pose.translation()) << "\n";
    o << fmt::format("    orientation: [{}, {}, {}, {}]\n", q.x(), q.y(), q.z(), q.w());
    switch (z.shape) {
      case Zone::Shape::Box: o << "    size: " << yaml_vector(z.size) << "\n"; break;
      case Zone::Shape::Cylinder: o << fmt::format("    radius: {}\n    height: {}\n", z.size.x(), z.size.y()); break;
      case Zone::Shape::Sphere: o << fmt::format("    radius: {}\n", z.size.x()); break;
      case Zone::Shape::Prism: {
        o << "    polygon: [";
        for (std::size_t i = 0; i < z.polygon.size(); ++i)
          o << (i ? ", " : "") << fmt::format("[{}, {}]", z.polygon[i].x(), z.polygon[i].y());
        o << fmt::format("]\n    z_min: {}\n    z_max: {}\n", z.z_min, z.z_max);
        break;
      }
      case Zone::Shape::HalfSpace: o << "    normal: " << yaml_vector(z.normal) << fmt::format("\n    offset: {}\n", z.offset); break;
    }
    if (z.kind == Zone::Kind::ReducedSpeed) o << fmt::format("    speed_limit: {}\n", z.speed_limit);
    if (!z.attributes.empty()) {
      o << "    attributes:\n";
      for (const auto& [k, v] : z.attributes) o << "      " << yaml_quoted(k) << ": " << yaml_quoted(v) << "\n";
    }
    Eigen::Vector3d lo, hi;
    if (with_aabb && zone_bounds(z, lo, hi)) o << "    aabb: {min: " << yaml_vector(lo) << ", max: " << yaml_vector(hi) << "}\n";
  }
  return o.str();
}

}  // namespace cellmap::zones
