#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "cellmap/kit/hl2ss_calibration.hpp"

namespace cellmap::mapping {

// A z-depth pinhole camera in pixels; the defaults are the Kinect v1's (TUM, Redwood).
struct Pinhole {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
};

// Ray of pixel (u, v) is ((u - cx) / fx, (v - cy) / fy, 1), u the column, pixel centres at integers.
std::vector<Eigen::Vector3f> pinhole_rays(int width, int height, const Pinhole& k);

// StreamRecorder `*_lut.bin`: width*height float32 (x, y, z) unit rays, row-major. The zero ray, and a unit ray
// with z = 0, are a pixel that never measures (the zero ray). Throws Error for a file of the wrong size and,
// naming the pixel, for a ray that is not finite or not of unit length (within 1e-3).
std::vector<Eigen::Vector3f> read_lut(const std::filesystem::path& file, const std::string& what, int width,
                                      int height);
void write_lut(const std::filesystem::path& file, const std::vector<Eigen::Vector3f>& rays);

// hl2ss calibration folders are read by the kit's reader.
using kit::Hl2ssCalibration;
using kit::read_hl2ss_calibration;

}  // namespace cellmap::mapping
