#pragma once
// Records a live long-throw stream into a StreamRecorder folder, riding out what a headset on Wi-Fi does:
// dropped connections, stalls, corrupt frames, frames without a pose.
#include <filesystem>
#include <functional>
#include <string>

#include "client.hpp"

namespace cellmap::hl2ss {

struct CaptureOptions {
  Endpoint at;
  std::uint8_t divisor = 1;
  std::uint32_t png_filter = kPngFilterPaeth;
  std::size_t frames = 0;          // stop after this many recorded frames; 0: until the stream ends
  Seconds reconnect_for{30.0};     // give up (and end the capture) after this long without a frame
  Seconds backoff{0.5};            // the first wait before reconnecting; doubled each failed try, up to 8 s
  std::filesystem::path folder;
  std::function<bool()> cancelled = [] { return false; };
  std::function<void(const std::string&)> log = [](const std::string&) {};
  // After each frame is on disk, with the calibration the recording holds (a live run follows the walk by it).
  std::function<void(const Frame&, const kit::Hl2ssCalibration&)> on_frame;
};

struct CaptureStats {
  std::size_t frames = 0, corrupt = 0, invalid_pose = 0, duplicate = 0, reconnects = 0;
  bool cancelled = false;
  std::string ended;  // why it stopped, one line
};

// Fetches and checks the calibration first: one that does not fit (size, scale, extrinsics) throws Error before
// any frame is read or any file written. Then records until `frames`, the stream ends (no frame for
// `reconnect_for`) or `cancelled`; every frame recorded stays on disk whatever ends it. A capture that records no
// frame removes the folder it made and throws Error (or Cancelled).
CaptureStats capture(const CaptureOptions& o);

}  // namespace cellmap::hl2ss
