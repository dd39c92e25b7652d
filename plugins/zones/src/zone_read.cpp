#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "cellmap/kit/base_frame.hpp"
#include "cellmap/yaml_reader.hpp"
#include "zone_file.hpp"

namespace cellmap::zones {
namespace {

const std::set<std::string> kCommon = {"name", "kind", "shape", "frame", "position", "orientation",
                                       "rpy", "speed_limit", "attributes", "aabb"};

std::set<std::string> allowed_for(Zone::Shape s) {
  std::set<std::string> k = kCommon;
  switch (s) {
    case Zone::Shape::Box: k.insert("size"); break;
    case Zone::Shape::Cylinder: k.insert({"radius", "height"}); break;
    case Zone::Shape::Sphere: k.insert("radius"); break;
    case Zone::Shape::Prism: k.insert({"polygon", "z_min", "z_max"}); break;
    case Zone::Shape::HalfSpace: k.insert({"normal", "offset"}); break;
  }
  return k;
}

struct ZoneReader {
  YamlReader r;
  std::string prefix;  // "zone 'x': "

  [[noreturn]] void fail(const YAML::Node& n, const std::string& m) const { r.fail(n, prefix + m); }
  double positive(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = r.required(map, key, prefix.substr(0, prefix.size() - 2));
    const double v = r.real(n, prefix + key);
    if (!(v > 0)) fail(n, key + " must be > 0, got " + n.Scalar());
    return v;
  }
  double number(const YAML::Node& map, const std::string& key) const {
    return r.real(r.required(map, key, prefix.substr(0, prefix.size() - 2)), prefix + key);
  }
};

Zone::Kind parse_kind(const ZoneReader& zr, const YAML::Node& n) {
  const std::string s = zr.r.str(n, zr.prefix + "kind");
  if (s == "keep_out") return Zone::Kind::KeepOut;
  if (s == "reduced_speed") return Zone::Kind::ReducedSpeed;
  if (s == "allowed_contact") return Zone::Kind::AllowedContact;
  if (s == "monitoring") return Zone::Kind::Monitoring;
  zr.fail(n, "unknown kind '" + s + "' (expected keep_out, reduced_speed, allowed_contact or monitoring)");
}

Zone::Shape parse_shape(const ZoneReader& zr, const YAML::Node& n) {
  const std::string s = zr.r.str(n, zr.prefix + "shape");
  if (s == "box") return Zone::Shape::Box;
  if (s == "cylinder") return Zone::Shape::Cylinder;
  if (s == "sphere") return Zone::Shape::Sphere;
  if (s == "prism") return Zone::Shape::Prism;
  if (s == "half_space") return Zone::Shape::HalfSpace;
  zr.fail(n, "unknown shape '" + s + "' (expected box, cylinder, sphere, prism or half_space)");
}

void parse_polygon(const ZoneReader& zr, const YAML::Node& n, Zone& z) {
  if (!n.IsSequence() || n.size() < 3) zr.fail(n, "polygon must be a list of at least 3 [x, y] points");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    if (!p.IsSequence() || p.size() != 2) zr.fail(p, "polygon point " + std::to_string(i + 1) + " must be [x, y]");
    z.polygon.emplace_back(zr.r.real(p[0], zr.prefix + "polygon"), zr.r.real(p[1], zr.prefix + "polygon"));
  }
  // Strictly convex and simple: every turn the same way, and the turns add up to one full circle.
  const std::size_t m = z.polygon.size();
  double sign = 0, turning = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d e1 = z.polygon[(i + 1) % m] - z.polygon[i];
    const Eigen::Vector2d e2 = z.polygon[(i + 2) % m] - z.polygon[(i + 1) % m];
    if (e1.norm() == 0) zr.fail(n[i], "polygon repeats point " + std::to_string(i + 1));
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    const double scale = e1.norm() * e2.norm();
    const std::string at = "vertex " + std::to_string((i + 1) % m + 1);
    if (std::abs(cross) <= 1e-12 * scale) zr.fail(n[(i + 1) % m], "polygon is not strictly convex (straight or folded at " + at + ")");
    if (sign == 0) sign = cross > 0 ? 1 : -1;
    if (cross * sign < 0) zr.fail(n[(i + 1) % m], "polygon is not convex (turns the other way at " + at + ")");
    turning += std::atan2(cross, e1.dot(e2));
  }
  if (std::abs(std::abs(turning) - 2 * M_PI) > 1e-6) zr.fail(n, "polygon is not convex (it crosses itself)");
}

Eigen::Quaterniond parse_orientation(const ZoneReader& zr, const YAML::Node& zn) {
  if (zn["orientation"] && zn["rpy"]) zr.fail(zn["rpy"], "give orientation or rpy, not both");
  if (const YAML::Node o = zn["orientation"]) {
    if (!o.IsSequence() || o.size() != 4) zr.fail(o, "orientation must be [qx, qy, qz, qw]");
    Eigen::Quaterniond q(zr.r.real(o[3], zr.prefix + "orientation"), zr.r.real(o[0], zr.prefix + "orientation"),
                         zr.r.real(o[1], zr.prefix + "orientation"), zr.r.real(o[2], zr.prefix + "orientation"));
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > 1e-3) zr.fail(o, "orientation is not a unit quaternion (norm " + std::to_string(norm) + ")");
    if (std::abs(norm - 1.0) > 1e-12) q.normalize();
    return q;
  }
  if (const YAML::Node r = zn["rpy"]) {
    const Eigen::Vector3d a = zr.r.vec3(r, zr.prefix + "rpy");
    return Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX());
  }
  return Eigen::Quaterniond::Identity();
}

