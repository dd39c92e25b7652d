#pragma once
// A client of hl2ss's long-throw and spatial-mapping streams.
#include <functional>
#include <memory>
#include <string>

#include "cellmap/types/mesh.hpp"
#include "longthrow.hpp"
#include "socket.hpp"

namespace cellmap::hl2ss {

struct Endpoint {
  std::string host = "127.0.0.1";
  int port = kLongThrowPort;
  Seconds timeout{5.0};  // the longest wait for any one read or write
  std::string name() const { return host + ":" + std::to_string(port); }
};

// Mode 2: the calibration, read to its end and checked. Throws NetError when the server cannot be reached,
// Error for a reply that does not fit (size, scale, extrinsics), both naming the endpoint.
kit::Hl2ssCalibration fetch_calibration(const Endpoint& at);

// Mode 1: frames with poses, one packet at a time.
class LongThrowClient {
 public:
  LongThrowClient(const Endpoint& at, std::uint8_t divisor, std::uint32_t png_filter);
  // The next packet, its payload decoded into `out`. NetError when the connection ends or stalls (the stream
  // cannot be trusted after it: reconnect); Error for a packet that arrived whole but does not decode (a corrupt
  // PNG, another size): the stream is still in step, the next packet can be read. false, with nothing read, when
  // `stop` turned true before the packet began: the wait between frames ends at once (the person ended the walk).
  bool next(Frame& out, const std::function<bool()>& stop = {});

 private:
  Endpoint at_;
  Socket socket_;
  Bytes payload_;
};

// An axis-aligned box of the world, the volume the device's surface observer watches.
struct Volume {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Vector3f extents = Eigen::Vector3f::Constant(8.0f);
};

// DXGI formats the spatial-mapping stream carries.
enum : std::uint32_t {
  kFloat4 = 2,     // R32G32B32A32_FLOAT
  kSnorm16x4 = 13, // R16G16B16A16_SNORM
  kSnorm8x4 = 31,  // R8G8B8A8_SNORM
  kUint32 = 42,    // R32_UINT
  kUint16 = 57,    // R16_UINT
};

// Sets the volume, lists the surfaces and fetches every one's mesh, in world coordinates (scale and pose
// applied), one group per surface.
std::shared_ptr<TriangleMesh> fetch_surfaces(const Endpoint& at, const Volume& volume, double triangles_per_m3);

}  // namespace cellmap::hl2ss
