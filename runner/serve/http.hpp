#pragma once
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

namespace cellmap::serve {

class Session;
class Access;

// The HTTP side: the page and its three.js from the web folder, GET /api/state, GET /api/buffer/NAME,
// GET /api/events (server-sent events: the new state after each save), POST /api/save.
class Http {
 public:
  Http(Session& session, const Access& access, const std::filesystem::path& web_dir, std::size_t max_body);
  ~Http();
  int bind(const std::string& host, int port);  // the port bound, or -1
  void listen();                                // until stop()
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cellmap::serve
