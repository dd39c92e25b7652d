#include "sampling.hpp"

#include <cmath>
#include <random>

namespace cellmap::robot {

namespace {
struct Sampler {
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{0.0, 1.0};
  double density;
  PointCloud& out;
  SampleStats& stats;

  std::size_t count(double area) { return static_cast<std::size_t>(std::floor(area * density + u(rng))); }

  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Isometry3d& to_base) {
    const Eigen::Vector3d cr = (b - a).cross(c - a);
    const double area = 0.5 * cr.norm();
    stats.area += area;
    if (area <= 0) return;
    const Eigen::Vector3f n = (to_base.linear() * cr.normalized()).cast<float>();
    for (std::size_t k = count(area); k > 0; --k) {
      double r1 = u(rng), r2 = u(rng);
      if (r1 + r2 > 1) { r1 = 1 - r1; r2 = 1 - r2; }
      out.points.push_back((to_base * (a + r1 * (b - a) + r2 * (c - a))).cast<float>());
      out.normals.push_back(n);
    }
  }
  // A planar face: a parallelogram at corner `o` spanned by `e1`, `e2`, normal `n`.
  void quad(const Eigen::Vector3d& o, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& n,
            const Eigen::Isometry3d& t) {
    const double area = e1.cross(e2).norm();
    stats.area += area;
    const Eigen::Vector3f nb = (t.linear() * n).cast<float>();
    for (std::size_t k = count(area); k > 0; --k) {
      out.points.push_back((t * (o + u(rng) * e1 + u(rng) * e2)).cast<float>());
      out.normals.push_back(nb);
    }
  }
  void box(const Eigen::Vector3d& size, const Eigen::Isometry3d& t) {
    const Eigen::Vector3d h = size / 2;
    for (int axis = 0; axis < 3; ++axis) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (int sgn : {-1, 1}) {
        Eigen::Vector3d o = -h, e1 = Eigen::Vector3d::Zero(), e2 = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
        o[axis] = sgn * h[axis];
        e1[a1] = size[a1];
        e2[a2] = size[a2];
        n[axis] = sgn;
        quad(o, e1, e2, n, t);
      }
    }
  }
  void cylinder(double r, double len, const Eigen::Isometry3d& t) {
    const double side = 2 * M_PI * r * len, cap = M_PI * r * r;
    stats.area += side + 2 * cap;
    for (std::size_t k = count(side); k > 0; --k) {
      const double phi = 2 * M_PI * u(rng);
      const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0);
      out.points.push_back((t * (r * n + Eigen::Vector3d(0, 0, (u(rng) - 0.5) * len))).cast<float>());
      out.normals.push_back((t.linear() * n).cast<float>());
    }
    for (int sgn : {-1, 1})
      for (std::size_t k = count(cap); k > 0; --k) {
        const double rho = r * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
        const Eigen::Vector3d p(rho * std::cos(phi), rho * std::sin(phi), sgn * len / 2);
        out.points.push_back((t * p).cast<float>());
        out.normals.push_back((t.linear() * Eigen::Vector3d(0, 0, sgn)).cast<float>());
      }
  }
  void sphere(double r, const Eigen::Isometry3d& t) {
    const double area = 4 * M_PI * r * r;
    stats.area += area;
    for (std::size_t k = count(area); k > 0; --k) {
      const double z = 2 * u(rng) - 1, phi = 2 * M_PI * u(rng), s = std::sqrt(std::max(0.0, 1 - z * z));
      const Eigen::Vector3d n(s * std::cos(phi), s * std::sin(phi), z);
      out.points.push_back((t * (r * n)).cast<float>());
      out.normals.push_back((t.linear() * n).cast<float>());
    }
  }
};
}  // namespace

std::shared_ptr<PointCloud> sample_robot(const RobotModel& robot, double density, std::uint64_t seed,
                                         SampleStats* stats_out) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->frame = robot.base_frame;
  SampleStats stats;
  Sampler s{std::mt19937_64(seed), {}, density, *cloud, stats};
  for (const auto& link : robot.links)
    for (const auto& shape : link.shapes) {
      ++stats.shapes;
      const Eigen::Isometry3d t = link.pose * shape.origin;
      switch (shape.kind) {
        case LinkShape::Kind::Box: s.box(shape.size, t); break;
        case LinkShape::Kind::Cylinder: s.cylinder(shape.size[0], shape.size[1], t); break;
        case LinkShape::Kind::Sphere: s.sphere(shape.size[0], t); break;
        case LinkShape::Kind::Mesh: {
          const auto& m = *shape.mesh;
          stats.triangles += m.triangles.size();
          for (const auto& tri : m.triangles)
            s.triangle(m.vertices[tri[0]].cast<double>(), m.vertices[tri[1]].cast<double>(),
                       m.vertices[tri[2]].cast<double>(), t);
          break;
        }
      }
    }
  if (stats_out) *stats_out = stats;
  return cloud;
}

}  // namespace cellmap::robot
