#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace cellmap::eval {

// Distance from every point of `compared` to its nearest neighbour in `reference` (CloudCompare's C2C without a
// local model), in metres.
std::vector<float> nearest_distances(const std::vector<Eigen::Vector3f>& compared,
                                     const std::vector<Eigen::Vector3f>& reference, int threads,
                                     double max_distance = 0);

struct DistanceStats {
  std::size_t count = 0;     // distances used (inside the overlap)
  std::size_t excluded = 0;  // beyond the overlap distance
  double mean = 0, rms = 0, std = 0, max = 0;
  std::vector<double> percentiles;  // at kPercentiles
  std::vector<double> histogram;    // counts per bin
  double bin_width = 0;
};
inline const std::vector<double> kPercentiles = {10, 25, 50, 75, 90, 95, 99};

// Statistics of the distances not above `max_distance` (<= 0: all). Percentiles interpolate linearly between
// order statistics (R's type 7). The histogram spans [0, histogram_max) in `bins` bins (histogram_max <= 0: the
// overlap distance, or the largest distance); a distance at or above it falls in the last bin.
DistanceStats summarize(std::vector<float> distances, double max_distance, int bins, double histogram_max);

void write_histogram_csv(const std::filesystem::path& file, const DistanceStats& ab, const DistanceStats& ba);

}  // namespace cellmap::eval
