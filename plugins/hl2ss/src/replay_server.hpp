#pragma once
// A stand-in for a HoloLens 2 running hl2ss: serves recorded frames, their calibration and a mesh over the same
// protocol on 127.0.0.1, with faults on request. Tests and the demo use it; nothing needs a headset.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cellmap/types/mesh.hpp"
#include "longthrow.hpp"
#include "socket.hpp"

namespace cellmap::hl2ss {

struct Fault {
  enum Kind { drop, corrupt_png, stall, invalid_pose, calibration_size };
  Kind kind = drop;
  std::size_t frame = 0;  // the frame it strikes (not for calibration_size)
  bool fired = false;
};
// "drop@5,corrupt_png@3,stall@7,invalid_pose@2,calibration_size" (or "none"): each fires once. Throws Error naming
// the item.
std::vector<Fault> parse_faults(const std::string& text);

struct ReplaySource {
  std::size_t frames = 0;
  std::function<void(std::size_t index, Frame& out)> load;  // depth (mm), brightness, timestamp, stored pose
  std::vector<std::uint64_t> timestamps;                    // per frame, 100 ns ticks, increasing
  std::vector<float> calibration;                           // the mode 2 reply
  std::shared_ptr<const TriangleMesh> mesh;                 // served as one surface; null: no surfaces
};

struct ReplayOptions {
  int port = kLongThrowPort;         // 0: any free port
  int mesh_port = kSpatialMappingPort;
  double rate = 0;                   // frames per second; 0: at the recording's own timestamps
  int loops = 1;                     // times through the recording (timestamps move on each time)
  Seconds linger{2.0};               // after the last frame: how long to keep answering, with no connection
  Seconds stall{30.0};               // the longest a stalled socket waits for the client to give up
  Seconds timeout{5.0};              // a client's requests
  std::vector<Fault> faults;
  std::function<void(const std::string&)> log = [](const std::string&) {};
};

struct ReplayStats {
  std::size_t frames_sent = 0, connections = 0, faults_fired = 0, meshes_sent = 0;
};

class ReplayServer {
 public:
  // Listens on both ports at once, so they are known (port()) before serve() starts.
  ReplayServer(ReplaySource source, ReplayOptions options);
  int port() const { return frames_.port(); }
  int mesh_port() const { return meshes_.port(); }
  // Serves until every loop was sent and `linger` passed without a connection, or stop() is called.
  ReplayStats serve();
  void stop() { stop_ = true; }

 private:
  void serve_client(Socket& c);
  void send_calibration(Socket& c);
  // Streams from next_ on; returns when the client goes, a fault ends the connection, or the recording ends.
  void stream(Socket& c, std::uint8_t divisor, std::uint32_t filter);
  void serve_meshes();
  void serve_mesh_client(Socket& c);
  Fault* fault_at(Fault::Kind kind, std::size_t frame);

  ReplaySource src_;
  ReplayOptions opt_;
  Listener frames_, meshes_;
  std::atomic<bool> stop_{false}, done_{false};
  std::size_t next_ = 0;  // the next frame of the current loop
  int loop_ = 0;
  ReplayStats stats_;
  std::atomic<std::size_t> meshes_sent_{0};
  // Each frame's payload and pose as first loaded and encoded, for the loops after the first: the PNG's encoding
  // (libpng trying every filter on each row) bounded a looped replay to about 15 frames a second on 2 cores.
  struct Encoded {
    Bytes payload;
    Eigen::Matrix4f pose_stored;
  };
  std::vector<std::optional<Encoded>> encoded_;
  std::uint32_t encoded_filter_ = 0;  // the PNG filter they were encoded with
  std::size_t encoded_bytes_ = 0;
  // Load and encode frame i (or take it from encoded_); its payload and stored pose into payload, f.
  void frame_payload(std::size_t i, std::uint32_t filter, Frame& f, Bytes& payload);
};

}  // namespace cellmap::hl2ss
