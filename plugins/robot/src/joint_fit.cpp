#include "joint_fit.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "cellmap/kit/kdtree.hpp"
#include "sampling.hpp"
#include "support.hpp"

namespace cellmap::robot {
namespace {
// One surface sample of a link, and how it moves with the base's turn and shift and with each joint it hangs on
// (linearised at the pose given).
struct Sample {
  Eigen::Vector3d s, n;
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> joints;  // (joint index, d position / d value)
};

// One sample paired with a map point, where the motion so far has moved it.
struct Pair {
  Eigen::VectorXd row;  // d(residual)/d(unknowns), negated
  double residual = 0;  // n . (map point - moved sample)
  Eigen::Vector3d at;   // the map point
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

std::vector<JointOffset> joint_offsets(const RobotModel& model, const PointCloud& map,
                                       const Eigen::Isometry3d& base_from_map, const JointFitOptions& opt) {
  std::vector<std::string> names;
  std::map<std::string, std::size_t> index;
  for (const auto& [name, v] : model.joints) index[name] = names.size(), names.push_back(name);
  if (names.empty()) return {};
  std::vector<Sample> samples;
  std::vector<bool> prismatic(names.size(), false);
  Eigen::AlignedBox3d near;  // of the samples: a link's seen surface may reach past its collision shapes
  for (const auto& link : model.links) {
    RobotModel one;
    one.links.push_back(link);
    if (!link.surface.empty()) one.links.back().shapes = link.surface;
    const auto cloud = sample_robot(one, opt.density, 1);
    for (std::size_t i = 0; i < cloud->points.size(); ++i) {
      Sample smp{cloud->points[i].cast<double>(), cloud->normals[i].cast<double>(), {}};
      if (!smp.s.allFinite() || !smp.n.allFinite()) continue;
      for (const auto& jm : link.moved_by) {
        const auto it = index.find(jm.joint);
        if (it == index.end()) continue;
        prismatic[it->second] = jm.prismatic;
        const Eigen::Vector3d d = jm.prismatic ? jm.axis : Eigen::Vector3d(jm.axis.cross(smp.s - jm.origin));
        smp.joints.emplace_back(it->second, jm.multiplier * d);
      }
      near.extend(smp.s);
      samples.push_back(std::move(smp));
    }
  }
  if (samples.empty()) return {};
  near.min().array() -= 2 * opt.max_distance;
  near.max().array() += 2 * opt.max_distance;
  std::vector<Eigen::Vector3f> map_base;
  for (const auto& p : map.points) {
    const Eigen::Vector3d q = base_from_map * p.cast<double>();
    if (q.allFinite() && near.contains(q)) map_base.push_back(q.cast<float>());
  }
  if (map_base.empty()) return {};
  const kit::KdTree tree(map_base);
  const float bound2 = static_cast<float>(opt.max_distance * opt.max_distance);
  samples.erase(std::remove_if(samples.begin(), samples.end(),
                               [&](const Sample& smp) { return tree.nearest(smp.s.cast<float>(), bound2).index < 0; }),
                samples.end());
  if (samples.size() > opt.max_samples) {
    const double stride = static_cast<double>(samples.size()) / static_cast<double>(opt.max_samples);
    std::vector<Sample> kept;
    for (std::size_t i = 0; i < opt.max_samples; ++i)
      kept.push_back(std::move(samples[static_cast<std::size_t>(static_cast<double>(i) * stride)]));
    samples = std::move(kept);
  }
  // Only joints whose links hold enough samples near the map are unknowns; the rest stay at their values.
  std::vector<std::size_t> count(names.size(), 0);
  for (const auto& smp : samples)
    for (const auto& [k, d] : smp.joints)
      if (d.squaredNorm() > 0) ++count[k];
  std::vector<int> column(names.size(), -1);
  std::vector<std::size_t> free;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (count[k] >= opt.min_pairs) column[k] = static_cast<int>(6 + free.size()), free.push_back(k);
  if (free.empty()) return {};
  const int dim = static_cast<int>(6 + free.size());

  // Gauss-Newton with the pairs found again where each step moved the samples (a far link a degree off lies a
  // centimetre away, where the nearest map point is not yet its own), each step Huber-weighted: pairs on another
  // surface (a table the tool reaches over, a sample hidden inside the next link) must not turn a joint.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(dim);
  Eigen::MatrixXd h(dim, dim);
  double variance = 0, inflation = 1;
  std::vector<Pair> pairs;
  for (int outer = 0; outer < 4; ++outer) {
    pairs.clear();
    for (const auto& smp : samples) {
      Eigen::Vector3d moved = smp.s + x.head<3>().cross(smp.s) + x.segment<3>(3);
      Pair p;
      p.row = Eigen::VectorXd::Zero(dim);
      p.row.head<3>() = smp.s.cross(smp.n);
      p.row.segment<3>(3) = smp.n;
      if (opt.hold_tilt) p.row[0] = p.row[1] = p.row[5] = 0;  // turns about the base's x and y, its shift along z
      for (const auto& [k, d] : smp.joints) {
        if (column[k] < 0) continue;
        moved += x[column[k]] * d;
        p.row[column[k]] += smp.n.dot(d);
      }
      const auto hit = tree.nearest(moved.cast<float>(), bound2);
      if (hit.index < 0) continue;
      const Eigen::Vector3d q = map_base[hit.index].cast<double>();
      p.residual = smp.n.dot(q - moved);
      p.at = q;
      pairs.push_back(std::move(p));
    }
    if (pairs.empty()) return {};
    // A range bias leaves every surface a little inside or outside the model along its normals: no joint's doing.
    std::vector<double> residuals;
    for (const auto& p : pairs) residuals.push_back(p.residual);
    const double inset = median(residuals);
    Eigen::VectorXd step = Eigen::VectorXd::Zero(dim);
    for (int it = 0; it < 3; ++it) {
      h.setZero();
      Eigen::VectorXd g = Eigen::VectorXd::Zero(dim);
      double wsum = 0, e2 = 0;
      for (const auto& p : pairs) {
        const double r = p.residual - inset, e = r - p.row.dot(step);
        const double w = std::min(1.0, opt.loss_scale / std::max(std::abs(e), 1e-12));
        h.noalias() += w * p.row * p.row.transpose();
        g += w * r * p.row;
        wsum += w, e2 += w * e * e;
      }
      h.diagonal().array() += 1e-9 * h.trace() / dim;
      step = h.ldlt().solve(g);
      variance = wsum > 0 ? e2 / wsum : 0;
    }
    x += step;
    std::vector<Eigen::Vector3d> where;
    for (const auto& p : pairs) where.push_back(p.at);
    inflation = static_cast<double>(pairs.size()) /
                static_cast<double>(std::max<std::size_t>(1, distinct_cells(where, opt.correlation_cell)));
  }
  const Eigen::MatrixXd cov = h.ldlt().solve(Eigen::MatrixXd::Identity(dim, dim)) * variance * inflation;

  std::vector<JointOffset> out;
  for (std::size_t k : free) {
    JointOffset o;
    o.joint = names[k];
    o.prismatic = prismatic[k];
    o.offset = x[column[k]];
    o.sigma = std::sqrt(std::max(0.0, cov(column[k], column[k])));
    o.pairs = count[k];
    out.push_back(o);
  }
  return out;
}

}  // namespace cellmap::robot
