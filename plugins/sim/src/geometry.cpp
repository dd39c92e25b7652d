#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace cellmap::sim {

bool inside(const Solid& s, const Eigen::Vector3d& p, double tol) {
  const Eigen::Vector3d q = s.pose.inverse() * p;
  if (s.kind == Solid::Kind::Box)
    return (q.cwiseAbs().array() <= (0.5 * s.size).array() + tol).all();
  return q.head<2>().norm() <= s.size.x() + tol && std::abs(q.z()) <= 0.5 * s.size.y() + tol;
}

double signed_distance(const Solid& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = s.pose.inverse() * p;
  if (s.kind == Solid::Kind::Box) {
    const Eigen::Vector3d d = q.cwiseAbs() - 0.5 * s.size;
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
  }
  const Eigen::Vector2d d(q.head<2>().norm() - s.size.x(), std::abs(q.z()) - 0.5 * s.size.y());
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

Aabb bounds(const Solid& s) {
  Aabb b;
  Eigen::Vector3d half = s.kind == Solid::Kind::Box ? Eigen::Vector3d(0.5 * s.size)
                                                    : Eigen::Vector3d(s.size.x(), s.size.x(), 0.5 * s.size.y());
  for (int i = 0; i < 8; ++i) {
    Eigen::Vector3d c((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z());
    b.extend(s.pose * c);
  }
  return b;
}

Aabb bounds(const SceneObject& o) {
  Aabb b;
  for (const auto& s : o.parts) b.extend(bounds(s));
  return b;
}

namespace {

std::uint32_t add_vertex(TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p.cast<float>());
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

void add_tri(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t g) {
  m.triangles.push_back({a, b, c});
  m.triangle_group.push_back(g);
}

// A grid of nu x nv quads over origin + u*du + v*dv, outward normal du x dv.
void grid_face(TriangleMesh& m, const Eigen::Isometry3d& T, const Eigen::Vector3d& origin, const Eigen::Vector3d& du,
               const Eigen::Vector3d& dv, int nu, int nv, std::uint32_t g) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) add_vertex(m, T * (origin + du * (double(i) / nu) + dv * (double(j) / nv)));
  auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      add_tri(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), g);
      add_tri(m, id(i, j), id(i + 1, j + 1), id(i, j + 1), g);
    }
}

int segments(double length, double max_edge) { return std::max(1, int(std::ceil(length / max_edge - 1e-9))); }

}  // namespace

void tessellate(const Solid& s, double max_edge, TriangleMesh& m, std::uint32_t g) {
  if (m.triangle_group.size() != m.triangles.size()) m.triangle_group.resize(m.triangles.size(), 0);
  if (s.kind == Solid::Kind::Box) {
    const Eigen::Vector3d h = 0.5 * s.size;
    for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        Eigen::Vector3d o = -h;
        o[axis] = sign * h[axis];
        Eigen::Vector3d du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
        du[a] = s.size[a];
        dv[b] = s.size[b];
        if (sign < 0) std::swap(du, dv);
        const int nu = segments(du.norm(), max_edge), nv = segments(dv.norm(), max_edge);
        if (sign < 0) o[a] = -h[a], o[b] = -h[b];
        grid_face(m, s.pose, o, du, dv, nu, nv, g);
      }
    return;
  }
  const double r = s.size.x(), hh = 0.5 * s.size.y();
  const int n = std::max(12, segments(2 * M_PI * r, max_edge));
  const int rings = segments(s.size.y(), max_edge);
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (int k = 0; k <= rings; ++k)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      add_vertex(m, s.pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -hh + s.size.y() * k / rings));
    }
  auto id = [&](int i, int k) { return base + static_cast<std::uint32_t>(k * n + (i % n)); };
  for (int k = 0; k < rings; ++k)
    for (int i = 0; i < n; ++i) {
      add_tri(m, id(i, k), id(i + 1, k), id(i + 1, k + 1), g);
      add_tri(m, id(i, k), id(i + 1, k + 1), id(i, k + 1), g);
    }
  const auto bottom = add_vertex(m, s.pose * Eigen::Vector3d(0, 0, -hh));
  const auto top = add_vertex(m, s.pose * Eigen::Vector3d(0, 0, hh));
  for (int i = 0; i < n; ++i) {
    add_tri(m, bottom, id(i + 1, 0), id(i, 0), g);
    add_tri(m, top, id(i, rings), id(i + 1, rings), g);
  }
}

void append_mesh(const TriangleMesh& src, const Eigen::Isometry3d& T, TriangleMesh& out, std::uint32_t g) {
  if (out.triangle_group.size() != out.triangles.size()) out.triangle_group.resize(out.triangles.size(), 0);
  const auto base = static_cast<std::uint32_t>(out.vertices.size());
  for (const auto& v : src.vertices) out.vertices.push_back((T * v.cast<double>()).cast<float>());
  for (const auto& t : src.triangles) {
    out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    out.triangle_group.push_back(g);
  }
}

void transform_mesh(TriangleMesh& m, const Eigen::Isometry3d& T) {
  for (auto& v : m.vertices) v = (T * v.cast<double>()).cast<float>();
  const Eigen::Matrix3f R = T.linear().cast<float>();
  for (auto& n : m.vertex_normals) n = R * n;
}

}  // namespace cellmap::sim
