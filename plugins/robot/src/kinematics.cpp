#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "cellmap/error.hpp"
#include "description.hpp"

namespace cellmap::robot {

namespace {
// A hair of slack so a limit written with fewer digits than the user's value (6.28318530718 vs 2*pi) passes.
constexpr double kLimitSlack = 1e-9;

void check_limits(const RobotDescription& d, const JointDesc& j, double v, const std::string& why) {
  if (!std::isfinite(v))
    throw Error(fmt::format("{}: joint '{}': value {} is not finite", d.urdf_path, j.name, v));
  if (j.limited && (v < j.lower - kLimitSlack || v > j.upper + kLimitSlack))
    throw Error(fmt::format("{}: joint '{}': value {}{} is outside its limits [{}, {}]", d.urdf_path, j.name, v,
                            why, j.lower, j.upper));
}
}  // namespace

std::string default_base(const RobotDescription& d, std::string* why) {
  const auto root = std::find_if(d.links.begin(), d.links.end(), [&](const RobotLink& l) { return l.name == d.root; });
  std::vector<const JointDesc*> from_root;
  for (const auto& j : d.joints)
    if (j.parent == d.root) from_root.push_back(&j);
  const bool bare = root == d.links.end() || root->shapes.empty();
  if (bare && from_root.size() == 1 && from_root[0]->type == JointDesc::Type::Fixed) {
    if (why)
      *why = fmt::format("the root '{}' has no geometry and holds only '{}' by the fixed joint '{}': the robot "
                         "stands on '{}'", d.root, from_root[0]->child, from_root[0]->name, from_root[0]->child);
    return from_root[0]->child;
  }
  if (why) *why = fmt::format("the URDF's root '{}'", d.root);
  return d.root;
}

std::shared_ptr<RobotModel> pose_robot(const RobotDescription& d, const std::map<std::string, double>& joints,
                                       const std::string& base_frame) {
  std::map<std::string, const JointDesc*> by_name;
  for (const auto& j : d.joints) by_name[j.name] = &j;
  for (const auto& [name, v] : joints) {
    auto it = by_name.find(name);
    if (it == by_name.end()) {
      std::string known;
      for (const auto& j : d.joints)
        if (j.movable() && j.mimic.empty()) known += (known.empty() ? "" : ", ") + j.name;
      throw Error(fmt::format("{}: joint '{}' does not exist (movable joints: {})", d.urdf_path, name, known));
    }
    const JointDesc& j = *it->second;
    if (!j.movable()) throw Error(fmt::format("{}: joint '{}' is fixed and takes no value", d.urdf_path, name));
    if (!j.mimic.empty())
      throw Error(fmt::format("{}: joint '{}' mimics '{}': set '{}' instead", d.urdf_path, name, j.mimic, j.mimic));
  }

  // Values of the independent joints first, then mimic chains (a mimic may follow another mimic).
  std::map<std::string, double> value;
  for (const auto& j : d.joints) {
    if (!j.movable() || !j.mimic.empty()) continue;
    if (auto it = joints.find(j.name); it != joints.end()) {
      check_limits(d, j, it->second, "");
      value[j.name] = it->second;
    } else {
      value[j.name] = j.limited ? std::clamp(0.0, j.lower, j.upper) : 0.0;
    }
  }
  for (std::size_t pass = 0; pass <= d.joints.size(); ++pass) {
    bool pending = false;
    for (const auto& j : d.joints) {
      if (!j.movable() || j.mimic.empty() || value.count(j.name)) continue;
      auto lead = value.find(j.mimic);
      if (lead == value.end()) { pending = true; continue; }
      const double v = j.multiplier * lead->second + j.offset;
      check_limits(d, j, v, fmt::format(" (mimicking '{}' = {})", j.mimic, lead->second));
      value[j.name] = v;
    }
    if (!pending) break;
    if (pass == d.joints.size()) throw Error(d.urdf_path + ": mimic joints form a cycle");
  }

  std::map<std::string, Eigen::Isometry3d> pose{{d.root, Eigen::Isometry3d::Identity()}};
  for (const auto& j : d.joints) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == JointDesc::Type::Revolute || j.type == JointDesc::Type::Continuous)
      motion.linear() = Eigen::AngleAxisd(value.at(j.name), j.axis).toRotationMatrix();
    else if (j.type == JointDesc::Type::Prismatic)
      motion.translation() = value.at(j.name) * j.axis;
    pose[j.child] = pose.at(j.parent) * j.origin * motion;
  }

  const std::string base = base_frame.empty() ? default_base(d) : base_frame;
  auto bit = pose.find(base);
  if (bit == pose.end()) throw Error(fmt::format("{}: base frame '{}' is not a link of the URDF", d.urdf_path, base));
  const Eigen::Isometry3d base_inv = bit->second.inverse();

  // Joints come parent before child, so one pass finds every link held to the base by fixed joints.
  std::set<std::string> on_base{base};
  for (const auto& j : d.joints)
    if (j.type == JointDesc::Type::Fixed && on_base.count(j.parent)) on_base.insert(j.child);

  // Each link's movable joints from the root, less those that move the base as well (they move nothing relative to
  // it), as motions in the base frame; a mimic joint's motion is counted to its leader.
  std::map<std::string, std::vector<JointMotion>> from_root{{d.root, {}}};
  for (const auto& j : d.joints) {
    auto chain = from_root.at(j.parent);
    if (j.movable()) {
      const Eigen::Isometry3d frame = base_inv * pose.at(j.parent) * j.origin;
      JointMotion jm;
      jm.joint = j.name;
      jm.prismatic = j.type == JointDesc::Type::Prismatic;
      jm.axis = frame.linear() * j.axis.normalized();
      jm.origin = frame.translation();
      for (const JointDesc* lead = &j; !lead->mimic.empty(); lead = by_name.at(lead->mimic)) {
        jm.joint = lead->mimic;
        jm.multiplier *= lead->multiplier;
      }
      chain.push_back(jm);
    }
    from_root[j.child] = std::move(chain);
  }
  const auto& base_chain = from_root.at(base);
  const auto moves_base = [&](const JointMotion& jm) {
    return std::any_of(base_chain.begin(), base_chain.end(), [&](const JointMotion& b) {
      return b.joint == jm.joint && b.origin.isApprox(jm.origin) && b.axis.isApprox(jm.axis);
    });
  };

  auto m = std::make_shared<RobotModel>();
  m->name = d.name;
  m->base_frame = base;
  m->urdf_path = d.urdf_path;
  m->joints = value;
  for (const auto& l : d.links) {
    RobotLink rl = l;
    rl.pose = base_inv * pose.at(l.name);
    rl.on_base = on_base.count(l.name) > 0;
    for (const auto& jm : from_root.at(l.name))
      if (!moves_base(jm)) rl.moved_by.push_back(jm);
    m->links.push_back(std::move(rl));
  }
  return m;
}

}  // namespace cellmap::robot
