#include "pose_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <variant>

namespace cellmap::robot {

Eigen::Vector3d urdf_rpy(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1 - 1e-12)  // gimbal lock: roll and yaw share one axis; put it all in yaw
    return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

namespace {
// One tree both formats print: a value is a number list, a string, or nested entries.
struct Entry;
using Entries = std::vector<Entry>;
struct Entry {
  std::string key;
  std::vector<double> numbers;  // printed as a list unless scalar
  bool scalar = false;
  bool is_string = false;
  std::string text;
  Entries children;
  std::string comment;  // YAML only
};

Entry num(std::string k, double v) { Entry e{std::move(k)}; e.numbers = {v}; e.scalar = true; return e; }
Entry list(std::string k, std::vector<double> v) { Entry e{std::move(k)}; e.numbers = std::move(v); return e; }
Entry str(std::string k, std::string v) { Entry e{std::move(k)}; e.is_string = true; e.text = std::move(v); return e; }
Entry group(std::string k, Entries c, std::string comment = {}) {
  Entry e{std::move(k)};
  e.children = std::move(c);
  e.comment = std::move(comment);
  return e;
}

std::string number(double v) { return fmt::format("{:.9g}", v); }
std::string numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
  return s + "]";
}
std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

Entries transform_entries(const Eigen::Isometry3d& T) {
  const Eigen::Matrix4d m = T.matrix();
  Entry matrix{"matrix"};
  for (int r = 0; r < 4; ++r) matrix.children.push_back(list("", {m(r, 0), m(r, 1), m(r, 2), m(r, 3)}));
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d t = T.translation(), rpy = urdf_rpy(T.linear());
  return {matrix, list("position", {t.x(), t.y(), t.z()}),
          list("orientation", {q.x(), q.y(), q.z(), q.w()}), list("rpy", {rpy.x(), rpy.y(), rpy.z()})};
}

Entries record_entries(const PoseRecord& r) {
  const Eigen::Isometry3d base_from_map = r.base_in_map.inverse();
  const Eigen::Vector3d t = r.base_in_map.translation(), rpy = urdf_rpy(r.base_in_map.linear());
  Entries e = {
      group("frames", {str("map", r.map_frame), str("base", r.base_frame)}),
      group("pose", transform_entries(r.base_in_map),
            "the base in the map: p_map = matrix * p_base (robot.seed reads this back)"),
      group("map_to_base", transform_entries(base_from_map), "p_base = matrix * p_map"),
      str("urdf_origin", fmt::format("<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>", number(t.x()), number(t.y()),
                                     number(t.z()), number(rpy.x()), number(rpy.y()), number(rpy.z()))),
  };
  Entries q;
  for (const auto& [k, v] : r.quality) {
    if (const auto* d = std::get_if<double>(&v)) q.push_back(num(k, *d));
    else if (const auto* i = std::get_if<std::int64_t>(&v)) q.push_back(num(k, static_cast<double>(*i)));
    else if (const auto* s = std::get_if<std::string>(&v)) q.push_back(str(k, *s));
    else q.push_back(list(k, std::get<std::vector<double>>(v)));
  }
  if (!q.empty())
    e.push_back(group("registration", std::move(q),
                      "robot.register's figures; covariance: 6x6 row-major over (rx ry rz x y z) of map_to_base, "
                      "rotation a left rotation vector in rad, translation in m, base frame"));
  return e;
}

void yaml(const Entries& es, int indent, std::string& out) {
  const std::string pad(indent, ' ');
  for (const auto& e : es) {
    if (!e.comment.empty()) out += pad + "# " + e.comment + "\n";
    const std::string key = e.key.empty() ? pad + "- " : pad + e.key + ": ";
    if (e.is_string) out += key + quoted(e.text) + "\n";
    else if (!e.children.empty() && e.children.front().key.empty()) {  // a matrix: rows as a list
      out += pad + e.key + ":\n";
      for (const auto& row : e.children) out += pad + "  - " + numbers(row.numbers) + "\n";
    } else if (!e.children.empty()) {
      out += pad + e.key + ":\n";
      yaml(e.children, indent + 2, out);
    } else out += key + (e.scalar ? number(e.numbers[0]) : numbers(e.numbers)) + "\n";
  }
}

void json(const Entries& es, int indent, std::string& out) {
  const std::string pad(indent, ' ');
  for (std::size_t i = 0; i < es.size(); ++i) {
    const auto& e = es[i];
    out += pad + (e.key.empty() ? "" : quoted(e.key) + ": ");
    if (e.is_string) out += quoted(e.text);
    else if (!e.children.empty() && e.children.front().key.empty()) {
      out += "[";
      for (std::size_t r = 0; r < e.children.size(); ++r) out += (r ? ", " : "") + numbers(e.children[r].numbers);
      out += "]";
    } else if (!e.children.empty()) {
      out += "{\n";
      json(e.children, indent + 2, out);
      out += pad + "}";
    } else out += e.scalar ? number(e.numbers[0]) : numbers(e.numbers);
    out += i + 1 < es.size() ? ",\n" : "\n";
  }
}
}  // namespace

std::string pose_yaml(const PoseRecord& r) {
  std::string out = "# The robot's base registered in the map (cellmap robot.write_pose)\n";
  yaml(record_entries(r), 0, out);
  return out;
}

std::string pose_json(const PoseRecord& r) {
  std::string out = "{\n";
  json(record_entries(r), 2, out);
  return out + "}\n";
}

}  // namespace cellmap::robot
