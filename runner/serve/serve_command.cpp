#include "serve_command.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "access.hpp"
#include "http.hpp"
#include "session.hpp"

namespace fs = std::filesystem;

namespace cellmap::serve {

void add_serve_options(CLI::App& cmd, ServeOptions& opt) {
  cmd.add_option("--host", opt.host, "Address to listen on; any but 127.0.0.1, ::1 or localhost needs the printed token to write")
      ->capture_default_str();
  cmd.add_option("--port", opt.port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd.add_option("--web", opt.web_dir, "Folder of the editor page (default: the installed one)")->check(CLI::ExistingDirectory);
  cmd.add_option("--max-map-points", opt.max_map_points, "The map cloud is decimated to at most this many points for display")
      ->check(CLI::Range(std::size_t{1000}, std::size_t{50'000'000}))->capture_default_str();
  cmd.add_option("--max-robot-triangles", opt.max_robot_triangles,
                 "The robot's surface (its URDF's meshes and primitives) is decimated to at most this many triangles for display")
      ->check(CLI::Range(std::size_t{100}, std::size_t{5'000'000}))->capture_default_str();
}

namespace {

fs::path find_web_dir(const ServeOptions& opt) {
  if (!opt.web_dir.empty()) return opt.web_dir;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "cellmap" / "web";
    if (fs::exists(installed / "index.html")) return installed;
  }
  return CELLMAP_WEB_SOURCE_DIR;
}

}  // namespace

int serve(engine::Engine& engine, const engine::RunRequest& req, const ServeOptions& opt) {
  SceneOptions scene;
  scene.max_map_points = opt.max_map_points;
  scene.max_robot_triangles = opt.max_robot_triangles;
  Session session(engine, req, scene);
  try {
    session.start();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return engine::kExitFailed;
  }
  return serve_session(session, opt, "cellmap serve");
}

int serve_session(Session& session, const ServeOptions& opt, const std::string& name) {
  const fs::path web = find_web_dir(opt);
  Access access(opt.host, opt.port);  // Http keeps a reference: the port is set once bound
  Http http(session, access, web, opt.max_body);
  const int port = http.bind(opt.host, opt.port);
  if (port < 0) {
    std::cerr << "error: cannot listen on " << opt.host << ":" << opt.port << "\n";
    return engine::kExitFailed;
  }
  access.set_port(port);
  const std::string shown = opt.host.find(':') != std::string::npos ? "[" + opt.host + "]" : opt.host;
  std::cout << name << ": http://" << shown << ":" << port << "/"
            << (access.loopback() ? "" : "?token=" + access.token()) << "\n";
  if (!access.loopback()) std::cout << "token: " << access.token() << " (needed on every write)\n";
  std::cout << "writes: ";
  for (const auto* f : {&session.files().edits, &session.files().zones, &session.files().seed})
    if (!f->empty()) std::cout << f->string() << " ";
  std::cout << "\n" << std::flush;
  // SIGINT asks the engine to cancel (the runner's handler); stop serving then.
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    while (!engine::cancel_requested() && !done.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    session.stop();
    http.stop();
  });
  http.listen();
  done = true;
  watcher.join();
  return engine::kExitOk;
}

}  // namespace cellmap::serve
