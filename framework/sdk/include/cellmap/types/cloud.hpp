#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), transforms: without it cross() links to a missing symbol
#include <cstdint>
#include <vector>

#include "cellmap/data.hpp"

namespace cellmap {

// Points in metres. normals and colors are either empty or as long as points.
struct PointCloud final : Data {
  CELLMAP_DATA_TYPE("cloud")

  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> colors;  // 0x00RRGGBB
  std::string frame = "map";

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_colors() const { return !colors.empty(); }
  std::size_t bytes() const override;
  std::string summary() const override;
  // Throws Error naming `what` when normals/colors lengths disagree with points.
  void check_consistent(const std::string& what) const;
};

}  // namespace cellmap
