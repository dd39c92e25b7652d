#include <fmt/format.h>

#include "cellmap/error.hpp"
#include "cellmap/types/cloud.hpp"
#include "cellmap/types/mesh.hpp"
#include "cellmap/types/scans.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap {

std::size_t PointCloud::bytes() const {
  return (points.capacity() + normals.capacity()) * sizeof(Eigen::Vector3f) + colors.capacity() * 4;
}

std::string PointCloud::summary() const {
  return fmt::format("{} points{}{}", points.size(), has_normals() ? ", normals" : "",
                     has_colors() ? ", colours" : "");
}

void PointCloud::check_consistent(const std::string& what) const {
  if (!normals.empty() && normals.size() != points.size())
    throw Error(fmt::format("{}: {} normals for {} points", what, normals.size(), points.size()));
  if (!colors.empty() && colors.size() != points.size())
    throw Error(fmt::format("{}: {} colours for {} points", what, colors.size(), points.size()));
}

std::size_t TriangleMesh::bytes() const {
  return (vertices.capacity() + vertex_normals.capacity()) * sizeof(Eigen::Vector3f) +
         triangles.capacity() * sizeof(triangles[0]) + triangle_group.capacity() * 4;
}

std::string TriangleMesh::summary() const {
  return fmt::format("{} vertices, {} triangles, {} groups", vertices.size(), triangles.size(),
                     group_names.size());
}

double TriangleMesh::area() const {
  double a = 0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d p0 = vertices[t[0]].cast<double>();
    a += 0.5 * (vertices[t[1]].cast<double>() - p0).cross(vertices[t[2]].cast<double>() - p0).norm();
  }
  return a;
}

void TriangleMesh::check_consistent(const std::string& what) const {
  const auto n = vertices.size();
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (auto v : triangles[i])
      if (v >= n)
        throw Error(fmt::format("{}: triangle {} refers to vertex {} of {}", what, i, v, n));
  check_sizes(what);
}

void TriangleMesh::check_sizes(const std::string& what) const {
  const auto n = vertices.size();
  if (!vertex_normals.empty() && vertex_normals.size() != n)
    throw Error(fmt::format("{}: {} normals for {} vertices", what, vertex_normals.size(), n));
  if (!triangle_group.empty() && triangle_group.size() != triangles.size())
    throw Error(fmt::format("{}: {} group indices for {} triangles", what, triangle_group.size(),
                            triangles.size()));
}

PointSpan ScanSet::points_of(std::size_t i) const {
  if (!cloud) throw Error(fmt::format("scans: {} scans but no cloud holding their points", scans.size()));
  const std::size_t n = cloud->size();
  const Scan& s = scans.at(i);
  if (s.begin > s.end || s.end > n)
    throw Error(fmt::format("scans: scan {} covers points [{}, {}) of a cloud of {}", i, s.begin, s.end, n));
  return {cloud->points.data() + s.begin, s.end - s.begin};
}

ScanSet ScanSet::subset(const std::vector<char>& keep) const {
  if (!cloud) throw Error(fmt::format("scans: {} scans but no cloud holding their points", scans.size()));
  if (keep.size() != cloud->size())
    throw Error(fmt::format("scans: {} keep flags for {} points", keep.size(), cloud->size()));
  auto out = std::make_shared<PointCloud>();
  out->frame = cloud->frame;
  const bool normals = !cloud->normals.empty(), colors = !cloud->colors.empty();
  ScanSet r;
  r.frame = frame;
  r.disagreement = disagreement;
  r.noise = noise;
  r.range_share = range_share;
  r.scans.reserve(scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    points_of(i);  // checks the range
    Scan s{scans[i].origin, out->points.size(), 0};
    for (std::size_t k = scans[i].begin; k < scans[i].end; ++k) {
      if (!keep[k]) continue;
      out->points.push_back(cloud->points[k]);
      if (normals) out->normals.push_back(cloud->normals[k]);
      if (colors) out->colors.push_back(cloud->colors[k]);
    }
    s.end = out->points.size();
    r.scans.push_back(s);
  }
  r.cloud = std::move(out);
  return r;
}

std::size_t ScanSet::points() const {
  std::size_t n = 0;
  for (const auto& s : scans) n += s.end > s.begin ? s.end - s.begin : 0;
  return n;
}

std::size_t ScanSet::bytes() const {
  return scans.capacity() * sizeof(Scan) + (cloud ? cloud->bytes() : 0);
}

std::string ScanSet::summary() const { return fmt::format("{} scans, {} points", scans.size(), points()); }

std::string RigidTransform::summary() const {
  const Eigen::Vector3d t = transform.translation();
  const double angle = Eigen::AngleAxisd(transform.rotation()).angle() * 180.0 / M_PI;
  return fmt::format("{} -> {}: t=({:.4f}, {:.4f}, {:.4f}) m, rotation {:.3f} deg", source_frame, target_frame,
                     t.x(), t.y(), t.z(), angle);
}

Eigen::Isometry3d checked_rigid(const Eigen::Matrix4d& m, const std::string& what, double tolerance) {
  if (!m.allFinite()) throw Error(what + ": matrix has a non-finite value");
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orth = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > tolerance || std::abs(r.determinant() - 1.0) > tolerance)
    throw Error(fmt::format("{}: not a rigid transform (rotation part off orthonormal by {:.3g}, det {:.6f})",
                            what, orth, r.determinant()));
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance)
    throw Error(fmt::format("{}: last row is ({}, {}, {}, {}), expected 0 0 0 1", what, m(3, 0), m(3, 1),
                            m(3, 2), m(3, 3)));
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  // Re-orthonormalise so small float noise in a file does not accumulate downstream.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  iso.linear() = svd.matrixU() * svd.matrixV().transpose();
  iso.translation() = m.topRightCorner<3, 1>();
  return iso;
}

}  // namespace cellmap
