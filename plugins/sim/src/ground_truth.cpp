#include "ground_truth.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "cellmap/error.hpp"
#include "cellmap/yaml_reader.hpp"

namespace cellmap::sim {
namespace fs = std::filesystem;

PointCloud ground_truth_cloud(const Scene& sc, double spacing, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0xBF58476D1CE4E5B9ull + 5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<Aabb> boxes;
  for (const auto& s : sc.solids) boxes.push_back(bounds(s));
  PointCloud out;
  const double per_area = 1.0 / (spacing * spacing);
  for (std::size_t t = 0; t < sc.mesh.triangles.size(); ++t) {
    const auto& tr = sc.mesh.triangles[t];
    const Eigen::Vector3d a = sc.mesh.vertices[tr[0]].cast<double>(), b = sc.mesh.vertices[tr[1]].cast<double>(),
                          c = sc.mesh.vertices[tr[2]].cast<double>();
    const Eigen::Vector3d cr = (b - a).cross(c - a);
    const double expected = 0.5 * cr.norm() * per_area;
    const auto n = static_cast<long>(expected + uni(rng));
    const Eigen::Vector3f normal = cr.normalized().cast<float>();
    for (long k = 0; k < n; ++k) {
      double u = uni(rng), v = uni(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
      const int own = sc.triangle_solid[t];
      if (own >= 0 && sc.solids[own].kind == Solid::Kind::Cylinder) {
        // The render mesh is a prism; a scanner sees the true round side.
        const Solid& cyl = sc.solids[own];
        Eigen::Vector3d q = cyl.pose.inverse() * p;
        const bool side = std::abs((cyl.pose.linear().transpose() * cr.normalized()).z()) < 0.5;
        if (side && q.head<2>().norm() > 1e-9) {
          q.head<2>() *= cyl.size.x() / q.head<2>().norm();
          p = cyl.pose * q;
        }
      }
      bool hidden = false;
      for (std::size_t s = 0; s < sc.solids.size() && !hidden; ++s) {
        if (static_cast<int>(s) == sc.triangle_solid[t]) continue;
        if (((p.array() < boxes[s].min.array() - 2e-3) || (p.array() > boxes[s].max.array() + 2e-3)).any()) continue;
        hidden = inside(sc.solids[s], p, 1e-3);
      }
      if (hidden) continue;
      out.points.push_back(p.cast<float>());
      out.normals.push_back(normal);
    }
  }
  out.frame = "cell";
  return out;
}

ZoneSet object_zones(const Scene& sc) {
  ZoneSet z;
  z.frame = sc.base_frame;
  const Eigen::Isometry3d base_from_cell = sc.cell.cell_from_base.inverse();
  for (std::size_t s = 0; s < sc.solids.size(); ++s) {
    const auto& obj = sc.cell.objects[sc.solid_object[s]];
    Zone zone;
    zone.name = obj.name;
    zone.kind = Zone::Kind::KeepOut;
    zone.pose = base_from_cell * sc.solids[s].pose;
    if (sc.solids[s].kind == Solid::Kind::Box) {
      zone.shape = Zone::Shape::Box;
      zone.size = sc.solids[s].size;
    } else {
      zone.shape = Zone::Shape::Cylinder;
      zone.size = {sc.solids[s].size.x(), sc.solids[s].size.y(), 0};
    }
    zone.attributes["category"] = obj.category;
    int part = 0;
    for (std::size_t k = 0; k < s; ++k) part += sc.solid_object[k] == sc.solid_object[s];
    zone.attributes["part"] = std::to_string(part);
    z.zones.push_back(zone);
  }
  return z;
}

namespace {
std::ofstream open_out(const fs::path& f) {
  if (f.has_parent_path()) fs::create_directories(f.parent_path());
  std::ofstream out(f, std::ios::binary);
  if (!out) throw Error(f.string() + ": cannot write");
  return out;
}
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
std::string vec(const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return "[" + num(q.x()) + ", " + num(q.y()) + ", " + num(q.z()) + ", " + num(q.w()) + "]";
}
std::string mat(const Eigen::Matrix4d& m, const std::string& indent) {
  std::string s;
  for (int r = 0; r < 4; ++r)
    s += "\n" + indent + "- [" + num(m(r, 0)) + ", " + num(m(r, 1)) + ", " + num(m(r, 2)) + ", " + num(m(r, 3)) + "]";
  return s;
}
}  // namespace

void write_obj(const TriangleMesh& m, const fs::path& file, const std::string& header) {
  auto out = open_out(file);
  out << "# " << header << "\n";
  const bool normals = m.vertex_normals.size() == m.vertices.size();
  const std::size_t groups = std::max<std::size_t>(1, m.group_names.size());
  // Every object carries its own vertices, as the Device Portal's export does; indices stay global (OBJ rule).
  std::vector<std::vector<std::size_t>> tris(groups);
  for (std::size_t t = 0; t < m.triangles.size(); ++t) tris[m.triangle_group.empty() ? 0 : m.triangle_group[t]].push_back(t);
  std::size_t next = 1;
  char buf[128];
  for (std::size_t g = 0; g < groups; ++g) {
    if (tris[g].empty()) continue;
    out << "o " << (m.group_names.empty() ? std::string("mesh") : m.group_names[g]) << "\n";
    std::map<std::uint32_t, std::size_t> local;
    std::string faces;
    for (auto t : tris[g]) {
      std::size_t id[3];
      for (int k = 0; k < 3; ++k) {
        const auto v = m.triangles[t][k];
        auto it = local.find(v);
        if (it == local.end()) {
          it = local.emplace(v, next++).first;
          const auto& p = m.vertices[v];
          std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", p.x(), p.y(), p.z());
          out << buf;
          if (normals) {
            const auto& n = m.vertex_normals[v];
            std::snprintf(buf, sizeof buf, "vn %.6f %.6f %.6f\n", n.x(), n.y(), n.z());
            out << buf;
          }
        }
        id[k] = it->second;
      }
      if (normals)
        std::snprintf(buf, sizeof buf, "f %zu//%zu %zu//%zu %zu//%zu\n", id[0], id[0], id[1], id[1], id[2], id[2]);
      else
        std::snprintf(buf, sizeof buf, "f %zu %zu %zu\n", id[0], id[1], id[2]);
      faces += buf;
    }
    out << faces;
  }
  if (!out) throw Error(file.string() + ": write failed");
}

void write_cloud(const PointCloud& c, const fs::path& file, std::string format) {
  // A staged file has a temporary name: the caller passes the final extension.
  const auto ext = format.empty() ? file.extension().string() : format;
  const bool normals = c.has_normals();
  const int fields = normals ? 6 : 3;
  std::vector<float> data(c.size() * fields);
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (int k = 0; k < 3; ++k) data[i * fields + k] = c.points[i][k];
    if (normals)
      for (int k = 0; k < 3; ++k) data[i * fields + 3 + k] = c.normals[i][k];
  }
  auto out = open_out(file);
  if (ext == ".pcd") {
    out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z" << (normals ? " normal_x normal_y normal_z" : "")
        << "\nSIZE" << (normals ? " 4 4 4 4 4 4" : " 4 4 4") << "\nTYPE" << (normals ? " F F F F F F" : " F F F")
        << "\nCOUNT" << (normals ? " 1 1 1 1 1 1" : " 1 1 1") << "\nWIDTH " << c.size()
        << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << c.size() << "\nDATA binary\n";
  } else if (ext == ".ply") {
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << c.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "") << "end_header\n";
  } else {
    throw Error(file.string() + ": unknown cloud format '" + ext + "' (expected .pcd or .ply)");
  }
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size() * 4));
  if (!out) throw Error(file.string() + ": write failed");
}

