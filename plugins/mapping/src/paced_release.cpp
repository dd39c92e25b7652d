#include "paced_release.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace cellmap::mapping {

namespace {

using Clock = std::chrono::steady_clock;
// How often a wait for the next frame looks at the stop: the walk's end is taken within this.
constexpr auto kStopPoll = std::chrono::milliseconds(10);

// Sleeps until `due`; false when the stop came first.
bool wait_until(Context& ctx, Clock::time_point due) {
  for (;;) {
    if (ctx.cancelled()) return false;
    const auto now = Clock::now();
    if (now >= due) return true;
    std::this_thread::sleep_for(std::min<Clock::duration>(kStopPoll, due - now));
  }
}

// `seq` without its frames, and with its first `n`: frame i still loads as the reader's frame i
// (mapping.take_frames does the same).
std::shared_ptr<const DepthSequence> first_frames(const DepthSequence& none, const DepthSequence& seq, std::size_t n) {
  auto out = std::make_shared<DepthSequence>(none);
  out->frames.assign(seq.frames.begin(), seq.frames.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

}  // namespace

void pace_param(ParamBinder& b, double& pace) {
  b.real("pace", pace, 0).range(0, 1000).with_unit("times the recorded rate")
      .describe("0: every frame at once (a batch run); else the frames one by one at their recorded times, this "
                "many times as fast (1: as recorded), the sequence so far emitted after each, so that `cellmap "
                "live` follows the recording as it follows a headset");
}

std::shared_ptr<const DepthSequence> release_paced(Context& ctx, const Output<DepthSequence>& port,
                                                   std::shared_ptr<const DepthSequence> seq, double pace,
                                                   double seconds_per_tick) {
  if (pace <= 0 || seq->frames.empty()) {
    ctx.output(port, seq);
    return seq;
  }
  const auto start = Clock::now();
  const std::int64_t t0 = seq->frames.front().timestamp;
  DepthSequence none = *seq;
  none.frames.clear();
  std::shared_ptr<const DepthSequence> released;
  for (std::size_t i = 0; i < seq->frames.size(); ++i) {
    const double at = static_cast<double>(seq->frames[i].timestamp - t0) * seconds_per_tick / pace;
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at));
    if (!wait_until(ctx, due)) break;
    released = i + 1 == seq->frames.size() ? seq : first_frames(none, *seq, i + 1);
    ctx.emit(port, released);
  }
  if (!released) throw Cancelled();
  // The very value last emitted: a live run then sees no further growth in the final one.
  ctx.output(port, released);
  return released;
}

}  // namespace cellmap::mapping
