#include "cloud_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "cellmap/error.hpp"
#include "cellmap/kit/kdtree.hpp"

namespace cellmap::eval {

std::vector<float> nearest_distances(const std::vector<Eigen::Vector3f>& compared,
                                     const std::vector<Eigen::Vector3f>& reference, int threads,
                                     double max_distance) {
  if (reference.empty()) throw Error("k-d tree: the reference cloud is empty");
  const kit::KdTree tree(reference);
  // Points outside the overlap are dropped anyway: bounding the search makes them cheap instead of the dearest.
  const float bound = max_distance > 0 ? static_cast<float>(max_distance * max_distance * 1.0001)
                                       : std::numeric_limits<float>::max();
  std::vector<float> d(compared.size());
  // Queries in a spatially coherent order (the tree's own) would be faster still, but compared clouds from a
  // scanner or a voxel grid are already mostly coherent.
#pragma omp parallel for schedule(dynamic, 4096) num_threads(std::max(1, threads))
  for (long i = 0; i < static_cast<long>(compared.size()); ++i) d[i] = std::sqrt(tree.nearest(compared[i], bound).dist2);
  return d;
}

DistanceStats summarize(std::vector<float> d, double max_distance, int bins, double histogram_max) {
  DistanceStats s;
  const std::size_t all = d.size();
  if (max_distance > 0)
    d.erase(std::remove_if(d.begin(), d.end(), [&](float x) { return x > max_distance; }), d.end());
  s.count = d.size();
  s.excluded = all - d.size();
  if (d.empty()) throw Error("cloud distance: no point lies within the overlap distance of the other cloud");
  std::sort(d.begin(), d.end());
  double sum = 0, sq = 0;
  for (float x : d) {
    sum += x;
    sq += double(x) * x;
  }
  s.mean = sum / d.size();
  s.rms = std::sqrt(sq / d.size());
  s.std = std::sqrt(std::max(0.0, sq / d.size() - s.mean * s.mean));
  s.max = d.back();
  for (double p : kPercentiles) {
    const double h = (d.size() - 1) * p / 100.0;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, d.size() - 1);
    s.percentiles.push_back(d[lo] + (h - lo) * (double(d[hi]) - d[lo]));
  }
  const double top = histogram_max > 0 ? histogram_max : (max_distance > 0 ? max_distance : std::max(s.max, 1e-9));
  s.bin_width = top / bins;
  s.histogram.assign(bins, 0.0);
  for (float x : d) s.histogram[std::min<std::size_t>(bins - 1, static_cast<std::size_t>(x / s.bin_width))] += 1;
  return s;
}

void write_histogram_csv(const std::filesystem::path& file, const DistanceStats& ab, const DistanceStats& ba) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write");
  out << "bin_min_m,bin_max_m,compared_to_reference,reference_to_compared\n";
  char buf[128];
  for (std::size_t i = 0; i < ab.histogram.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.0f,%.0f\n", i * ab.bin_width, (i + 1) * ab.bin_width, ab.histogram[i],
                  i < ba.histogram.size() ? ba.histogram[i] : 0.0);
    out << buf;
  }
  if (!out) throw Error(file.string() + ": write failed");
}

}  // namespace cellmap::eval
