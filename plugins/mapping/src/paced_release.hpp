#pragma once
// A recording's frames released as the walk that made it released them (docs/live.md, "Following a recording"),
// so a recording reader can be the live source of `cellmap live`. The readers share it: one parameter, one loop.
#include <memory>

#include "cellmap/sdk.hpp"
#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// `pace`: 0 (the default) publishes the recording at once, as a batch run reads it; otherwise frame i comes
// (t_i - t_0) / pace after the first, t in the recording's own time.
void pace_param(ParamBinder& b, double& pace);

// Publishes `seq` on `port` and returns what it published. With pace 0 that is all of it, at once. Otherwise each
// frame in turn, at its time, is added to the sequence so far, which is emitted (Context::emit: a live run's
// per-frame nodes take it in); the stop (Context::cancelled: the person ended the walk, or an interrupt) ends the
// release at once, and the sequence so far is the output. `seconds_per_tick` turns a frame's timestamp into
// seconds. Throws Cancelled when stopped before the first frame.
std::shared_ptr<const DepthSequence> release_paced(Context& ctx, const Output<DepthSequence>& port,
                                                   std::shared_ptr<const DepthSequence> seq, double pace,
                                                   double seconds_per_tick);

}  // namespace cellmap::mapping
