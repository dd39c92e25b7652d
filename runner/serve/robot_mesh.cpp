#include "robot_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <unordered_map>

namespace cellmap::serve {

namespace {

constexpr int kRound = 32;  // segments round a cylinder or a sphere

struct Out {
  std::vector<Triangle>& tris;
  Eigen::Isometry3f to_base;
  void add(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
    tris.push_back({to_base * a, to_base * b, to_base * c});
  }
  void quad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, const Eigen::Vector3f& d) {
    add(a, b, c);
    add(a, c, d);
  }
};

// Corners counter-clockwise seen from outside, so that the normals the page computes from them point out.
void box(Out& o, const Eigen::Vector3d& size) {
  const Eigen::Vector3f h = (size / 2).cast<float>();
  auto p = [&](int x, int y, int z) { return Eigen::Vector3f(x ? h.x() : -h.x(), y ? h.y() : -h.y(), z ? h.z() : -h.z()); };
  o.quad(p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0));  // -z
  o.quad(p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1));  // +z
  o.quad(p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1));  // -y
  o.quad(p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0));  // +y
  o.quad(p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0));  // -x
  o.quad(p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1));  // +x
}

// URDF's cylinder: along z, centred on the origin.
void cylinder(Out& o, float r, float length) {
  const float h = length / 2;
  const Eigen::Vector3f top(0, 0, h), bottom(0, 0, -h);
  for (int i = 0; i < kRound; ++i) {
    const float a0 = 2 * float(M_PI) * i / kRound, a1 = 2 * float(M_PI) * (i + 1) / kRound;
    const Eigen::Vector3f p0(r * std::cos(a0), r * std::sin(a0), 0), p1(r * std::cos(a1), r * std::sin(a1), 0);
    o.quad(p0 + bottom, p1 + bottom, p1 + top, p0 + top);
    o.add(top, p0 + top, p1 + top);
    o.add(bottom, p1 + bottom, p0 + bottom);
  }
}

void sphere(Out& o, float r) {
  const int rings = kRound / 2;
  auto p = [&](int ring, int i) {
    const float th = float(M_PI) * ring / rings, ph = 2 * float(M_PI) * i / kRound;
    return Eigen::Vector3f(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
  };
  for (int ring = 0; ring < rings; ++ring)
    for (int i = 0; i < kRound; ++i) {
      if (ring > 0) o.add(p(ring, i), p(ring + 1, i), p(ring, i + 1));
      if (ring + 1 < rings) o.add(p(ring, i + 1), p(ring + 1, i), p(ring + 1, i + 1));
    }
}

struct CellHash {
  std::size_t operator()(const Eigen::Vector3i& c) const {
    return (std::size_t(std::uint32_t(c.x())) * 73856093u) ^ (std::size_t(std::uint32_t(c.y())) * 19349663u) ^
           (std::size_t(std::uint32_t(c.z())) * 83492791u);
  }
};

// One pass of vertex clustering at cell size h.
std::vector<Triangle> cluster(const std::vector<Triangle>& tris, float h) {
  struct Mean {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int n = 0;
  };
  std::unordered_map<Eigen::Vector3i, Mean, CellHash> cells;
  auto cell = [h](const Eigen::Vector3f& v) { return Eigen::Vector3i((v / h).array().floor().cast<int>()); };
  for (const auto& t : tris)
    for (const auto& v : t) {
      auto& m = cells[cell(v)];
      m.sum += v;
      ++m.n;
    }
  std::vector<Triangle> out;
  for (const auto& t : tris) {
    const Eigen::Vector3i a = cell(t[0]), b = cell(t[1]), c = cell(t[2]);
    if (a == b || b == c || a == c) continue;
    auto mean = [&](const Eigen::Vector3i& k) {
      const Mean& m = cells.at(k);
      return Eigen::Vector3f(m.sum / float(m.n));
    };
    out.push_back({mean(a), mean(b), mean(c)});
  }
  return out;
}

}  // namespace

std::vector<Triangle> decimate_triangles(std::vector<Triangle> tris, std::size_t max_triangles) {
  if (tris.size() <= max_triangles) return tris;
  double area = 0;
  for (const auto& t : tris) area += 0.5 * double((t[1] - t[0]).cross(t[2] - t[0]).norm());
  // A start below the cell that would leave max_triangles of an even mesh, then 1.25 times larger each pass.
  float h = static_cast<float>(std::sqrt(area / double(std::max<std::size_t>(1, max_triangles))) / 2);
  if (!(h > 0)) return {};
  for (;;) {
    std::vector<Triangle> out = cluster(tris, h);
    if (out.size() <= max_triangles) return out;
    h *= 1.25f;
  }
}

std::vector<Triangle> robot_triangles(const RobotModel& robot, std::size_t max_triangles) {
  std::vector<Triangle> tris;
  for (const auto& link : robot.links)
    for (const auto& s : link.shapes) {
      Out o{tris, (link.pose * s.origin).cast<float>()};
      switch (s.kind) {
        case LinkShape::Kind::Box: box(o, s.size); break;
        case LinkShape::Kind::Cylinder: cylinder(o, float(s.size[0]), float(s.size[1])); break;
        case LinkShape::Kind::Sphere: sphere(o, float(s.size[0])); break;
        case LinkShape::Kind::Mesh:
          if (s.mesh)
            for (const auto& t : s.mesh->triangles) o.add(s.mesh->vertices[t[0]], s.mesh->vertices[t[1]], s.mesh->vertices[t[2]]);
          break;
      }
    }
  return decimate_triangles(std::move(tris), max_triangles);
}

}  // namespace cellmap::serve
