#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"

namespace cellmap {

// A run of points inside a cloud, not owning them.
struct PointSpan {
  const Eigen::Vector3f* first = nullptr;
  std::size_t count = 0;

  PointSpan() = default;
  PointSpan(const Eigen::Vector3f* data, std::size_t n) : first(data), count(n) {}
  // Implicit on purpose: a whole vector of points is a span too.
  PointSpan(const std::vector<Eigen::Vector3f>& v) : first(v.data()), count(v.size()) {}  // NOLINT
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  const Eigen::Vector3f& operator[](std::size_t i) const { return first[i]; }
  const Eigen::Vector3f* begin() const { return first; }
  const Eigen::Vector3f* end() const { return first + count; }
};

// Scans with the sensor origin each was taken from, so free space can be carved by ray casting. All scans' points
// live in one cloud, scan after scan, so a fuser hands out the same points as its fused cloud without a copy.
struct ScanSet final : Data {
  CELLMAP_DATA_TYPE("scans")

  struct Scan {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    std::size_t begin = 0, end = 0;  // its points: cloud->points[begin, end)
  };
  std::shared_ptr<const PointCloud> cloud;  // in `frame`
  std::vector<Scan> scans;
  std::string frame = "map";
  // m RMS: how far the scans disagree about the surfaces they share beyond their own noise, as the fuser's
  // alignment measured it; negative: not measured. A map whose frames disagree by this much is blurred by a
  // sensor error its fuser did not model, so no fit to it can vouch for less.
  double disagreement = -1;
  // m RMS: the scans' own noise about their surfaces, measured with `disagreement` (each scan's points about its
  // own surface); negative: not measured. The disagreement read against it tells a blur from a noisy sensor.
  double noise = -1;
  // The share of that disagreement a bias of the range alone would explain (0-1; negative: not measured): a field
  // over the image cannot hold such a bias, and takes a wrong share of it. 0 when the fuser took a table of the
  // range off (mapping.depth_fuser range_table_share): the disagreement above is then what the table left.
  double range_share = -1;

  // Points of scan i; throws Error when its range is not inside the cloud.
  PointSpan points_of(std::size_t i) const;
  // The scans with only the points whose `keep` entry (one per cloud point) is non-zero, ranges renumbered;
  // normals and colours follow their points. Throws Error when `keep` is not one per point.
  ScanSet subset(const std::vector<char>& keep) const;
  std::size_t points() const;
  std::size_t bytes() const override;
  std::string summary() const override;
};

}  // namespace cellmap
