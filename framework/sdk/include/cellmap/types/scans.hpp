#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "cellmap/types/cloud.hpp"

namespace cellmap {

// Scans with the sensor origin each was taken from, so free space can be carved by ray casting.
struct ScanSet final : Data {
  CELLMAP_DATA_TYPE("scans")

  struct Scan {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::shared_ptr<const PointCloud> cloud;  // in `frame`
  };
  std::vector<Scan> scans;
  std::string frame = "map";

  std::size_t points() const;
  std::size_t bytes() const override;
  std::string summary() const override;
};

}  // namespace cellmap
