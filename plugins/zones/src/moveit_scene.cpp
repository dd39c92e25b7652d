#include "moveit_scene.hpp"

#include <fmt/format.h>

#include <sstream>

#include "cellmap/error.hpp"

namespace cellmap::zones {
namespace {

SceneShape prism_mesh(const Zone& z) {
  SceneShape s;
  s.type = "mesh";
  std::vector<Eigen::Vector2d> poly = z.polygon;
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (area < 0) std::reverse(poly.begin(), poly.end());  // counter-clockwise, so the faces point outwards
  const unsigned n = unsigned(poly.size());
  for (const auto& p : poly) s.vertices.emplace_back(p.x(), p.y(), z.z_min);
  for (const auto& p : poly) s.vertices.emplace_back(p.x(), p.y(), z.z_max);
  for (unsigned i = 1; i + 1 < n; ++i) {
    s.triangles.push_back({0, i + 1, i});          // bottom, facing -z
    s.triangles.push_back({n, n + i, n + i + 1});  // top, facing +z
  }
  for (unsigned i = 0; i < n; ++i) {
    const unsigned j = (i + 1) % n;
    s.triangles.push_back({i, j, n + j});
    s.triangles.push_back({i, n + j, n + i});
  }
  return s;
}

}  // namespace

Scene scene_from_zones(const ZoneSet& zones, const std::string& name, const ExportOptions& opt) {
  Scene scene;
  scene.name = name;
  for (const Zone& z : zones.zones) {
    if (z.kind != Zone::Kind::KeepOut) continue;
    SceneObject o;
    o.id = z.name;
    o.pose = z.pose;
    SceneShape s;
    switch (z.shape) {
      case Zone::Shape::Box: s.type = "box"; s.dims = {z.size.x(), z.size.y(), z.size.z()}; break;
      case Zone::Shape::Cylinder: s.type = "cylinder"; s.dims = {z.size.x(), z.size.y()}; break;
      case Zone::Shape::Sphere: s.type = "sphere"; s.dims = {z.size.x()}; break;
      case Zone::Shape::Prism: s = prism_mesh(z); break;
      case Zone::Shape::HalfSpace: {
        // The box's +z face on the plane n . p = offset, the box inside the half-space.
        s.type = "box";
        s.dims = {opt.half_space_size, opt.half_space_size, opt.half_space_thickness};
        const Eigen::Vector3d n = z.normal.normalized();
        s.pose = Eigen::Translation3d(n * (z.offset - opt.half_space_thickness / 2)) *
                 Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n);
        break;
      }
    }
    o.shapes.push_back(std::move(s));
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

namespace {

void write_pose(std::ostringstream& o, const Eigen::Isometry3d& p) {
  const Eigen::Quaterniond q(p.linear());
  o << fmt::format("{} {} {}\n{} {} {} {}\n", p.translation().x(), p.translation().y(), p.translation().z(), q.x(),
                   q.y(), q.z(), q.w());
}

}  // namespace

std::string scene_to_text(const Scene& scene) {
  std::ostringstream o;
  o << scene.name << "\n";
  for (const SceneObject& obj : scene.objects) {
    o << "* " << obj.id << "\n";
    write_pose(o, obj.pose);
    o << obj.shapes.size() << "\n";
    for (const SceneShape& s : obj.shapes) {
      o << s.type << "\n";
      if (s.type == "mesh") {
        o << s.vertices.size() << " " << s.triangles.size() << "\n";
        for (const auto& v : s.vertices) o << fmt::format("{} {} {}\n", v.x(), v.y(), v.z());
        for (const auto& t : s.triangles) o << t[0] << " " << t[1] << " " << t[2] << "\n";
      } else {
        for (std::size_t i = 0; i < s.dims.size(); ++i) o << (i ? " " : "") << fmt::format("{}", s.dims[i]);
        o << "\n";
      }
      write_pose(o, s.pose);
      o << fmt::format("{} {} {} {}\n", s.color[0], s.color[1], s.color[2], s.color[3]);
    }
    o << "0\n";  // subframes
  }
  o << ".\n";
  return o.str();
}

namespace {

// Whitespace-separated tokens with their line numbers, as MoveIt's stream extraction sees them.
class Tokens {
 public:
  Tokens(const std::string& text, std::string file) : file_(std::move(file)) {
    std::istringstream in(text);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) lines_.push_back(line), ++n;
  }
  [[noreturn]] void fail(const std::string& m) const { throw Error(file_ + ":" + std::to_string(line_ + 1) + ": " + m); }
  std::string rest_of_line() {  // the remainder of the current line, trimmed
    std::string s = lines_.at(line_).substr(col_);
    next_line();
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
  }
  std::string word(const std::string& what) {
    while (line_ < lines_.size()) {
      const std::string& l = lines_[line_];
      while (col_ < l.size() && std::isspace(static_cast<unsigned char>(l[col_]))) ++col_;
      if (col_ < l.size()) {
        std::size_t e = col_;
        while (e < l.size() && !std::isspace(static_cast<unsigned char>(l[e]))) ++e;
        std::string w = l.substr(col_, e - col_);
        col_ = e;
        return w;
      }
      next_line();
    }
    line_ = lines_.empty() ? 0 : lines_.size() - 1;
    fail("unexpected end of file, expected " + what);
  }
  double real(const std::string& what) {
    const std::string w = word(what);
    try {
      std::size_t used = 0;
      double v = std::stod(w, &used);
      if (used == w.size() && std::isfinite(v)) return v;
    } catch (...) {
    }
    fail("expected " + what + ", got '" + w + "'");
  }
  unsigned count(const std::string& what) {
    const std::string w = word(what);
    if (w.empty() || w.find_first_not_of("0123456789") != std::string::npos) fail("expected " + what + ", got '" + w + "'");
    return unsigned(std::stoul(w));
  }
  Eigen::Isometry3d pose(const std::string& what) {
    const double x = real(what + " x"), y = real(what + " y"), z = real(what + " z");
    const double qx = real(what + " qx"), qy = real(what + " qy"), qz = real(what + " qz"), qw = real(what + " qw");
    Eigen::Quaterniond q(qw, qx, qy, qz);
    if (std::abs(q.norm() - 1.0) > 1e-3) fail(what + " orientation is not a unit quaternion");
    return Eigen::Translation3d(x, y, z) * q.normalized();
  }

 private:
  void next_line() { ++line_; col_ = 0; }
  std::string file_;
  std::vector<std::string> lines_;
  std::size_t line_ = 0, col_ = 0;
};

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file_name) {
  Tokens t(text, file_name);
  Scene scene;
  scene.name = t.rest_of_line();
  while (true) {
    const std::string marker = t.word("'*' or '.'");
    if (marker == ".") return scene;
    if (marker != "*") t.fail("unknown marker '" + marker + "' (expected '*' or '.')");
    SceneObject o;
    o.id = t.rest_of_line();
    if (o.id.empty()) t.fail("object without an id");
    o.pose = t.pose("object pose");
    const unsigned n = t.count("shape count");
    for (unsigned i = 0; i < n; ++i) {
      SceneShape s;
      s.type = t.word("shape type");
      if (s.type == "box") s.dims = {t.real("box x"), t.real("box y"), t.real("box z")};
      else if (s.type == "cylinder") s.dims = {t.real("cylinder radius"), t.real("cylinder length")};
      else if (s.type == "sphere") s.dims = {t.real("sphere radius")};
      else if (s.type == "mesh") {
        const unsigned nv = t.count("vertex count"), nt = t.count("triangle count");
        for (unsigned v = 0; v < nv; ++v) {
          // One statement per number: argument evaluation order is unspecified.
          const double x = t.real("vertex x"), y = t.real("vertex y"), z = t.real("vertex z");
          s.vertices.emplace_back(x, y, z);
        }
        for (unsigned k = 0; k < nt; ++k) {
          std::array<unsigned, 3> tri{t.count("vertex index"), t.count("vertex index"), t.count("vertex index")};
          for (unsigned idx : tri)
            if (idx >= nv) t.fail("triangle vertex " + std::to_string(idx) + " out of range (" + std::to_string(nv) + " vertices)");
          s.triangles.push_back(tri);
        }
      } else {
        t.fail("unknown shape '" + s.type + "' (expected box, cylinder, sphere or mesh)");
      }
      s.pose = t.pose("shape pose");
      for (float& c : s.color) c = float(t.real("colour"));
      o.shapes.push_back(std::move(s));
    }
    const unsigned subframes = t.count("subframe count");
    for (unsigned i = 0; i < subframes; ++i) {
      t.word("subframe name");
      t.pose("subframe pose");
    }
    scene.objects.push_back(std::move(o));
  }
}

}  // namespace cellmap::zones
