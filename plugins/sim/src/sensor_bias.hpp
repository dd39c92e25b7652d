#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ray_table.hpp"

namespace cellmap::sim {

// The form of the long-throw camera's systematic range error (how much a pixel's range reads too long):
// - radial: bias_center + bias_edge * (ray angle / widest angle)^2, the form of the paper's Table II and of the
//   radial part of its Table I;
// - table1: the paper's Table I as measured, asymmetric and varying with range (at 1 m the image centre reads
//   52 mm long, the bottom 112 mm short; at 2 m the bottom 46 mm long), interpolated over the image and the range;
// - smooth: a low-frequency random field over the image (four waves of 1.4-3 image widths), at most
//   bias_amplitude;
// - rows: growing linearly down the image rows, from 0 at the top to bias_amplitude at the bottom;
// - scale: a scale error of the range (a time-of-flight camera's modulation clock), the same at every pixel:
//   bias_amplitude at 2 m, in proportion to the range;
// - wiggle: a time-of-flight camera's "wiggling" error, periodic in the range and the same at every pixel
//   (the harmonics of a modulation that is not a pure sine): bias_amplitude * sin(2 pi range / bias_period);
// - none.
// Written apart from mapping's calibration, which must find these, not share their code.
enum class BiasForm { Radial, TableOne, Smooth, Rows, Scale, Wiggle, None };

struct BiasParams {
  BiasForm form = BiasForm::Radial;
  double center = 0.005;     // m, radial: on the optical axis (Table II: 6 mm mean error)
  double edge = 0.03;        // m, radial: extra at the widest ray
  double amplitude = 0.014;  // m, smooth, rows and wiggle: the largest bias; scale: the bias at 2 m
  double period = 1.2;       // m, wiggle: the range over which it repeats
};

class SensorBias {
 public:
  // `seed` draws the smooth field's waves.
  SensorBias(const RayTable& rays, const BiasParams& p, std::uint64_t seed);
  // m the pixel's range reads too long when the true range is `range`.
  double at(std::size_t pixel, double range) const;

 private:
  std::vector<float> at_1m_, at_2m_;  // the same for every form but table1, which is interpolated between them
  double per_metre_ = 0;              // scale: the bias per metre of range (the tables are 0)
  double wiggle_ = 0, period_ = 1;    // wiggle: its amplitude and period (the tables are 0)
};

}  // namespace cellmap::sim
