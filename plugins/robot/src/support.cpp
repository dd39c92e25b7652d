#include "support.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace cellmap::robot {

std::size_t distinct_cells(const std::vector<Eigen::Vector3d>& pts, double cell) {
  std::unordered_set<std::uint64_t> keys;
  for (const auto& p : pts) {
    const Eigen::Vector3d c = (p / cell).array().floor();
    const auto k = [](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(v) + (1 << 20)) & 0x1fffff; };
    keys.insert(k(c.x()) | (k(c.y()) << 21) | (k(c.z()) << 42));
  }
  return keys.size();
}

std::vector<Eigen::Vector3d> mount_axes(const Eigen::Isometry3d& seed, double max_tilt) {
  const Eigen::Vector3d z = seed.linear().col(2).normalized();
  if (std::abs(z.z()) < std::cos(M_PI / 4)) return {z};
  const Eigen::Vector3d g(0, 0, z.z() > 0 ? 1.0 : -1.0);
  if (std::abs(z.z()) >= std::cos(max_tilt)) return {g};
  return {g, z};
}

SupportPlane find_support(const std::vector<Eigen::Vector3f>& crop, const Eigen::Vector3d& foot_in_map,
                          const Eigen::Matrix3d& turn, const SupportOptions& opt) {
  SupportPlane sp;
  // Turned, not moved: the plane's offset and the cells' grid stay the map's, and an upright robot's search is the
  // map's own, to the bit.
  const bool turned = !turn.isIdentity(0.0);
  const Eigen::Vector3d foot = turned ? Eigen::Vector3d(turn * foot_in_map) : foot_in_map;
  std::vector<Eigen::Vector3d> near;
  const double r2 = opt.radius * opt.radius;
  for (const auto& pf : crop) {
    const Eigen::Vector3d p = turned ? Eigen::Vector3d(turn * pf.cast<double>()) : Eigen::Vector3d(pf.cast<double>());
    if ((p - foot).head<2>().squaredNorm() <= r2 && std::abs(p.z() - foot.z()) <= opt.search_height) near.push_back(p);
  }
  if (near.size() < opt.min_points) return sp;
  // The height where most points lie: the top face outnumbers the robot's walls and the clutter on it.
  const double bin = 0.005;
  const int nb = static_cast<int>(std::ceil(2 * opt.search_height / bin)) + 1;
  std::vector<int> hist(nb, 0);
  for (const auto& p : near) hist[std::clamp(static_cast<int>((p.z() - foot.z() + opt.search_height) / bin), 0, nb - 1)]++;
  int best = 0, best_count = -1;
  for (int b = 0; b < nb; ++b) {
    const int c = hist[b] + (b > 0 ? hist[b - 1] : 0) + (b + 1 < nb ? hist[b + 1] : 0);
    if (c > best_count) { best_count = c; best = b; }
  }
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = foot.z() - opt.search_height + (best + 0.5) * bin;
  double band = 0.012;
  std::vector<Eigen::Vector3d> in;
  for (int round = 0; round < 4; ++round) {
    in.clear();
    for (const auto& p : near)
      if (std::abs(n.dot(p) - d) <= band) in.push_back(p);
    if (in.size() < opt.min_points) return sp;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : in) mean += p;
    mean /= static_cast<double>(in.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& p : in) C += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    n = es.eigenvectors().col(0);
    if (n.z() < 0) n = -n;
    d = n.dot(mean);
    double ss = 0;
    for (const auto& p : in) ss += std::pow(n.dot(p) - d, 2);
    sp.rms = std::sqrt(ss / static_cast<double>(in.size()));
    band = std::max(0.006, 3 * sp.rms);
  }
  if (std::acos(std::min(1.0, n.z())) > opt.max_tilt) return sp;
  sp.found = true;
  sp.normal = turned ? Eigen::Vector3d(turn.transpose() * n) : n;
  sp.offset = d;
  sp.points = in.size();
  if (turned)
    for (auto& p : in) p = turn.transpose() * p;
  sp.cells = distinct_cells(in, opt.cell);
  return sp;
}

}  // namespace cellmap::robot
