#pragma once
#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

#include "cellmap/engine/engine.hpp"

namespace cellmap::serve {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string web_dir;                  // empty: the installed page, else the source tree's
  std::size_t max_map_points = 500'000;
  std::size_t max_robot_triangles = 50'000;
  std::size_t max_body = 4u << 20;      // bytes of one request body
};

// `cellmap serve`'s own options (the graph, --set and --out are the runner's).
void add_serve_options(CLI::App& cmd, ServeOptions& opt);

// Runs the graph, then serves the editor page until interrupted. Returns the runner's exit status.
int serve(engine::Engine& engine, const engine::RunRequest& req, const ServeOptions& opt);

class Session;
// Serves a started session's page until interrupted, printing the address as `name`'s.
int serve_session(Session& session, const ServeOptions& opt, const std::string& name);

}  // namespace cellmap::serve