Zone parse_zone(const YamlReader& r, const YAML::Node& zn, std::size_t index, const std::string& set_frame) {
  const std::string idx = "zone " + std::to_string(index + 1);
  if (!zn.IsMap()) r.fail(zn, idx + ": must be a mapping");
  Zone z;
  z.name = r.str(r.required(zn, "name", idx), idx + ": name");
  static const std::regex name_re("[A-Za-z0-9_.\\-]+");
  if (!std::regex_match(z.name, name_re)) r.fail(zn["name"], idx + ": name '" + z.name + "' may hold only letters, digits, _ . -");
  ZoneReader zr{r, "zone '" + z.name + "': "};
  z.kind = parse_kind(zr, r.required(zn, "kind", "zone '" + z.name + "'"));
  z.shape = parse_shape(zr, r.required(zn, "shape", "zone '" + z.name + "'"));
  r.only_keys(zn, allowed_for(z.shape), "zone '" + z.name + "'");
  if (const YAML::Node f = zn["frame"]) {
    z.frame = r.str(f, zr.prefix + "frame");
    if (z.frame != set_frame) zr.fail(f, "frame '" + z.frame + "' differs from the file's frame '" + set_frame + "'");
  }
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  if (const YAML::Node p = zn["position"]) pos = r.vec3(p, zr.prefix + "position");
  z.pose = Eigen::Translation3d(pos) * parse_orientation(zr, zn);
  switch (z.shape) {
    case Zone::Shape::Box: {
      const YAML::Node s = r.required(zn, "size", "zone '" + z.name + "'");
      z.size = r.vec3(s, zr.prefix + "size");
      if (!(z.size.minCoeff() > 0)) zr.fail(s, "size must be > 0 on every axis");
      break;
    }
    case Zone::Shape::Cylinder: z.size = {zr.positive(zn, "radius"), zr.positive(zn, "height"), 0}; break;
    case Zone::Shape::Sphere: z.size = {zr.positive(zn, "radius"), 0, 0}; break;
    case Zone::Shape::Prism: {
      parse_polygon(zr, r.required(zn, "polygon", "zone '" + z.name + "'"), z);
      z.z_min = zr.number(zn, "z_min");
      z.z_max = zr.number(zn, "z_max");
      if (!(z.z_max > z.z_min)) zr.fail(zn["z_max"], "z_max must be above z_min");
      break;
    }
    case Zone::Shape::HalfSpace: {
      const YAML::Node nn = r.required(zn, "normal", "zone '" + z.name + "'");
      Eigen::Vector3d n = r.vec3(nn, zr.prefix + "normal");
      double off = zr.number(zn, "offset");
      const double len = n.norm();
      if (!(len > 1e-9)) zr.fail(nn, "normal must not be zero");
      if (std::abs(len - 1.0) > 1e-12) { n /= len; off /= len; }
      z.normal = n;
      z.offset = off;
      break;
    }
  }
  if (const YAML::Node s = zn["speed_limit"]) {
    if (z.kind != Zone::Kind::ReducedSpeed) zr.fail(s, "speed_limit is only for kind reduced_speed");
    z.speed_limit = r.real(s, zr.prefix + "speed_limit");
    if (!(z.speed_limit > 0)) zr.fail(s, "speed_limit must be > 0 m/s");
  } else if (z.kind == Zone::Kind::ReducedSpeed) {
    zr.fail(zn, "kind reduced_speed needs speed_limit (m/s)");
  }
  if (const YAML::Node a = zn["attributes"]) {
    if (!a.IsMap()) zr.fail(a, "attributes must be a mapping of strings");
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!it->second.IsScalar()) zr.fail(it->second, "attribute '" + it->first.Scalar() + "' must be a scalar");
      z.attributes[it->first.Scalar()] = it->second.Scalar();
    }
  }
  return z;
}

ZoneSet parse_root(const YamlReader& r, const YAML::Node& root, const std::optional<std::string>& robot_base) {
  r.only_keys(root, {"frame", "zones"}, "zone file");
  ZoneSet set;
  set.frame = kit::file_frame(r, root, robot_base, "zone file");
  const YAML::Node list = r.required(root, "zones", "zone file");
  if (!list.IsSequence()) r.fail(list, "zones must be a list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Zone z = parse_zone(r, list[i], i, set.frame);
    if (!names.insert(z.name).second) r.fail(list[i]["name"], "zone '" + z.name + "': name used twice");
    set.zones.push_back(std::move(z));
  }
  return set;
}

}  // namespace

ZoneSet read_zones(const std::string& path, const std::optional<std::string>& robot_base) {
  YamlReader r{path};
  return parse_root(r, r.load(), robot_base);
}

ZoneSet parse_zones(const std::string& text, const std::string& file_name,
                    const std::optional<std::string>& robot_base) {
  YamlReader r{file_name};
  YAML::Node root;
  r.check_budget(text);
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(file_name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return parse_root(r, root, robot_base);
}

}  // namespace cellmap::zones
