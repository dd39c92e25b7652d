#include "attached_parts.hpp"

#include <octomap/OcTreeKey.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include <fmt/format.h>

#include "cellmap/kit/robot_shapes.hpp"
#include "cellmap/kit/robot_volume.hpp"

namespace cellmap::robot {
namespace {

Eigen::Vector3d centre(const octomap::OcTree& tree, const octomap::OcTreeKey& k) {
  const auto c = tree.keyToCoord(k);
  return {c.x(), c.y(), c.z()};
}

// The occupied voxels in `box`, at the finest resolution.
octomap::KeySet occupied_in(const octomap::OcTree& tree, const Eigen::AlignedBox3d& box) {
  octomap::KeySet out;
  kit::for_each_occupied_voxel(tree, box,
                               [&](const Eigen::Vector3d& v) { out.insert(tree.coordToKey(v.x(), v.y(), v.z())); });
  return out;
}

template <class F>
void for_neighbours(const octomap::OcTreeKey& k, F&& f) {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        f(octomap::OcTreeKey(static_cast<octomap::key_type>(k[0] + dx), static_cast<octomap::key_type>(k[1] + dy),
                             static_cast<octomap::key_type>(k[2] + dz)));
      }
}

RobotModel only_links(const RobotModel& robot, bool on_base) {
  RobotModel part;
  part.base_frame = robot.base_frame;
  for (const auto& l : robot.links)
    if (l.on_base == on_base && !l.shapes.empty()) part.links.push_back(l);
  return part;
}

bool inside_any(const std::vector<kit::InflatedShape>& shapes, const Eigen::Vector3d& p) {
  for (const auto& s : shapes)
    if (s.contains(p)) return true;
  return false;
}

}  // namespace

std::vector<AttachedPart> attached_parts(const octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& freed,
                                         const RobotModel& robot, const AttachedLimits& limits) {
  const double res = tree.getResolution();
  // A voxel freed for a link met it grown by the padding; grown by a voxel's diagonal more, the link holds its
  // centre. Only those start a set: one next to the base's freed voxels is the base's neighbour.
  std::vector<std::pair<std::string, std::vector<kit::InflatedShape>>> arm;
  for (const auto& l : robot.links)
    if (!l.on_base && !l.shapes.empty()) {
      RobotModel one;
      one.links.push_back(l);
      arm.emplace_back(l.name, kit::inflate_robot(one, limits.padding + res * std::sqrt(3.0), 1.0));
    }
  Eigen::AlignedBox3d region = kit::robot_bounds(robot);
  if (freed.empty() || arm.empty() || region.isEmpty()) return {};
  region.min().array() -= limits.max_extent + 2 * res;
  region.max().array() += limits.max_extent + 2 * res;
  // A set cut off by the region's edge may be longer than it looks there.
  Eigen::AlignedBox3d inner = region;
  inner.min().array() += 1.5 * res;
  inner.max().array() -= 1.5 * res;
  const octomap::KeySet occupied = occupied_in(tree, region);
  const octomap::KeySet freed_set(freed.begin(), freed.end());
  const auto base_shapes = kit::inflate_robot(only_links(robot, true), limits.base_margin, 1.0);
  // The crop cuts at the sensed map's leaf, and a step to a diagonal neighbour moves a centre by a leaf's diagonal.
  const double leaf = limits.sensed ? std::max(res, limits.sensed->getResolution()) : res;
  auto cut_beside = [&](const octomap::OcTreeKey& k) {
    bool cut = false;
    for_neighbours(k, [&](const octomap::OcTreeKey& n) {
      if (cut || occupied.count(n) || freed_set.count(n)) return;
      const auto p = tree.keyToCoord(n);
      const auto* was = limits.sensed->search(p);
      cut = was && limits.sensed->isNodeOccupied(was);
    });
    return cut;
  };
  auto holds = [&](const octomap::OcTreeKey& k, const Eigen::Vector3d& c, const Eigen::AlignedBox3d& box) {
    if ((box.sizes().array() + res).matrix().norm() > limits.max_extent || !inner.contains(c) ||
        inside_any(base_shapes, c))
      return true;
    if (limits.reach > 0 && c.norm() > limits.reach - std::sqrt(3.0) * leaf - res) return true;
    for (const auto& u : limits.user)
      if (u.contains(c)) return true;
    return limits.sensed && cut_beside(k);
  };

  std::vector<AttachedPart> parts;
  octomap::KeySet seen;
  for (const auto& f : freed) {
    const Eigen::Vector3d at = centre(tree, f);
    const std::string* link = nullptr;
    // The links come depth-first from the root: on a chain the last that holds the voxel is the one farthest out,
    // where a tool hangs.
    for (auto it = arm.rbegin(); it != arm.rend() && !link; ++it)
      if (inside_any(it->second, at)) link = &it->first;
    if (!link) continue;
    for_neighbours(f, [&](const octomap::OcTreeKey& start) {
      if (!occupied.count(start) || freed_set.count(start) || !seen.insert(start).second) return;
      AttachedPart part;
      part.link = *link;
      bool held = false;
      std::deque<octomap::OcTreeKey> queue{start};
      while (!queue.empty()) {
        const auto k = queue.front();
        queue.pop_front();
        const Eigen::Vector3d c = centre(tree, k);
        part.box.extend(c);
        // Followed to its end even when held, so that its other voxels do not start a set of their own.
        held = held || holds(k, c, part.box);
        if (!held) part.keys.push_back(k);
        for_neighbours(k, [&](const octomap::OcTreeKey& n) {
          if (occupied.count(n) && !freed_set.count(n) && seen.insert(n).second) queue.push_back(n);
        });
      }
      if (held) return;
      part.box.min().array() -= res / 2;
      part.box.max().array() += res / 2;
      parts.push_back(std::move(part));
    });
  }
  return parts;
}

std::string attached_summary(const std::vector<AttachedPart>& parts, double resolution) {
  std::size_t voxels = 0;
  std::string where;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    voxels += p.keys.size();
    if (i == 3) where += fmt::format("; {} more", parts.size() - i);
    if (i >= 3) continue;
    const Eigen::Vector3d s = p.box.sizes();
    where += fmt::format("{}{} at link '{}', {:.2f} x {:.2f} x {:.2f} m", i ? "; " : "", p.keys.size(), p.link,
                         s.x(), s.y(), s.z());
  }
  return fmt::format("{} occupied {:g} m voxels in {} part{} that touch the robot's arm and nothing else ({}): "
                     "what is left of its own points, or a tool, a held part or a dress pack the URDF does not "
                     "hold, which move with the robot",
                     voxels, resolution, parts.size(), parts.size() == 1 ? "" : "s", where);
}

}  // namespace cellmap::robot
