#include "robot_inside.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "cellmap/kit/robot_volume.hpp"

namespace cellmap::eval {

namespace {

// Skew to every axis and to each other, so a ray rarely runs along a CAD mesh's edges or faces.
const std::array<Eigen::Vector3d, 3> kDirections = {Eigen::Vector3d(1, 0.3718, 0.1932).normalized(),
                                                    Eigen::Vector3d(-0.2371, 1, 0.4417).normalized(),
                                                    Eigen::Vector3d(0.3117, -0.5291, 1).normalized()};
constexpr int kBinsAcross = 48;

std::uint32_t root(std::vector<std::uint32_t>& up, std::uint32_t x) {
  while (up[x] != x) x = up[x] = up[up[x]];
  return x;
}

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

RobotInsideOracle::Solid RobotInsideOracle::mesh_solid(const LinkShape& shape, Solid s) {
  // Weld by position: assimp keeps a vertex per normal and per sub-mesh, which would split every part.
  std::map<std::array<float, 3>, std::uint32_t> index;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::uint32_t> welded(shape.mesh->vertices.size());
  for (std::size_t i = 0; i < welded.size(); ++i) {
    const Eigen::Vector3f& v = shape.mesh->vertices[i];
    const auto it = index.emplace(std::array<float, 3>{v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(vertices.size()));
    if (it.second) vertices.push_back(v.cast<double>());
    welded[i] = it.first->second;
    s.box.extend(vertices[welded[i]]);
  }
  std::vector<std::uint32_t> up(vertices.size());
  std::iota(up.begin(), up.end(), 0u);
  for (const auto& t : shape.mesh->triangles) {
    s.triangles.push_back({welded[t[0]], welded[t[1]], welded[t[2]]});
    up[root(up, welded[t[1]])] = root(up, welded[t[0]]);
    up[root(up, welded[t[2]])] = root(up, welded[t[0]]);
  }
  std::map<std::uint32_t, std::uint32_t> part_of_root;
  for (const auto& t : s.triangles)
    s.part.push_back(part_of_root.emplace(root(up, t[0]), static_cast<std::uint32_t>(part_of_root.size())).first->second);
  s.parts = static_cast<std::uint32_t>(part_of_root.size());

  for (int k = 0; k < 3; ++k) {
    Rays& r = s.rays[k];
    r.dir = kDirections[k];
    r.u = r.dir.unitOrthogonal();
    r.v = r.dir.cross(r.u);
    double u1 = -1e300, v1 = -1e300;
    r.u0 = r.v0 = 1e300;
    for (const auto& v : vertices) {
      r.projected.emplace_back(r.u.dot(v), r.v.dot(v), r.dir.dot(v));
      r.u0 = std::min(r.u0, r.projected.back().x()), u1 = std::max(u1, r.projected.back().x());
      r.v0 = std::min(r.v0, r.projected.back().y()), v1 = std::max(v1, r.projected.back().y());
    }
    if (vertices.empty()) continue;
    r.cell = std::max({u1 - r.u0, v1 - r.v0, 1e-9}) / kBinsAcross;
    r.nu = static_cast<int>((u1 - r.u0) / r.cell) + 1;
    r.nv = static_cast<int>((v1 - r.v0) / r.cell) + 1;
    r.bins.assign(static_cast<std::size_t>(r.nu) * r.nv, {});
    for (std::uint32_t t = 0; t < s.triangles.size(); ++t) {
      double lu = 1e300, hu = -1e300, lv = 1e300, hv = -1e300;
      for (const auto vi : s.triangles[t]) {
        lu = std::min(lu, r.projected[vi].x()), hu = std::max(hu, r.projected[vi].x());
        lv = std::min(lv, r.projected[vi].y()), hv = std::max(hv, r.projected[vi].y());
      }
      const int iu0 = static_cast<int>((lu - r.u0) / r.cell), iu1 = std::min(r.nu - 1, static_cast<int>((hu - r.u0) / r.cell));
      const int iv0 = static_cast<int>((lv - r.v0) / r.cell), iv1 = std::min(r.nv - 1, static_cast<int>((hv - r.v0) / r.cell));
      for (int iu = iu0; iu <= iu1; ++iu)
        for (int iv = iv0; iv <= iv1; ++iv) r.bins[static_cast<std::size_t>(iu) * r.nv + iv].push_back(t);
    }
  }
  return s;
}

RobotInsideOracle::RobotInsideOracle(const RobotModel& robot) {
  for (const auto& link : robot.links)
    for (const auto& shape : link.shapes) {
      const Eigen::Isometry3d shape_in_base = link.pose * shape.origin;
      Solid s{shape.kind, shape_in_base.inverse(), shape.size, {}, {}, {}, 0, {}};
      switch (shape.kind) {
        case LinkShape::Kind::Box: s.box = Eigen::AlignedBox3d(-shape.size / 2, shape.size / 2); break;
        case LinkShape::Kind::Cylinder: {
          const Eigen::Vector3d h(shape.size[0], shape.size[0], shape.size[1] / 2);
          s.box = Eigen::AlignedBox3d(-h, h);
          break;
        }
        case LinkShape::Kind::Sphere: s.box = Eigen::AlignedBox3d(-Eigen::Vector3d::Constant(shape.size[0]),
                                                                  Eigen::Vector3d::Constant(shape.size[0]));
          break;
        case LinkShape::Kind::Mesh: s = mesh_solid(shape, std::move(s)); break;
      }
      if (s.box.isEmpty()) continue;
      for (int c = 0; c < 8; ++c) bounds_.extend(shape_in_base * s.box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
      solids_.push_back(std::move(s));
    }
}

// Flips odd[part] for every triangle of that part the ray from q along r.dir crosses; returns how many parts
// end odd. A ray through a shared edge or vertex counts for no triangle or for two (strict edge tests): the
// directions are skew, so this needs an exact tie, and the vote over three rays absorbs it.
int RobotInsideOracle::crossings_parity(const Solid& s, const Rays& r, const Eigen::Vector3d& q,
                                        std::vector<std::uint8_t>& odd) {
  std::fill(odd.begin(), odd.end(), 0);
  const double qu = r.u.dot(q), qv = r.v.dot(q), qd = r.dir.dot(q);
  const int iu = static_cast<int>(std::floor((qu - r.u0) / r.cell)), iv = static_cast<int>(std::floor((qv - r.v0) / r.cell));
  if (iu < 0 || iv < 0 || iu >= r.nu || iv >= r.nv) return 0;
  int count = 0;
  for (const auto t : r.bins[static_cast<std::size_t>(iu) * r.nv + iv]) {
    const Eigen::Vector3d& a = r.projected[s.triangles[t][0]];
    const Eigen::Vector3d& b = r.projected[s.triangles[t][1]];
    const Eigen::Vector3d& c = r.projected[s.triangles[t][2]];
    const double wc = cross2(b.x() - a.x(), b.y() - a.y(), qu - a.x(), qv - a.y());
    const double wa = cross2(c.x() - b.x(), c.y() - b.y(), qu - b.x(), qv - b.y());
    const double wb = cross2(a.x() - c.x(), a.y() - c.y(), qu - c.x(), qv - c.y());
    if (!((wa > 0 && wb > 0 && wc > 0) || (wa < 0 && wb < 0 && wc < 0))) continue;
    const double depth = (wa * a.z() + wb * b.z() + wc * c.z()) / (wa + wb + wc);
    if (depth <= qd) continue;
    odd[s.part[t]] ^= 1;
    count += odd[s.part[t]] ? 1 : -1;
  }
  return count;
}

bool RobotInsideOracle::solid_holds(const Solid& s, const Eigen::Vector3d& p_base) const {
  const Eigen::Vector3d q = s.base_to_shape * p_base;
  if (!s.box.contains(q)) return false;
  switch (s.kind) {
    case LinkShape::Kind::Box: return true;  // the box is the shape
    case LinkShape::Kind::Cylinder: return q.x() * q.x() + q.y() * q.y() <= s.size[0] * s.size[0];
    case LinkShape::Kind::Sphere: return q.squaredNorm() <= s.size[0] * s.size[0];
    case LinkShape::Kind::Mesh: break;
  }
  std::vector<std::uint8_t> odd(s.parts), votes(s.parts, 0);
  for (const auto& r : s.rays) {
    if (crossings_parity(s, r, q, odd) == 0) continue;
    for (std::uint32_t p = 0; p < s.parts; ++p)
      if (odd[p] && ++votes[p] >= 2) return true;
  }
  return false;
}

bool RobotInsideOracle::inside(const Eigen::Vector3d& p_base) const {
  if (!bounds_.contains(p_base)) return false;
  for (const auto& s : solids_)
    if (solid_holds(s, p_base)) return true;
  return false;
}

namespace {

// The low corners of the map's occupied voxels (finest resolution, pruned leaves split) that meet `box`: those
// whose centre lies in it grown by half a voxel. Only the inside test is this file's own; the walk is the kit's.
std::vector<Eigen::Vector3d> occupied_corners(const octomap::OcTree& tree, Eigen::AlignedBox3d box) {
  const double res = tree.getResolution();
  box.min().array() -= res / 2;
  box.max().array() += res / 2;
  std::vector<Eigen::Vector3d> corners;
  kit::for_each_occupied_voxel(tree, box, [&](const Eigen::Vector3d& c) { corners.push_back(c.array() - res / 2); });
  return corners;
}

// Whether one of the voxel's samples³ cell-centred points satisfies `hit`.
template <class Hit>
bool any_sample(const Eigen::Vector3d& corner, double res, int n, Hit&& hit) {
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int d = 0; d < n; ++d)
        if (hit(corner + res / n * Eigen::Vector3d(a + 0.5, b + 0.5, d + 0.5))) return true;
  return false;
}

}  // namespace

std::size_t voxels_inside_robot(const octomap::OcTree& tree, const RobotInsideOracle& robot, int samples) {
  const Eigen::AlignedBox3d& box = robot.bounds();
  if (box.isEmpty()) return 0;
  const double res = tree.getResolution();
  const int n = std::max(1, samples);
  const auto corners = occupied_corners(tree, box);
  std::size_t count = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : count)
  for (long v = 0; v < static_cast<long>(corners.size()); ++v)
    count += any_sample(corners[v], res, n, [&](const Eigen::Vector3d& p) { return robot.inside(p); }) ? 1 : 0;
  return count;
}

std::size_t voxels_near_robot(const octomap::OcTree& tree, const RobotInsideOracle& robot,
                              const Eigen::AlignedBox3d& arm, const std::vector<GtObject>& objects, double margin,
                              double object_margin, int samples) {
  Eigen::AlignedBox3d box = arm;
  if (box.isEmpty()) return 0;
  box.min().array() -= margin;
  box.max().array() += margin;
  const double res = tree.getResolution();
  const int n = std::max(1, samples);
  const auto corners = occupied_corners(tree, box);
  std::size_t count = 0;
#pragma omp parallel for schedule(dynamic, 16) reduction(+ : count)
  for (long v = 0; v < static_cast<long>(corners.size()); ++v) {
    const Eigen::Vector3d centre = corners[v].array() + res / 2;
    if (!box.contains(centre)) continue;
    if (any_sample(corners[v], res, n, [&](const Eigen::Vector3d& p) { return robot.inside(p); })) continue;
    // A voxel this near an object is the object's, as the planner's leaf and the padding quantise it.
    bool of_object = false;
    for (const auto& o : objects)
      for (const auto& s : o.solids)
        of_object = of_object || distance(s, centre) <= object_margin + res * std::sqrt(3.0) / 2;
    count += of_object ? 0 : 1;
  }
  return count;
}

}  // namespace cellmap::eval
