#pragma once
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "synthetic_cell.hpp"

namespace cellmap::robot::test {

// A seed as a user places it: the true base pose moved by up to `max_shift` m horizontally, up to `max_yaw`
// rad about z, plus the small height and tilt error of a hologram set down by hand (±1 cm, ±1°).
inline Eigen::Isometry3d perturbed_seed(const Eigen::Isometry3d& truth, std::mt19937_64& rng, double max_shift,
                                        double max_yaw) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = max_shift * u(rng), dir = 2 * M_PI * u(rng);
  const double yaw = max_yaw * (2 * u(rng) - 1);
  const double tilt = (2 * u(rng) - 1) * M_PI / 180, tilt_dir = 2 * M_PI * u(rng);
  Eigen::Isometry3d s = truth;
  s.translation() += Eigen::Vector3d(r * std::cos(dir), r * std::sin(dir), 0.01 * (2 * u(rng) - 1));
  s.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(tilt_dir), std::sin(tilt_dir), 0)).toRotationMatrix() *
               truth.linear();
  return s;
}

// A seed exactly `shift` m (horizontally, random direction) and `yaw` rad (random sign) off the truth, plus the
// hand error of perturbed_seed: the trial matrix's "10 cm / 10 degrees off".
inline Eigen::Isometry3d offset_seed(const Eigen::Isometry3d& truth, std::mt19937_64& rng, double shift, double yaw) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dir = 2 * M_PI * u(rng), sign = u(rng) < 0.5 ? -1.0 : 1.0;
  const double tilt = (2 * u(rng) - 1) * M_PI / 180, tilt_dir = 2 * M_PI * u(rng);
  Eigen::Isometry3d s = truth;
  s.translation() += Eigen::Vector3d(shift * std::cos(dir), shift * std::sin(dir), 0.01 * (2 * u(rng) - 1));
  s.linear() = Eigen::AngleAxisd(sign * yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(tilt_dir), std::sin(tilt_dir), 0)).toRotationMatrix() *
               truth.linear();
  return s;
}

// The two cells every registration test and the benchmark use.
struct Scenario {
  std::string name;
  std::filesystem::path urdf;
  std::map<std::string, double> joints;
  Eigen::Isometry3d base_in_map;
};
inline std::vector<Scenario> scenarios() {
  auto pose = [](double x, double y, double z, double yaw) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  };
  return {
      {"ur5", ur5_urdf(),
       {{"shoulder_pan_joint", 0.4}, {"shoulder_lift_joint", -1.3}, {"elbow_joint", 1.4}, {"wrist_1_joint", -1.6},
        {"wrist_2_joint", -1.57}, {"wrist_3_joint", 0.3}},
       pose(0.3, -0.2, 0.78, 0.7)},
      {"panda", panda_urdf(),
       {{"panda_joint1", 0.2}, {"panda_joint2", -0.4}, {"panda_joint4", -2.2}, {"panda_joint6", 1.9},
        {"panda_joint7", 0.8}, {"panda_finger_joint1", 0.03}},
       pose(-0.2, 0.25, 0.74, -2.4)},
  };
}

}  // namespace cellmap::robot::test
