#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// A time-of-flight sensor's systematic range error as given once per device, the form of the paper's Table II and
// of the radial part of its Table I: a bias on the optical axis plus one growing with the squared ray angle towards
// the edge. Measured ranges are too long by
//   bias(pixel) = offset + edge * (angle(ray, axis) / widest angle)^2,
// the angle taken from the optical axis, the ray table's z (or -z, for a table whose rays look along -z).
struct RangeBias {
  double offset = 0;  // m
  double edge = 0;    // m at the widest ray
  bool zero() const { return offset == 0 && edge == 0; }
};

// A bias of the range alone, m too long at a range, the same at every pixel: linear between knots every kStep
// from kFirst (the fuser's 1-3.3 m), each end knot's value beyond it. A time-of-flight camera's wiggling error
// (harmonics of a modulation that is not a pure sine) is of this form; mapping.depth_fuser's joint alignment
// measures it from what frames that see one surface at different ranges disagree about.
struct RangeTable {
  static constexpr int kKnots = 13;
  static constexpr double kFirst = 1.0, kStep = 0.2;
  std::vector<double> bias;  // kKnots values; empty: none
  // The knot at or below `range` and the weight of the next one, the range clamped to the knots.
  struct Knot {
    int k = 0;
    double w = 0;
  };
  static Knot knot(double range);
  double at(double range) const;
  bool empty() const { return bias.empty(); }
  void add(const RangeTable& other);  // either may be empty
};

// Per pixel, the ray's angle from the optical axis split along the camera's x (right) and y (down), over the
// widest ray's angle: (u, v) with u^2 + v^2 = (angle / widest)^2, so v > 0 is the lower half of the image.
// (0, 0) for a pixel without a ray.
std::vector<Eigen::Vector2f> ray_angles(const DepthSequence& seq);

// Per pixel: depth units' metres to take off (bias / |ray|), so that (metres - table[i]) * ray is the corrected
// point whether the sequence stores range along the ray or z-depth. `bias`: m along the ray, per pixel.
std::vector<float> bias_table(const DepthSequence& seq, const std::vector<float>& bias);

// The field the floor calibration fits: a polynomial in the ray angles (u, v) of degree up to 3,
//   bias(u, v) = sum_k terms[k] * u^i v^j, i + j <= 3,
// each term in m at the widest ray (u or v = 1), as far as the walk determines it. The radial form above is
// offset * 1 + edge * (u^2 + v^2).
constexpr std::size_t kFieldTerms = 10;
// "1", "u", "v", "u2", "uv", "v2", "u3", "u2v", "uv2", "v3".
const char* field_term_name(std::size_t k);
std::array<double, kFieldTerms> field_basis(double u, double v);

struct BiasField {
  std::array<double, kFieldTerms> terms{};  // m
  Eigen::Matrix<double, kFieldTerms, kFieldTerms> covariance =
      Eigen::Matrix<double, kFieldTerms, kFieldTerms>::Zero();  // jackknife, m^2
  int degree = 3;  // the highest degree of the terms used (the others are 0)
  // The field's least determined component, as its chief terms and its sigma (RMS over the image), e.g.
  // "+0.90 1 +0.37 u2 -0.28 v (± 0.9 mm RMS)"; and the next degree's, which the walk could not determine
  // ("none" at degree 3).
  std::string weakest, not_determined = "none";
  double at(double u, double v) const;
  double sigma_at(double u, double v) const;
  // Per pixel (m along the ray); 0 for a pixel without a ray.
  std::vector<float> per_pixel(const DepthSequence& seq) const;
};

// The radial form as a field: offset * 1 + edge * (u^2 + v^2).
BiasField radial_field(const RangeBias& bias);

struct FloorCalibrationOptions {
  Eigen::Vector3d up{0, 1, 0};  // world frame: HoloLens world coordinates are y-up
  double min_range = 1.0, max_range = 3.3;  // m, measured range, as the fuser's cut-off
  double range_scale = 0;                   // the fuser's: the share of each range taken off before the fit
  std::size_t max_samples = 150000;         // floor pixels the fit uses at most (evenly spread over frames)
  double gate = 0.04;                       // m: pixels this close to the floor's height take part at first
  double term_sigma = 0.002;  // m RMS over the image: the highest degree whose weakest component is within it is used
  double misfit = 0.003;      // m: the fitted floor may leave at most this in any image cell and range band
  double change = 2;          // the next degree may move the field by this many of its sigmas (+ 0.5 mm) at most
};

// What levels a frame the fit did not see (the frames a live walk fuses after its last fit), as the fit levelled
// its own: the floor's band, the plane of the frames' floor heights over where the headset stood, the limit past
// which a frame's offset is the floor's (a step), not its pose's.
struct FloorLevel {
  bool valid = false;
  Eigen::Vector3d up{0, 1, 0}, e1{1, 0, 0}, e2{0, 0, 1};  // e1, e2: across up
  double top = 0;     // m along up: floor pixels lie below it
  double band = 0;    // m along up: the floor band's height
  double gate = 0;    // m: the fit's last gate about each frame's plane
  Eigen::Vector3d heights = Eigen::Vector3d::Zero();  // floor height = heights . (1, e1 . t, e2 . t), t the headset
  double limit = 0;   // m
  int stride = 1;     // px: the candidates' grid
  std::array<double, kFieldTerms> terms{};  // the field it was fitted with
  // The sequence's rays as the fit took them (ray_angles, and their lengths), so that a frame costs its pixels only.
  std::shared_ptr<const std::vector<Eigen::Vector2f>> uv;
  std::shared_ptr<const std::vector<float>> norms;
};

struct FloorCalibration {
  BiasField field;
  FloorLevel level;  // valid when the field may be used
  double tilt_deg = 0;       // floor's tilt against `up`
  double rms = 0;            // m, floor residual after the fit
  std::size_t pixels = 0;    // floor pixels in the final fit
  std::size_t frames = 0;    // frames that saw the floor
  // The model's misfit: the largest median residual (m along the ray) of an image cell (of 8 x 8) in a range band
  // (1-1.75, 1.75-2.5, 2.5 m and beyond) over all frames, and where it is.
  double misfit = 0;
  std::string misfit_where;
  // How far (m RMS over the image) the next degree's field lies from the one used, and its jackknife sigma; 0 at
  // degree 3.
  double change = 0, change_sigma = 0;
  // Per recording frame: how far (m, along `up`) its pose puts the floor above the median floor, which is its own
  // height error, since the floor does not move; 0 for a frame that saw too little floor.
  std::vector<double> frame_height_error;
  // Empty when the estimate may be used; otherwise why not (one clause) and what to do about it.
  std::string refusal, advice;
};

// Estimates the bias field from the recording itself: the floor is flat, and the same floor seen at different ray
// angles and incidences only lines up once the right bias is taken off every range. The floor is the height
// band, at least 1 m below the headset's median height, holding the most pixels. Sets `refusal` when no floor is
// seen, it is tilted, not even the linear field is determined, the field is out of bounds, the fitted floor leaves
// a residual the model cannot hold, or the next degree moves the field by more than its sigma allows.
FloorCalibration calibrate_on_floor(const DepthSequence& seq, const FloorCalibrationOptions& options, int threads);

// Frame `f`'s height error (m along up; 0 when it sees too little floor or stands past the limit), from its image
// `im`, against a calibration's level: what calibrate_on_floor would have taken off its pose.
double frame_height_error(const DepthSequence& seq, std::size_t f, const DepthImage& im, const FloorLevel& level,
                          const FloorCalibrationOptions& options);

}  // namespace cellmap::mapping
