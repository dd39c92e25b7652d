// cellmap: runs, checks and explains graphs of plugin nodes.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cellmap/engine/engine.hpp"
#include "cellmap/engine/node_cache.hpp"
#include "cellmap/version.hpp"
#include "new_cell.hpp"
#include "live.hpp"
#include "replay.hpp"
#include "serve/serve_command.hpp"

namespace fs = std::filesystem;
using cellmap::engine::Engine;

namespace {

void on_signal(int) {
  if (cellmap::engine::request_cancel()) _exit(cellmap::engine::kExitInterrupted);
  const char msg[] = "\ninterrupt: stopping after the running nodes; press again to abort\n";
  (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
}

std::vector<std::pair<std::string, std::string>> parse_sets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw CLI::ValidationError("--set", "expects name=value, got '" + s + "'");
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

// Here, not in new_cell.cpp: CLI11 is header-only and costs 8 s of compile in every file that includes it.
CLI::App* add_new_cell_command(CLI::App& app, cellmap::runner::NewCellOptions& o) {
  auto* c = app.add_subcommand("new-cell",
                               "Write a folder with a graph for your cell (the shipped raw-depth, mesh or mesh-with-frames pipeline), "
                               "its robot, a seed to fill in and empty zone and edit files; then validate it");
  c->add_option("--urdf", o.urdf, "The robot's URDF")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--recording", o.recording, "A StreamRecorder recording folder (raw-depth mapping)")
      ->check(CLI::ExistingDirectory);
  c->add_option("--mesh", o.mesh,
                "A Device Portal spatial-mapping mesh, OBJ (mesh-sampled mapping; with --recording of the same "
                "session: the mesh as the workspace, the robot referenced in the recording's depth frames)")
      ->check(CLI::ExistingFile);
  c->add_option("--base", o.base,
                "The link the robot stands on, whose frame the workspace, zones and edits are in (default: the "
                "URDF's root, or its one fixed child when the root is a bare world link)");
  c->add_option("--joint", o.joints, "A joint value as the robot stood during the recording: NAME=RADIANS (repeatable)");
  c->add_option("--package", o.packages,
                "Where a ROS package of the URDF's package:// mesh URIs is: NAME=FOLDER (repeatable; "
                "ROS_PACKAGE_PATH is searched after these)");
  c->add_option("--seed", o.seed,
                "The seed pose in the map: X Y Z YAW_DEGREES, or X Y Z ROLL PITCH YAW in degrees about the map's fixed "
                "axes for a robot hanging or on a wall (default: a placeholder to fill in)")
      ->expected(4, 6);
  c->add_option("--out", o.out, "The cell folder to write")->required();
  c->add_flag("--force", o.force, "Replace files of an earlier new-cell in that folder");
  return c;
}

CLI::App* add_replay_command(CLI::App& app, cellmap::runner::ReplayArgs& o) {
  auto* c = app.add_subcommand("replay", "Serve a recording over hl2ss's protocol on 127.0.0.1, as a HoloLens 2 "
                                         "running hl2ss would (docs/live.md)");
  c->add_option("recording", o.recording, "A StreamRecorder recording folder, or a simulated cell's output folder")
      ->required()->check(CLI::ExistingDirectory);
  c->add_option("--mesh", o.mesh, "A spatial-mapping mesh (OBJ) to serve as one surface")->check(CLI::ExistingFile);
  c->add_option("--port", o.port, "Long-throw port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  c->add_option("--mesh-port", o.mesh_port, "Spatial-mapping port (0: any free port)")->check(CLI::Range(0, 65535))
      ->capture_default_str();
  c->add_option("--rate", o.rate, "Frames per second (0: the recording's own rate)")->check(CLI::Range(0.0, 1000.0));
  c->add_option("--loops", o.loops, "Times through the recording")->check(CLI::Range(1, 100000));
  c->add_option("--linger", o.linger, "Seconds to keep serving after the last frame")->check(CLI::Range(0.0, 3600.0));
  c->add_option("--fault", o.faults, "drop@N, stall@N, corrupt_png@N, invalid_pose@N or calibration_size (repeatable)");
  return c;
}

// The first word that is not an option must name a command: CLI11 alone would take an unknown one for a stray
// argument and answer "A subcommand is required" (and with --help print the main help, exit 0).
bool unknown_command(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plugin-path") {
      ++i;
      continue;
    }
    if (!a.empty() && a[0] == '-') continue;
    const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
    std::string names;
    for (const auto* c : commands) {
      if (c->check_name(a)) return false;
      names += (names.empty() ? "" : ", ") + c->get_name();
    }
    std::cerr << "error: unknown command '" << a << "' (the commands: " << names << "; see cellmap --help)\n";
    return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cellmap " CELLMAP_VERSION
               ": turns a head-mounted display's recording into a robot work cell.\n"
               "Runs YAML graphs of plugin nodes; see `cellmap plugins` and `cellmap describe TYPE`."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("cellmap ") + CELLMAP_VERSION + " (" + CELLMAP_BUILD_FINGERPRINT + ")");
  std::vector<std::string> plugin_paths;
  bool verbose = false, quiet = false;
  app.add_option("--plugin-path", plugin_paths, "Folder of plugin libraries, searched before CELLMAP_PLUGIN_PATH and the installed folder (repeatable)")
      ->check(CLI::ExistingDirectory);
  app.add_flag("-v,--verbose", verbose, "Log debug messages");
  app.add_flag("-q,--quiet", quiet, "Log warnings and errors only");

  std::string graph;
  std::vector<std::string> sets;
  std::string out_dir;
  int jobs = 0;
  auto add_graph_opts = [&](CLI::App* c, bool with_out) {
    c->add_option("graph", graph, "Graph file (YAML)")->required()->check(CLI::ExistingFile);
    c->add_option("--set", sets, "Override a graph parameter: name=value (repeatable)");
    if (with_out) {
      c->add_option("--out", out_dir, "Output folder (default ./cellmap-out/<graph name>)");
      c->add_option("-j,--jobs", jobs, "Threads for the whole run (default: every core)")->check(CLI::Range(1, 1024));
    }
  };
  auto* run = app.add_subcommand("run", "Validate a graph, then run it and write its outputs and run-report.json");
  add_graph_opts(run, true);
  std::string cache_dir;
  run->add_option("--cache", cache_dir, "Keep nodes' values in this folder and reuse them while a node's type, "
                  "parameters and inputs are unchanged");
  bool profile = false;
  run->add_flag("--profile", profile, "After the run, print the nodes by time with their share, CPU/wall and the phases of the slow ones");
  auto* validate = app.add_subcommand("validate", "Check a graph without running it (exit 2 and one line per error)");
  add_graph_opts(validate, false);
  auto* dot = app.add_subcommand("dot", "Print a graph as Graphviz dot");
  add_graph_opts(dot, false);
  auto* plugins = app.add_subcommand("plugins", "List every node type with its summary and the plugin it came from");
  std::string type;
  auto* describe = app.add_subcommand("describe", "Print a node type's ports and parameters (type, default, range, unit)");
  describe->add_option("type", type, "Node type, as `cellmap plugins` lists them")->required();
  bool markdown = false;
  describe->add_flag("--markdown", markdown, "Only the parameter table, in Markdown (what a plugin README shows)");
  auto* schema = app.add_subcommand("schema", "Print a JSON Schema of graphs for the loaded plugins (for editors)");
  std::string check_dir;
  bool measure = false;
  auto* check = app.add_subcommand("check", "Run every *.fixture.yaml below a folder (or one fixture) and report pass or fail");
  check->add_option("dir", check_dir, "Folder of fixtures, or one *.fixture.yaml")->required()->check(CLI::ExistingPath);
  check->add_option("-j,--jobs", jobs, "Threads for each run")->check(CLI::Range(1, 1024));
  check->add_flag("--measure", measure, "Also print every bounded figure now beside its 'measured' value (docs/fixtures.md)");
  std::string recover_dir;
  auto* recover = app.add_subcommand("recover", "Put back the earlier outputs a killed run was replacing, and remove its temp files");
  recover->add_option("dir", recover_dir, "Output folder (cellmap run does this itself for its --out)")
      ->required()->check(CLI::ExistingDirectory);
  cellmap::runner::NewCellOptions cell;
  auto* new_cell = add_new_cell_command(app, cell);
  cellmap::runner::ReplayArgs replay_args;
  auto* replay = add_replay_command(app, replay_args);

  cellmap::serve::ServeOptions serve_opt;
  auto* serve = app.add_subcommand("serve", "Run a graph, then serve a page that shows and edits the cell, re-running on save");
  add_graph_opts(serve, true);
  cellmap::serve::add_serve_options(*serve, serve_opt);

  cellmap::runner::LiveArgs live_args;
  auto* live = app.add_subcommand("live", "Map while the person walks: a graph with a live source (a HoloLens 2 over hl2ss "
                                          "with --hl2ss, or a recording replayed at its pace), the rest of the graph "
                                          "re-run on a schedule, the editor page following");
  add_graph_opts(live, true);
  cellmap::runner::add_live_options(*live, live_args);

  if (unknown_command(app, argc, argv)) return cellmap::engine::kExitInvalid;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad argument (a missing graph file, say) is the caller's input: exit 2.
    return app.exit(e) == 0 ? 0 : cellmap::engine::kExitInvalid;
  }

