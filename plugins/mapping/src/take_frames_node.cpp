#include "take_frames_node.hpp"

#include <fmt/format.h>

namespace cellmap::mapping {

NodeSpec TakeFramesNode::spec() {
  return NodeSpec("mapping.take_frames", "The first frames of a depth sequence: a walk cut short")
      .describe("Passes on the sequence's first `count` frames, in order; they still load lazily from the reader. "
                "Metrics frames (passed on), frames_in.")
      .input(kDepth, "posed depth frames from a reader")
      .output(kDepthOut, "its first `count` frames");
}

void TakeFramesNode::params(ParamBinder& b) {
  b.integer("count", count_, 0).range(0, 10000000).describe("frames passed on from the start; 0: all");
}

void TakeFramesNode::run(Context& ctx) {
  auto seq = ctx.input(kDepth);
  const std::size_t in = seq->frames.size();
  if (std::size_t(count_) > in)
    throw Error(fmt::format("mapping.take_frames: count {} is more than the sequence's {} frames", count_, in));
  ctx.metric("frames_in", static_cast<std::int64_t>(in));
  ctx.metric("frames", static_cast<std::int64_t>(count_ ? count_ : int(in)));
  if (count_ == 0 || std::size_t(count_) == in) {
    ctx.output(kDepthOut, std::move(seq));
    return;
  }
  auto first = std::make_shared<DepthSequence>(*seq);
  first->frames.resize(std::size_t(count_));  // frame i is still the reader's frame i: load() is unchanged
  ctx.output(kDepthOut, std::move(first));
}

}  // namespace cellmap::mapping
