#pragma once
// `cellmap live`: a graph with a live source (NodeSpec::live_source) run while the person walks: frames fused as they
// arrive, the rest of the graph on a schedule, the editor page following (docs/live.md).
#include <CLI/CLI.hpp>

#include <string>

#include "cellmap/engine/engine.hpp"
#include "serve/serve_command.hpp"

namespace cellmap::runner {

struct LiveArgs {
  std::string hl2ss;     // HOST[:PORT], set as the graph's host and port parameters
  double period = 1.0;   // seconds between scheduled passes
  bool no_serve = false; // map until the walk ends, write the last pass and exit
  serve::ServeOptions serve;
};

// The command's own options (the graph, --set, --out and -j are the runner's).
void add_live_options(CLI::App& cmd, LiveArgs& a);

// Runs the live graph; returns the runner's exit status. Writes live-report.json beside the outputs.
int live(engine::Engine& engine, engine::RunRequest req, const LiveArgs& a);

}  // namespace cellmap::runner
