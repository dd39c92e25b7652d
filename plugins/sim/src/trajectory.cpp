#include "trajectory.hpp"

#include <cmath>
#include <random>

#include "cellmap/error.hpp"

namespace cellmap::sim {
namespace {
constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d look_rotation(const Eigen::Vector3d& forward) {
  const Eigen::Vector3d f = forward.normalized();
  Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-6) right = Eigen::Vector3d::UnitX();
  right.normalize();
  Eigen::Matrix3d R;
  R << right, f.cross(right), f;  // x right, y down, z forward
  return R;
}

// std::normal_distribution needs a positive deviation; zero means "no error".
double gauss(std::mt19937_64& rng, double sigma) {
  if (sigma <= 0) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

Eigen::Matrix3d small_rotation(std::mt19937_64& rng, double sigma_rad) {
  const Eigen::Vector3d w(gauss(rng, sigma_rad), gauss(rng, sigma_rad), gauss(rng, sigma_rad));
  if (w.norm() == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
}
}  // namespace

std::vector<Eigen::Isometry3d> walk(const Scene& scene, const WalkParams& p) {
  Eigen::Vector2d c = p.center;
  if (p.auto_center) {
    Aabb b;
    for (const auto& o : scene.cell.objects)
      if (o.category != "floor" && o.category != "wall") b.extend(bounds(o));
    if (scene.cell.has_robot) b.extend(scene.cell.cell_from_base.translation());
    c = b.valid() ? Eigen::Vector2d(0.5 * (b.min + b.max).head<2>()) : Eigen::Vector2d(0.5 * (scene.cell.floor.min + scene.cell.floor.max).head<2>());
  }
  std::vector<Eigen::Isometry3d> poses;
  const int n = p.frames;
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? double(i) / (n - 1) : 0.0;
    const double a = (p.start_deg + s * p.arc_deg) * kDeg;
    const Eigen::Vector3d eye(c.x() + p.radius * std::cos(a), c.y() + p.radius * std::sin(a),
                              p.head_height + 0.02 * std::sin(2 * M_PI * s * n / 2.0));
    const Eigen::Vector3d target(c.x(), c.y(), p.look_height);
    // Scanning: three yaw cycles and two pitch cycles over the walk, so walls and floor come into view too.
    const double yaw = p.sweep_deg * kDeg * std::sin(2 * M_PI * 3 * s);
    const double pitch = p.pitch_sweep_deg * kDeg * std::sin(2 * M_PI * 2 * s + 0.7);
    Eigen::Vector3d f = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * (target - eye);
    const Eigen::Vector3d side = f.cross(Eigen::Vector3d::UnitZ()).normalized();
    f = Eigen::AngleAxisd(pitch, side) * f;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = look_rotation(f);
    T.translation() = eye;
    poses.push_back(T);
  }
  return poses;
}

Eigen::Isometry3d hololens_world(const Eigen::Isometry3d& cam) {
  Eigen::Vector3d f = cam.linear().col(2);
  f.z() = 0;
  if (f.norm() < 1e-6) f = Eigen::Vector3d::UnitX();
  f.normalize();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ(), z = -f, x = y.cross(z);
  Eigen::Isometry3d cell_from_world = Eigen::Isometry3d::Identity();
  cell_from_world.linear() << x, y, z;
  cell_from_world.translation() = cam.translation();
  return cell_from_world.inverse();
}

std::vector<Eigen::Isometry3d> perturb_poses(const std::vector<Eigen::Isometry3d>& poses, const PoseErrorParams& p,
                                             std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 17);
  Eigen::Isometry3d drift = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> out;
  for (const auto& T : poses) {
    if (!out.empty()) {
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.linear() = small_rotation(rng, p.drift_rotation_deg * kDeg);
      step.translation() = Eigen::Vector3d(gauss(rng, p.drift_translation), gauss(rng, p.drift_translation), gauss(rng, p.drift_translation));
      drift = step * drift;
    }
    Eigen::Isometry3d jitter = Eigen::Isometry3d::Identity();
    jitter.linear() = small_rotation(rng, p.jitter_rotation_deg * kDeg);
    jitter.translation() = Eigen::Vector3d(gauss(rng, p.jitter_translation), gauss(rng, p.jitter_translation), gauss(rng, p.jitter_translation));
    // The error acts about the camera itself, as a head tracker's error does.
    Eigen::Isometry3d E = drift * jitter;
    Eigen::Isometry3d noisy = T;
    noisy.linear() = E.linear() * T.linear();
    noisy.translation() = T.translation() + E.translation();
    out.push_back(noisy);
  }
  return out;
}

}  // namespace cellmap::sim
