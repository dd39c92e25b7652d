#include "objects.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

#include "cellmap/error.hpp"

namespace cellmap::eval {

bool inside(const GtSolid& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = s.pose.inverse() * p;
  if (!s.cylinder) return (q.cwiseAbs().array() <= 0.5 * s.size.array()).all();
  return q.head<2>().norm() <= s.size.x() && std::abs(q.z()) <= 0.5 * s.size.y();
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

namespace {
struct Where {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    const auto m = n.Mark();
    throw Error(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": " + msg);
  }
  Eigen::VectorXd vec(const YAML::Node& map, const std::string& key, int len, const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, what + ": missing '" + key + "'");
    if (!n.IsSequence() || static_cast<int>(n.size()) != len)
      fail(n, what + "." + key + ": expected " + std::to_string(len) + " numbers");
    Eigen::VectorXd v(len);
    for (int i = 0; i < len; ++i) v[i] = num(n[i], what + "." + key);
    return v;
  }
  double num(const YAML::Node& n, const std::string& what) const {
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, what + ": not a finite number");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, what + ": expected a number");
    }
  }
};
}  // namespace

std::vector<GtObject> read_objects_yaml(const std::filesystem::path& file, std::string* frame) {
  const Where w{file.string()};
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw Error(file.string() + ": cannot open the objects file");
  } catch (const YAML::ParserException& e) {
    throw Error(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["objects"] || !root["objects"].IsSequence())
    throw Error(file.string() + ": expected a mapping with an 'objects' list");
  if (frame && root["frame"]) *frame = root["frame"].as<std::string>();
  std::vector<GtObject> out;
  for (std::size_t i = 0; i < root["objects"].size(); ++i) {
    const YAML::Node o = root["objects"][i];
    const std::string what = "objects[" + std::to_string(i) + "]";
    if (!o["name"]) w.fail(o, what + ": missing 'name'");
    GtObject obj{o["name"].as<std::string>(), o["category"] ? o["category"].as<std::string>() : "", {}};
    if (!o["parts"] || !o["parts"].IsSequence()) w.fail(o, what + ": missing 'parts' list");
    for (std::size_t k = 0; k < o["parts"].size(); ++k) {
      const YAML::Node p = o["parts"][k];
      const std::string pw = what + ".parts[" + std::to_string(k) + "]";
      if (!p["shape"]) w.fail(p, pw + ": missing 'shape'");
      const std::string shape = p["shape"].as<std::string>();
      GtSolid s;
      s.pose.translation() = w.vec(p, "center", 3, pw);
      const Eigen::VectorXd q = w.vec(p, "quaternion_xyzw", 4, pw);
      if (std::abs(q.norm() - 1.0) > 1e-3) w.fail(p["quaternion_xyzw"], pw + ".quaternion_xyzw: not a unit quaternion");
      s.pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
      if (shape == "box") {
        s.size = w.vec(p, "size", 3, pw);
      } else if (shape == "cylinder") {
        s.cylinder = true;
        if (!p["radius"] || !p["height"]) w.fail(p, pw + ": a cylinder needs 'radius' and 'height'");
        s.size = {w.num(p["radius"], pw + ".radius"), w.num(p["height"], pw + ".height"), 0};
      } else {
        w.fail(p["shape"], pw + ".shape: unknown shape '" + shape + "' (expected box or cylinder)");
      }
      if ((s.size.head(s.cylinder ? 2 : 3).array() <= 0).any()) w.fail(p, pw + ": sizes must be positive");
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
