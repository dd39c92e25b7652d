#include "cell_description.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "cellmap/error.hpp"
#include "cellmap/yaml_reader.hpp"

namespace cellmap::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// rpy (degrees, three values) or yaw (degrees); both at once is refused.
Eigen::Matrix3d rotation(const YamlReader& r, const YAML::Node& map, const std::string& what) {
  if (map["rpy"] && map["yaw"]) r.fail(map["yaw"], what + ": give either 'rpy' or 'yaw', not both");
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (map["rpy"]) rpy = r.reals_at(map, "rpy", what, 3, -360, 360);
  if (map["yaw"]) rpy.z() = r.real_at(map, "yaw", what, -360, 360);
  rpy *= kDeg;
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Solid box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& size) {
  Solid s;
  s.kind = Solid::Kind::Box;
  s.pose.linear() = R;
  s.pose.translation() = centre;
  s.size = size;
  return s;
}

constexpr double kBig = 100.0;

}  // namespace

CellDescription parse_cell(const std::string& text, const std::string& file) {
  const YamlReader r{file};
  const YAML::Node root = r.parse(text);
  if (!root || root.IsNull()) throw Error(file + ": the cell description is empty");
  r.only_keys(root, {"name", "floor", "walls", "tables", "objects", "robot"}, "cell");
  CellDescription cell;
  cell.file = file;
  cell.name = r.str_at(root, "name", "cell", std::string("cell"));
  std::set<std::string> names;
  auto add = [&](SceneObject o, const YAML::Node& at) {
    if (!names.insert(o.name).second) r.fail(at, "object name '" + o.name + "' is used twice");
    cell.objects.push_back(std::move(o));
  };

  if (!root["floor"]) r.fail(root, "cell: missing 'floor'");
  const YAML::Node fl = root["floor"];
  r.only_keys(fl, {"size", "thickness", "center"}, "floor");
  const Eigen::Vector2d fsize = r.reals_at(fl, "size", "floor", 2, 0.5, kBig);
  const double fth = r.real_at(fl, "thickness", "floor", 0.001, 1.0, 0.05);
  const Eigen::Vector2d fc = r.reals_at(fl, "center", "floor", 2, -kBig, kBig, Eigen::VectorXd(Eigen::Vector2d::Zero()));
  SceneObject floor{"floor", "floor", {box({fc.x(), fc.y(), -fth / 2}, Eigen::Matrix3d::Identity(), {fsize.x(), fsize.y(), fth})}};
  cell.floor.extend(Eigen::Vector3d(fc.x() - fsize.x() / 2, fc.y() - fsize.y() / 2, 0));
  cell.floor.extend(Eigen::Vector3d(fc.x() + fsize.x() / 2, fc.y() + fsize.y() / 2, 0));
  add(floor, fl);

  if (const YAML::Node w = root["walls"]) {
    r.only_keys(w, {"height", "thickness", "sides"}, "walls");
    const double h = r.real_at(w, "height", "walls", 0.1, 20, 2.5);
    const double t = r.real_at(w, "thickness", "walls", 0.01, 2, 0.1);
    const YAML::Node sides = w["sides"];
    if (!sides || !sides.IsSequence()) r.fail(sides ? sides : w, "walls.sides: expected a list of x_min, x_max, y_min, y_max");
    const auto& lo = cell.floor.min;
    const auto& hi = cell.floor.max;
    for (const auto& s : sides) {
      if (!s.IsScalar()) r.fail(s, "walls.sides: expected x_min, x_max, y_min or y_max");
      const auto side = s.Scalar();
      Eigen::Vector3d c, size;
      if (side == "x_min" || side == "x_max") {
        c = {side == "x_min" ? lo.x() - t / 2 : hi.x() + t / 2, (lo.y() + hi.y()) / 2, h / 2};
        size = {t, hi.y() - lo.y() + 2 * t, h};
      } else if (side == "y_min" || side == "y_max") {
        c = {(lo.x() + hi.x()) / 2, side == "y_min" ? lo.y() - t / 2 : hi.y() + t / 2, h / 2};
        size = {hi.x() - lo.x(), t, h};
      } else {
        r.fail(s, "walls.sides: unknown side '" + side + "' (expected x_min, x_max, y_min or y_max)");
      }
      add(SceneObject{"wall_" + side, "wall", {box(c, Eigen::Matrix3d::Identity(), size)}}, s);
    }
  }

  std::map<std::string, double> tops;  // object name -> height of its top face, for `on:`
  if (const YAML::Node ts = root["tables"]) {
    if (!ts.IsSequence()) r.fail(ts, "tables: expected a list");
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const YAML::Node t = ts[i];
      const std::string what = "tables[" + std::to_string(i) + "]";
      r.only_keys(t, {"name", "position", "size", "top_thickness", "leg_width", "yaw", "rpy"}, what);
      const std::string name = r.str_at(t, "name", what, "table" + (i ? std::to_string(i) : std::string()));
      const Eigen::Vector3d p = r.reals_at(t, "position", what, 3, -kBig, kBig);
      const Eigen::Vector3d sz = r.reals_at(t, "size", what, 3, 0.05, 10);
      const double top = r.real_at(t, "top_thickness", what, 0.005, sz.z(), std::min(0.04, sz.z()));
      const double leg = r.real_at(t, "leg_width", what, 0.005, std::min(sz.x(), sz.y()) / 2, std::min(0.05, std::min(sz.x(), sz.y()) / 2));
      const Eigen::Matrix3d R = rotation(r, t, what);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R;
      T.translation() = p;
      SceneObject o{name, "table", {}};
      o.parts.push_back(box(T * Eigen::Vector3d(0, 0, sz.z() - top / 2), R, {sz.x(), sz.y(), top}));
      const double lh = sz.z() - top;
      if (lh > 1e-3)
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector3d c((k & 1 ? 1 : -1) * (sz.x() / 2 - leg / 2), (k & 2 ? 1 : -1) * (sz.y() / 2 - leg / 2), lh / 2);
          o.parts.push_back(box(T * c, R, {leg, leg, lh}));
        }
      tops[name] = p.z() + sz.z();
      add(std::move(o), t);
    }
  }

  if (const YAML::Node os = root["objects"]) {
    if (!os.IsSequence()) r.fail(os, "objects: expected a list");
    for (std::size_t i = 0; i < os.size(); ++i) {
      const YAML::Node o = os[i];
      const std::string what = "objects[" + std::to_string(i) + "]";
      if (!o.IsMap()) r.fail(o, what + ": expected a mapping");
      const std::string type = r.str_at(o, "type", what);
      const std::string name = r.str_at(o, "name", what, type + std::to_string(i));
      double base_z = 0;
      if (o["on"]) {
        const std::string on = r.str_at(o, "on", what);
        auto it = tops.find(on);
        if (it == tops.end()) r.fail(o["on"], what + ".on: no table named '" + on + "' (tables come before objects)");
        base_z = it->second;
      }
      SceneObject obj{name, type, {}};
      if (type == "box" || type == "cylinder") {
        r.only_keys(o, type == "box" ? std::set<std::string>{"type", "name", "on", "position", "size", "yaw", "rpy"}
                                      : std::set<std::string>{"type", "name", "on", "position", "radius", "height", "yaw", "rpy"}, what);
        Eigen::Vector3d p = r.reals_at(o, "position", what, 3, -kBig, kBig);
        p.z() += base_z;
        const Eigen::Matrix3d R = rotation(r, o, what);
        // position is the centre of the bottom face, so objects rest on what they stand on whatever their rotation
        if (type == "box") {
          const Eigen::Vector3d sz = r.reals_at(o, "size", what, 3, 0.001, 20);
          obj.parts.push_back(box(p + R * Eigen::Vector3d(0, 0, sz.z() / 2), R, sz));
        } else {
          const double rad = r.real_at(o, "radius", what, 0.001, 10), h = r.real_at(o, "height", what, 0.001, 20);
          Solid s;
          s.kind = Solid::Kind::Cylinder;
          s.pose.linear() = R;
          s.pose.translation() = p + R * Eigen::Vector3d(0, 0, h / 2);
          s.size = {rad, h, 0};
          obj.parts.push_back(s);
        }
      } else if (type == "bar") {
        r.only_keys(o, {"type", "name", "on", "from", "to", "width"}, what);
        Eigen::Vector3d a = r.reals_at(o, "from", what, 3, -kBig, kBig), b = r.reals_at(o, "to", what, 3, -kBig, kBig);
        a.z() += base_z;
        b.z() += base_z;
        const double w = r.real_at(o, "width", what, 0.001, 1, 0.03);
        const Eigen::Vector3d axis = b - a;
        if (axis.norm() < 1e-3) r.fail(o["to"], what + ": 'from' and 'to' are the same point");
        // The bar's x axis runs from -> to; its y axis stays horizontal so the square section does not roll.
        const Eigen::Vector3d x = axis.normalized();
        Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
        if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY();
        y.normalize();
        Eigen::Matrix3d R;
        R << x, y, x.cross(y);
        obj.parts.push_back(box((a + b) / 2, R, {axis.norm(), w, w}));
      } else {
        r.fail(o["type"], what + ".type: unknown type '" + type + "' (expected box, cylinder or bar)");
      }
      add(std::move(obj), o);
    }
  }

  if (const YAML::Node rb = root["robot"]) {
    r.only_keys(rb, {"position", "yaw", "rpy", "stand"}, "robot");
    cell.has_robot = true;
    cell.robot_where = r.where(rb);
    const std::string stand = r.str_at(rb, "stand", "robot", std::string("origin"));
    if (stand != "origin" && stand != "foot")
      r.fail(rb["stand"], "robot.stand: '" + stand + "' is neither origin (the base frame's origin at the position) "
                          "nor foot (the underside of the base link and the links fixed below it there)");
    cell.robot_on_foot = stand == "foot";
    cell.cell_from_base.linear() = rotation(r, rb, "robot");
    cell.cell_from_base.translation() = r.reals_at(rb, "position", "robot", 3, -kBig, kBig);
  }
  return cell;
}

CellDescription load_cell(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open the cell description");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_cell(ss.str(), file.string());
}

}  // namespace cellmap::sim
