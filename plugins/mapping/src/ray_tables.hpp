#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "cellmap/kit/hl2ss_calibration.hpp"
#include "cellmap/kit/stream_recorder.hpp"

namespace cellmap::mapping {

// A z-depth pinhole camera in pixels; the defaults are the Kinect v1's (TUM, Redwood).
struct Pinhole {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
};

// Ray of pixel (u, v) is ((u - cx) / fx, (v - cy) / fy, 1), u the column, pixel centres at integers.
std::vector<Eigen::Vector3f> pinhole_rays(int width, int height, const Pinhole& k);

// StreamRecorder `*_lut.bin` is read and written by the kit: kit::read_stream_recorder_lut and
// kit::write_stream_recorder_lut (cellmap/kit/stream_recorder.hpp, the layout the recording's writers share).

// hl2ss calibration folders are read by the kit's reader.
using kit::Hl2ssCalibration;
using kit::read_hl2ss_calibration;

}  // namespace cellmap::mapping
