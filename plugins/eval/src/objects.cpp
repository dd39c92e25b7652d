#include "objects.hpp"

#include <cmath>
#include <map>

#include "cellmap/error.hpp"
#include "cellmap/yaml_reader.hpp"

namespace cellmap::eval {

bool inside(const GtSolid& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = s.pose.inverse() * p;
  if (!s.cylinder) return (q.cwiseAbs().array() <= 0.5 * s.size.array()).all();
  return q.head<2>().norm() <= s.size.x() && std::abs(q.z()) <= 0.5 * s.size.y();
}

double distance(const GtSolid& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = s.pose.inverse() * p;
  if (!s.cylinder) return (q.cwiseAbs() - 0.5 * s.size).cwiseMax(0.0).norm();
  const double radial = std::max(0.0, q.head<2>().norm() - s.size.x());
  return Eigen::Vector2d(radial, std::max(0.0, std::abs(q.z()) - 0.5 * s.size.y())).norm();
}

void bounds(const GtSolid& s, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  const Eigen::Vector3d h = s.cylinder ? Eigen::Vector3d(s.size.x(), s.size.x(), 0.5 * s.size.y()) : Eigen::Vector3d(0.5 * s.size);
  lo = Eigen::Vector3d::Constant(1e300);
  hi = -lo;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c = s.pose * Eigen::Vector3d(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
}

std::vector<GtObject> read_objects_yaml(const std::filesystem::path& file, std::string* frame) {
  const YamlReader r{file.string()};
  const YAML::Node root = r.load();
  if (!root.IsMap() || !root["objects"] || !root["objects"].IsSequence())
    r.fail(root, "expected a mapping with an 'objects' list");
  if (frame && root["frame"]) *frame = r.str(root["frame"], "frame");
  constexpr double kBig = 1e6;
  std::vector<GtObject> out;
  for (std::size_t i = 0; i < root["objects"].size(); ++i) {
    const YAML::Node o = root["objects"][i];
    const std::string what = "objects[" + std::to_string(i) + "]";
    GtObject obj{r.str_at(o, "name", what), r.str_at(o, "category", what, std::string()), {}};
    const YAML::Node parts = r.required(o, "parts", what);
    if (!parts.IsSequence()) r.fail(parts, what + ".parts: expected a list");
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const YAML::Node p = parts[k];
      const std::string pw = what + ".parts[" + std::to_string(k) + "]";
      const std::string shape = r.str_at(p, "shape", pw);
      GtSolid s;
      s.pose.translation() = r.reals_at(p, "center", pw, 3, -kBig, kBig);
      const Eigen::VectorXd q = r.reals_at(p, "quaternion_xyzw", pw, 4, -1.01, 1.01);
      if (std::abs(q.norm() - 1.0) > 1e-3) r.fail(p["quaternion_xyzw"], pw + ".quaternion_xyzw: not a unit quaternion");
      s.pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
      if (shape == "box") {
        s.size = r.reals_at(p, "size", pw, 3, -kBig, kBig);
      } else if (shape == "cylinder") {
        s.cylinder = true;
        s.size = {r.real_at(p, "radius", pw, -kBig, kBig), r.real_at(p, "height", pw, -kBig, kBig), 0};
      } else {
        r.fail(p["shape"], pw + ".shape: unknown shape '" + shape + "' (expected box or cylinder)");
      }
      if ((s.size.head(s.cylinder ? 2 : 3).array() <= 0).any()) r.fail(p, pw + ": sizes must be positive");
      obj.solids.push_back(s);
    }
    out.push_back(std::move(obj));
  }
  return out;
}

std::vector<GtObject> objects_from_zones(const ZoneSet& zones) {
  std::vector<GtObject> out;
  std::map<std::string, std::size_t> by_name;
  for (const auto& z : zones.zones) {
    GtSolid s;
    s.pose = z.pose;
    if (z.shape == Zone::Shape::Box) s.size = z.size;
    else if (z.shape == Zone::Shape::Cylinder) s.cylinder = true, s.size = {z.size.x(), z.size.y(), 0};
    else throw Error("eval.voxels: zone '" + z.name + "' is a " + std::string(to_string(z.shape)) + "; only boxes and cylinders are objects");
    auto it = by_name.find(z.name);
    if (it == by_name.end()) {
      const auto cat = z.attributes.count("category") ? z.attributes.at("category") : std::string();
      it = by_name.emplace(z.name, out.size()).first;
      out.push_back({z.name, cat, {}});
    }
    out[it->second].solids.push_back(s);
  }
  return out;
}

}  // namespace cellmap::eval
