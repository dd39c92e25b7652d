#pragma once
// The research-mode depth long-throw stream of hl2ss (port 3805), from the protocol as hl2ss documents it
// (docs/live.md, "What is sent and received"); none of hl2ss's code.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "cellmap/kit/hl2ss_calibration.hpp"
#include "wire.hpp"

namespace cellmap::hl2ss {

constexpr int kLongThrowPort = 3805;
constexpr int kSpatialMappingPort = 3813;
constexpr int kWidth = 320;
constexpr int kHeight = 288;
constexpr std::size_t kPixels = static_cast<std::size_t>(kWidth) * kHeight;
constexpr std::uint8_t kModeFrames = 0, kModeFramesWithPose = 1, kModeCalibration = 2;
// The client's PNG filter, 0-6 (unspecified, none, sub, up, average, paeth, adaptive); hl2ss's tools use paeth.
constexpr std::uint32_t kPngFilterPaeth = 5;
// uv2x, uv2y, extrinsics, scale, mapx, mapy, fx fy cx cy.
constexpr std::size_t kCalibrationFloats = 4 * kPixels + 16 + 1 + 4;
// A payload larger than this is not a long-throw frame (a PNG of noise is ~1.0 MB; 4 MB leaves room).
constexpr std::uint32_t kMaxPayload = 4u << 20;

Bytes frames_request(std::uint8_t mode, std::uint8_t divisor, std::uint32_t png_filter);

struct PacketHeader {
  std::uint64_t timestamp = 0;  // 100 ns ticks
  std::uint32_t payload_size = 0;
};
constexpr std::size_t kHeaderBytes = 12, kPoseBytes = 64;

// One frame as it travels: the pose as stored (row-vector convention), rig to world.
struct Frame {
  std::uint64_t timestamp = 0;
  std::uint64_t sensor_ticks = 0;
  std::vector<std::uint16_t> depth;       // kPixels, millimetres, 0 invalid
  std::vector<std::uint16_t> brightness;  // kPixels
  Eigen::Matrix4f pose_stored = Eigen::Matrix4f::Zero();
};

// The payload: a PNG of kWidth x kHeight BGRA8 carrying depth rows then brightness rows, then <Q sensor ticks.
// Throws Error naming `what` for a corrupt PNG, another size or colour type.
void decode_payload(const unsigned char* p, std::size_t n, const std::string& what, Frame& out);
Bytes encode_payload(const Frame& f, std::uint32_t png_filter);

// hl2ss marks a frame whose pose it could not get (tracking lost) with pose[3][3] == 0; a non-finite entry is
// no pose either.
bool pose_valid(const Eigen::Matrix4f& stored);
// Row-vector storage to the column form cellmap uses: rig_to_world = stored^T.
Eigen::Isometry3d rig_to_world(const Eigen::Matrix4f& stored);
Eigen::Matrix4f stored_pose(const Eigen::Isometry3d& rig_to_world);

// The calibration reply (mode 2) as floats; turned into the fuser's ray table with the kit's checks. Throws
// Error naming `what` for a reply of the wrong size and whatever the kit refuses.
kit::Hl2ssCalibration calibration_from_reply(const std::vector<float>& floats, const std::string& what);
// The reply a device with this ray table, depth scale and extrinsics would send: uv2x = x / z, uv2y = y / z (NaN
// for a pixel that never measures), the undistortion maps as the identity and K from a least-squares pinhole fit
// of the rays (hl2ss's client needs neither to map).
std::vector<float> calibration_reply(const std::vector<Eigen::Vector3f>& rays, double units_per_metre,
                                     const Eigen::Isometry3d& rig_to_camera);

}  // namespace cellmap::hl2ss