  auto logger = spdlog::stderr_color_mt("cellmap");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] %^%l%$ %v");
  spdlog::set_level(verbose ? spdlog::level::debug : quiet ? spdlog::level::warn : spdlog::level::info);

  std::vector<fs::path> explicit_dirs(plugin_paths.begin(), plugin_paths.end());
  // Fixtures run in child runners, and recovery touches only files: neither loads a plugin.
  if (check->parsed()) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return Engine::check(check_dir, ec ? fs::path(argv[0]) : self, explicit_dirs, jobs, measure, std::cout);
  }
  if (recover->parsed()) return Engine::recover(recover_dir, std::cout, std::cerr);
  // OpenMP's default lets each idle worker spin for a while after a parallel region. The engine runs
  // independent nodes side by side, each with its own team, so spinning workers take the cores from the nodes
  // still running: the editor's saves lost a third of their CPU samples to it, and the raw-depth job on the
  // 144-frame cell took 1.43 s (median of 5) against 1.27 s with passive waiting, alternated in one run. A user's
  // own OMP_WAIT_POLICY wins. libgomp reads it when the first plugin that uses it is loaded, below.
  setenv("OMP_WAIT_POLICY", "passive", 0);
  if (serve->parsed() || live->parsed()) {
#ifdef __GLIBC__
    // Each save re-runs the same nodes on trees and clouds of the same sizes. With glibc's defaults their blocks
    // go back to the kernel after every run (large ones are mmap'd, the heap's top is trimmed) and are faulted in
    // again by the next: page faults and fresh mallocs were a fifth of a save's CPU (60 ms instead of 80 ms per
    // save on the demo cell). The process holds its graph's cache anyway; keeping its peak heap is the cost.
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  }
  Engine engine(cellmap::engine::plugin_search_path(explicit_dirs));
  if (!plugins->parsed())
    for (const auto& w : engine.load_warnings()) spdlog::warn("{}", w);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  try {
    cellmap::engine::RunRequest req;
    req.graph = graph;
    req.sets = parse_sets(sets);
    req.out_dir = out_dir;
    req.jobs = jobs;
    req.profile = profile;
    if (run->parsed() && !cache_dir.empty()) {
      cellmap::engine::NodeCache cache{fs::path(cache_dir)};
      cellmap::engine::RunHooks hooks;
      hooks.cache = &cache;
      return engine.run(req, std::cout, std::cerr, hooks);
    }
    if (run->parsed()) return engine.run(req, std::cout, std::cerr);
    if (new_cell->parsed()) {
      // The robot sub-graph run once before the cell is written: its URDF's errors now, and nothing written.
      // Its errors name the file as the cell will hold it, not the trial folder that is gone when they are read.
      const auto load_robot = [&](const fs::path& robot, const fs::path& in_cell) {
        cellmap::engine::RunRequest r;
        r.graph = robot;
        r.out_dir = robot.parent_path() / "out";
        r.jobs = req.jobs;
        std::ostringstream table, errors;
        const bool ok = engine.run(r, table, errors) == 0;
        std::string text = errors.str();
        const std::string from = robot.string(), to = in_cell.string();
        for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
          text.replace(at, from.size(), to);
        std::cerr << text;
        return ok;
      };
      req.graph = cellmap::runner::write_new_cell(cell, std::cout, load_robot);
      req.validate_only = true;
      const int rc = engine.run(req, std::cout, std::cerr);
      if (rc == 0)
        std::cout << "next: fill in " << (req.graph.parent_path() / "seed.yaml").string() << ", then\n  cellmap run "
                  << req.graph.string() << " --out " << (req.graph.parent_path() / "out").string() << "\n";
      return rc;
    }
    if (serve->parsed()) return cellmap::serve::serve(engine, req, serve_opt);
    if (live->parsed()) return cellmap::runner::live(engine, req, live_args);
    if (replay->parsed()) return engine.run(cellmap::runner::replay_request(replay_args), std::cout, std::cerr);
    if (validate->parsed()) {
      req.validate_only = true;
      return engine.run(req, std::cout, std::cerr);
    }
    if (dot->parsed()) return engine.dot(req, std::cout, std::cerr);
    if (plugins->parsed()) return engine.list_plugins(std::cout, std::cerr);
    if (describe->parsed()) return engine.describe(type, std::cout, std::cerr, markdown);
    if (schema->parsed()) return engine.schema(std::cout);
  } catch (const CLI::ValidationError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cellmap::engine::kExitInvalid;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cellmap::engine::kExitFailed;
  }
  return 0;
}
