#pragma once
// Converts between cellmap's PointCloud and PCL's clouds, for plugins that wrap a PCL algorithm. Optional: the
// SDK itself does not link PCL; a plugin that includes this header finds PCL itself
// (find_package(PCL COMPONENTS common) and links ${PCL_LIBRARIES}), as docs/example-pcl-plugin does.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <string>

#include "cellmap/error.hpp"
#include "cellmap/types/cloud.hpp"

namespace cellmap {

// A copy of the points as pcl::PointXYZ (an unorganised cloud: width = size, height = 1, dense).
inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl_xyz(const PointCloud& c) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) (*out)[i].getVector3fMap() = c.points[i];
  out->width = static_cast<std::uint32_t>(c.size());
  out->height = 1;
  out->is_dense = true;  // cellmap clouds hold finite points only
  return out;
}

// A copy as pcl::PointNormal; throws Error naming `what` when the cloud has no normals (PCL would read zeros).
inline pcl::PointCloud<pcl::PointNormal>::Ptr to_pcl_normals(const PointCloud& c, const std::string& what = "cloud") {
  if (!c.has_normals()) throw Error(what + ": has no normals (give it normals, e.g. mapping.mesh_sampler normals: face)");
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  out->resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    (*out)[i].getVector3fMap() = c.points[i];
    (*out)[i].getNormalVector3fMap() = c.normals[i];
    (*out)[i].curvature = 0;
  }
  out->width = static_cast<std::uint32_t>(c.size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

namespace pcl_bridge {
template <typename P>
bool finite(const P& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
}  // namespace pcl_bridge

// The finite points of a PCL cloud (an organised cloud's NaN holes are left out; `dropped` counts them), in
// `frame`. Colours are not carried: PointXYZ and PointNormal have none.
inline PointCloud from_pcl(const pcl::PointCloud<pcl::PointXYZ>& in, const std::string& frame,
                           std::size_t* dropped = nullptr) {
  PointCloud out;
  out.frame = frame;
  out.points.reserve(in.size());
  for (const auto& p : in)
    if (pcl_bridge::finite(p)) out.points.push_back(p.getVector3fMap());
  if (dropped) *dropped = in.size() - out.size();
  return out;
}

inline PointCloud from_pcl(const pcl::PointCloud<pcl::PointNormal>& in, const std::string& frame,
                           std::size_t* dropped = nullptr) {
  PointCloud out;
  out.frame = frame;
  out.points.reserve(in.size());
  out.normals.reserve(in.size());
  for (const auto& p : in) {
    if (!pcl_bridge::finite(p)) continue;
    out.points.push_back(p.getVector3fMap());
    out.normals.push_back(p.getNormalVector3fMap());
  }
  if (dropped) *dropped = in.size() - out.size();
  return out;
}

}  // namespace cellmap