void write_pose_yaml(const Eigen::Isometry3d& wb, const Eigen::Isometry3d& wc, const std::string& base_frame,
                     const fs::path& file) {
  auto out = open_out(file);
  out << "# The robot base (" << base_frame << ") in the HoloLens world frame (y up), as sim.cell placed it: "
      << "p_world = T p_base\nframe: world\nchild_frame: " << yaml_quoted(base_frame) << "\n"
      << "translation: " << vec(wb.translation()) << "\n"
      << "quaternion_xyzw: " << quat(wb.linear()) << "\n"
      << "matrix:" << mat(wb.matrix(), "  ") << "\n"
      << "# The cell description's frame (z up, floor at z = 0) in the world: p_world = T p_cell\n"
      << "world_from_cell:" << mat(wc.matrix(), "  ") << "\n";
}

void write_objects_yaml(const Scene& sc, const fs::path& file) {
  auto out = open_out(file);
  const Eigen::Isometry3d base_from_cell = sc.cell.cell_from_base.inverse();
  out << "# Ground-truth occupancy of every object of cell '" << sc.cell.name << "' (sim.cell), in the robot base frame.\n"
      << "# Parts are solids centred at `center`; boxes have full extents `size`, cylinders run along their local z.\n"
      << "frame: " << yaml_quoted(sc.base_frame) << "\nobjects:\n";
  for (std::size_t o = 0; o < sc.cell.objects.size(); ++o) {
    const auto& obj = sc.cell.objects[o];
    Aabb box;
    std::ostringstream parts;
    for (std::size_t s = 0; s < sc.solids.size(); ++s) {
      if (sc.solid_object[s] != static_cast<int>(o)) continue;
      Solid b = sc.solids[s];
      b.pose = base_from_cell * b.pose;
      box.extend(bounds(b));
      parts << "      - {shape: " << (b.kind == Solid::Kind::Box ? "box" : "cylinder") << ", center: " << vec(b.pose.translation())
            << ", quaternion_xyzw: " << quat(b.pose.linear());
      if (b.kind == Solid::Kind::Box) parts << ", size: " << vec(b.size) << "}\n";
      else parts << ", radius: " << num(b.size.x()) << ", height: " << num(b.size.y()) << "}\n";
    }
    out << "  - name: " << obj.name << "\n    category: " << obj.category << "\n    aabb_min: " << vec(box.min)
        << "\n    aabb_max: " << vec(box.max) << "\n    parts:\n" << parts.str();
  }
  if (!out) throw Error(file.string() + ": write failed");
}

}  // namespace cellmap::sim
