#include "zone_clear.hpp"

#include <vector>

#include "cellmap/error.hpp"

namespace cellmap::occupancy {

bool zone_contains(const Zone& z, const Eigen::Vector3d& p_frame) {
  const Eigen::Vector3d p = z.pose.inverse() * p_frame;
  switch (z.shape) {
    case Zone::Shape::Box:
      return std::abs(p.x()) <= z.size.x() / 2 && std::abs(p.y()) <= z.size.y() / 2 &&
             std::abs(p.z()) <= z.size.z() / 2;
    case Zone::Shape::Cylinder:
      return p.x() * p.x() + p.y() * p.y() <= z.size.x() * z.size.x() && std::abs(p.z()) <= z.size.y() / 2;
    case Zone::Shape::Sphere: return p.norm() <= z.size.x();
    case Zone::Shape::HalfSpace: return z.normal.dot(p) <= z.offset;
    case Zone::Shape::Prism: {
      if (p.z() < z.z_min || p.z() > z.z_max || z.polygon.size() < 3) return false;
      // Convex: inside when on the same side of every edge as the polygon's orientation.
      double area = 0;
      const std::size_t n = z.polygon.size();
      for (std::size_t i = 0; i < n; ++i) {
        const auto& a = z.polygon[i];
        const auto& b = z.polygon[(i + 1) % n];
        area += a.x() * b.y() - b.x() * a.y();
      }
      const double sign = area >= 0 ? 1.0 : -1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d e = z.polygon[(i + 1) % n] - z.polygon[i];
        const Eigen::Vector2d q = p.head<2>() - z.polygon[i];
        if (sign * (e.x() * q.y() - e.y() * q.x()) < 0) return false;
      }
      return true;
    }
  }
  return false;
}

std::vector<octomap::OcTreeKey> zone_cells(const octomap::OcTree& tree, const ZoneSet& zones, const std::string& frame,
                                           const std::set<Zone::Kind>& kinds, ClearStats* stats) {
  ClearStats local;
  ClearStats& s = stats ? *stats : local;
  std::vector<const Zone*> active;
  for (const Zone& z : zones.zones) {
    if (!kinds.count(z.kind)) continue;
    const std::string& zf = z.frame.empty() ? zones.frame : z.frame;
    if (zf != frame)
      throw Error("zone '" + z.name + "' is in frame '" + zf + "' but the map is in '" + frame + "'");
    active.push_back(&z);
  }
  s.zones = active.size();
  if (active.empty()) return {};
  const unsigned D = tree.getTreeDepth();
  std::vector<octomap::OcTreeKey> to_clear;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    const unsigned mask = ~((1u << (D - depth)) - 1u);
    const octomap::OcTreeKey k = it.getKey();
    const int n = 1 << (D - depth);
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int zz = 0; zz < n; ++zz) {
          octomap::OcTreeKey c((k[0] & mask) + x, (k[1] & mask) + y, (k[2] & mask) + zz);
          const Eigen::Vector3d p(tree.keyToCoord(c[0]), tree.keyToCoord(c[1]), tree.keyToCoord(c[2]));
          for (const Zone* z : active)
            if (zone_contains(*z, p)) { to_clear.push_back(c); break; }
        }
  }
  s.cleared = to_clear.size();
  return to_clear;
}

void clear_cells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& cells) {
  if (cells.empty()) return;
  const float free = tree.getClampingThresMinLog();
  for (const auto& c : cells) tree.setNodeValue(c, free, true);
  tree.updateInnerOccupancy();
  tree.prune();
}

void clear_zones(octomap::OcTree& tree, const ZoneSet& zones, const std::string& frame,
                 const std::set<Zone::Kind>& kinds, ClearStats* stats) {
  clear_cells(tree, zone_cells(tree, zones, frame, kinds, stats));
}

}  // namespace cellmap::occupancy
