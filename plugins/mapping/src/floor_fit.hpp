#pragma once
// The floor fit of the range calibration (calibrate_on_floor): the floor's pixels as samples, and the field over
// the image with every frame's floor plane, fitted to them.
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cellmap/types/depth.hpp"
#include "range_bias.hpp"

namespace cellmap::mapping::floor_fit {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr std::size_t K = kFieldTerms;
using VecK = Eigen::Matrix<double, K, 1>;
using MatK = Eigen::Matrix<double, K, K>;

// One floor-candidate pixel, reduced to what the height model needs.
struct Sample {
  float origin_up;     // up . sensor origin
  float ray_up;        // up . unit ray direction (world)
  float range;         // measured range, m
  float u, v;          // the ray's angles (ray_angles)
  float x, y;          // the ray's slopes across `up` (e1.d / up.d, e2.d / up.d): where it meets a level floor
  std::uint32_t frame;
  std::uint8_t cell;   // image cell, of 8 x 8: row * 8 + column
  float height() const { return origin_up + range * ray_up; }
};

// Floor pixels the fit needs in all.
constexpr std::size_t kNeeded = 2000;
// The recording is cut into this many stretches of consecutive frames for the jackknife.
constexpr std::size_t kGroups = 16;

// The middle value (of an even count, the upper of the two); 0 of none.
double median(std::vector<double> v);

// A frame's floor pixels carry a plane of their own: enough of them, spread enough (M: the plane's normal equations).
inline bool carries_plane(const Eigen::Matrix3d& M, std::size_t count) {
  return count >= 50 && M.determinant() > 1e-12 * std::pow(double(count), 3);
}
// The gate about each frame's plane that a pass's residual sigma sets for the next pass.
inline double gate_after(double sigma) { return std::max(3.0 * sigma, 0.003); }

// The field's normal equations with every frame's plane eliminated, summed per stretch of frames.
struct Normal {
  std::vector<MatK> group_AtA;
  std::vector<VecK> group_Atb;
  MatK AtA = MatK::Zero();
  VecK Atb = VecK::Zero();
};

// One degree's field: the terms, each stretch of frames' leave-one-out terms, and how well the walk tells it.
struct Solution {
  int degree = 0;
  VecK theta = VecK::Zero();
  std::vector<VecK> jack;          // delete-a-group jackknife: the terms without stretch g
  MatK covariance = MatK::Zero();  // jackknife, of theta
  std::pair<VecK, double> weakest{VecK::Zero(), 0.0};  // the field's least determined component, its RMS sigma
};

// The fields of every degree, the one used and how far the next degree would move it.
struct Solutions {
  std::vector<Solution> by_degree;  // degrees 1, 2, 3
  std::size_t chosen = 0;           // index of the degree used: the highest whose weakest component is within the limit
  double change = 0, change_sigma = 0;  // m RMS over the image: the next degree's field less the chosen, its sigma
  std::size_t stretches = 0;
  const Solution& used() const { return by_degree[chosen]; }
};

// The fit's result: the field's terms, every frame's floor plane, and the normal equations per stretch of frames.
struct Fit {
  VecK theta = VecK::Zero();
  Solutions solution;
  std::vector<std::size_t> starts;            // samples of run j (one frame): [starts[j], starts[j + 1])
  std::vector<Eigen::Vector2d> centre;        // run j's mean slopes, the origin of its plane
  std::vector<Vec3> plane;                    // run j's floor: level at the centre, slope per x and y
  std::vector<char> fits;                     // run j carried a plane
  std::vector<Mat3> M;                        // run j's plane's normal equations, coupling to the terms, rhs
  std::vector<Eigen::Matrix<double, 3, K>> C;
  std::vector<Vec3> wb;
  Normal normal;
  std::size_t used = 0, frames_seen = 0;
  double sigma = 0;                           // 1.4826 x the median absolute residual
  std::uint32_t frame_of(std::size_t j, const std::vector<Sample>& s) const { return s[starts[j]].frame; }
};

// The height model per sample, to its noise: rhs(p) = terms(p) . theta + across(p, its frame's centre) . plane.
inline double rhs(const Sample& p) { return p.origin_up + double(p.range) * p.ray_up; }
inline VecK terms(const Sample& p) {
  const auto f = field_basis(p.u, p.v);
  return Eigen::Map<const VecK>(f.data()) * double(p.ray_up);
}
inline Vec3 across(const Sample& p, const Eigen::Vector2d& centre) { return Vec3(1.0, p.x - centre.x(), p.y - centre.y()); }

// The mean of basis * basis^T over the rays of the image.
MatK gram_of(const std::vector<Eigen::Vector2f>& uv, const DepthSequence& seq);

// A component of the field as its chief terms (those at least a quarter of the largest; coefficients of a field
// of RMS 1 over the image): "+0.71 1 -0.62 v +0.30 v2 (± 9.1 mm RMS)".
std::string describe(const VecK& v, double sigma);

// Corrected height = origin_up + (range - field(u, v)) * ray_up = level_k + tx_k x + ty_k y, with x, y the
// ray's slopes across `up`.
// - One floor plane per frame: the reported poses jitter and drift (millimetres in height, a tenth of a degree in
//   tilt, several millimetres two metres out) as much as the bias moves the floor, and one plane for all frames
//   let that drift into the estimate. The field then comes from how each frame's floor bends away from a
//   plane across its rays, which no pose error can mimic.
// - The slopes, not the points: a point across `up` is origin + (height - origin_up) * slope, so a tilted floor is
//   linear in them, and they carry no range noise. The noisy points' own coordinates put the noise on both sides
//   of the fit and biased the offset by 1.1 mm.
// - Each frame's plane is eliminated (Schur complement), leaving a 10x10 system. Pixels beyond 3 robust sigmas
//   (objects on the floor, flying pixels) leave the next of at most 8 solves.
Fit fit_floor(const std::vector<Sample>& floor, double level0, std::size_t frames, const MatK& gram, double gate,
              double term_sigma, int threads);

}  // namespace cellmap::mapping::floor_fit
