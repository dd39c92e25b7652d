#include "capture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "recording_writer.hpp"

namespace cellmap::hl2ss {
namespace {
using Clock = std::chrono::steady_clock;
constexpr Seconds kBackoffMax{8.0};

// Sleeps `d` in short steps; false when cancelled meanwhile.
bool wait(Seconds d, const CaptureOptions& o) {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(d);
  while (Clock::now() < until) {
    if (o.cancelled()) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(50), until - Clock::now()));
  }
  return !o.cancelled();
}

kit::Hl2ssCalibration fetch_checked_calibration(const CaptureOptions& o) {
  const auto start = Clock::now();
  Seconds delay = o.backoff;
  for (;;) {
    try {
      kit::Hl2ssCalibration cal = fetch_calibration(o.at);
      if (std::abs(cal.depth_scale - 0.001) > 1e-9)
        throw Error(fmt::format("calibration from {}: depth scale {} units per metre, a long-throw recording holds "
                                "millimetres (1000)", o.at.name(), 1.0 / cal.depth_scale));
      if (std::none_of(cal.rays.begin(), cal.rays.end(), [](const Eigen::Vector3f& r) { return r.z() > 0; }))
        throw Error(fmt::format("calibration from {}: no pixel has a ray in front of the camera", o.at.name()));
      return cal;
    } catch (const NetError& e) {
      if (Clock::now() - start > o.reconnect_for)
        throw Error(fmt::format("{}: no hl2ss long-throw server answered for {:.3g} s ({})", o.at.name(),
                                o.reconnect_for.count(), e.what()));
      if (!wait(delay, o)) throw Cancelled();
      delay = std::min(delay * 2, kBackoffMax);
    }
  }
}

}  // namespace

CaptureStats capture(const CaptureOptions& o) {
  RecordingWriter::refuse_existing(o.folder);  // before the headset is asked for anything
  const kit::Hl2ssCalibration cal = fetch_checked_calibration(o);
  RecordingWriter writer(o.folder, cal);
  CaptureStats st;
  auto last_frame = Clock::now();
  Seconds delay = o.backoff;
  std::uint64_t last_timestamp = 0;
  Frame f;
  bool outage = false;  // a loss was logged and no frame came since: one line per outage, not per try
  while (!st.cancelled) {
    std::optional<LongThrowClient> client;
    try {
      client.emplace(o.at, o.divisor, o.png_filter);
      for (;;) {
        bool got = false;
        try {
          got = !o.cancelled() && client->next(f, o.cancelled);
        } catch (const NetError&) {
          throw;
        } catch (const Error& e) {  // arrived whole but does not decode: the stream is still in step
          ++st.corrupt;
          o.log(fmt::format("skipped: {}", e.what()));
          continue;
        }
        if (!got) {
          st.cancelled = true;
          st.ended = "interrupted";
          break;
        }
        outage = false;
        last_frame = Clock::now();
        delay = o.backoff;
        if (!pose_valid(f.pose_stored)) {
          ++st.invalid_pose;
          continue;
        }
        if (f.timestamp <= last_timestamp) {
          ++st.duplicate;
          continue;
        }
        writer.add(f);
        last_timestamp = f.timestamp;
        if (o.on_frame) o.on_frame(f, cal);
        if (++st.frames == o.frames) {
          st.ended = fmt::format("{} frames recorded", st.frames);
          return st;
        }
      }
    } catch (const NetError& e) {
      if (client && !outage) {
        outage = true;
        ++st.reconnects;
        o.log(fmt::format("{}: connection lost ({}); reconnecting", o.at.name(), e.what()));
      }
    }
    if (st.cancelled) break;
    if (Clock::now() - last_frame > o.reconnect_for) {
      st.ended = fmt::format("no frame for {:.1f} s: the stream ended", o.reconnect_for.count());
      break;
    }
    if (!wait(delay, o)) {
      st.cancelled = true;
      st.ended = "interrupted";
      break;
    }
    delay = std::min(delay * 2, kBackoffMax);
  }
  if (st.frames == 0) {
    // A folder of a calibration and no frame is not a recording: it was empty or absent before, so it goes.
    std::filesystem::remove_all(o.folder);
    if (st.cancelled) throw Cancelled();
    throw Error(fmt::format("{}: no frame recorded ({} corrupt, {} with an invalid pose; {}): nothing written",
                            o.at.name(), st.corrupt, st.invalid_pose, st.ended));
  }
  return st;
}

}  // namespace cellmap::hl2ss
