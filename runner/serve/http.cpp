#include "http.hpp"

// Before httplib: it includes <resolv.h>, whose `_res` macro breaks Eigen's headers (the scene's transforms).
#include "session.hpp"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "access.hpp"
#include "session.hpp"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace cellmap::serve {

struct Http::Impl {
  httplib::Server server;
};

namespace {

void reply_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), "application/json");
}

// Debian's libjs-three (r111) when the npm copy was not installed.
fs::path three_dir(const fs::path& web) {
  const fs::path npm = web / "node_modules" / "three";
  if (fs::exists(npm / "build" / "three.module.js")) return npm;
  return "/usr/share/javascript/three";
}

}  // namespace

Http::Http(Session& session, const Access& access, const fs::path& web, std::size_t max_body)
    : impl_(std::make_unique<Impl>()) {
  auto& s = impl_->server;
  s.set_payload_max_length(max_body);
  s.set_file_extension_and_mimetype_mapping("js", "text/javascript");
  s.set_pre_routing_handler([&access](const httplib::Request& req, httplib::Response& res) {
    if (!access.host_ok(req.get_header_value("Host"))) {
      reply_json(res, 403, {{"error", "this server answers only to its own address"}});
      return httplib::Server::HandlerResponse::Handled;
    }
    // The decoded path: a control character (%00 would cut a file name short, so that /index.html%00.js is
    // index.html labelled as script) names no file of the page.
    if (std::any_of(req.path.begin(), req.path.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
      reply_json(res, 400, {{"error", "a control character in the path"}});
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  // What the server itself refuses (a body over the limit: 413; no such file: 404) says why, as the API does.
  s.set_error_handler([max_body](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string why = res.status == 413 ? "the body is over " + std::to_string(max_body >> 20) + " MiB"
                            : res.status == 404 ? "no such file"
                                                : "HTTP " + std::to_string(res.status);
    res.set_header("Cache-Control", "no-store");
    res.set_content(json{{"error", why}}.dump(), "application/json");
  });
  s.set_mount_point("/vendor/three", three_dir(web).string());
  s.set_mount_point("/", web.string());

  s.Get("/api/state", [&session](const httplib::Request&, httplib::Response& res) {
    reply_json(res, 200, session.state());
  });
  s.Get(R"(/api/buffer/(\w+))", [&session](const httplib::Request& req, httplib::Response& res) {
    auto scene = session.scene();
    auto it = scene ? scene->buffers.find(req.matches[1].str()) : decltype(scene->buffers.end()){};
    if (!scene || it == scene->buffers.end()) return reply_json(res, 404, {{"error", "no such buffer"}});
    // The URL carries the buffer's version, so a browser may keep it.
    res.set_header("Cache-Control", "max-age=3600, immutable");
    res.set_content(it->second->bytes, "application/octet-stream");
  });
  s.Get("/api/events", [&session](const httplib::Request&, httplib::Response& res) {
    auto seen = std::make_shared<std::uint64_t>(session.revision());
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider("text/event-stream", [&session, seen](std::size_t, httplib::DataSink& sink) {
      std::string msg = ": keep-alive\n\n";
      if (session.wait_change(*seen, std::chrono::seconds(15))) {
        const json st = session.state();
        *seen = st["revision"].get<std::uint64_t>();
        msg = "event: state\ndata: " + st.dump() + "\n\n";
      }
      return sink.write(msg.data(), msg.size());
    });
  });
  s.Post("/api/live/end", [&session, &access](const httplib::Request& req, httplib::Response& res) {
    if (!access.write_ok(req.get_header_value("Host"), req.get_header_value("X-Cellmap-Token")))
      return reply_json(res, 403, {{"error", "writes need the token printed when the server started"}});
    if (!session.end_walk()) return reply_json(res, 404, {{"error", "not a live run: there is no walk to end"}});
    reply_json(res, 202, {{"ending", true}});
  });
  s.Post("/api/save", [&session, &access](const httplib::Request& req, httplib::Response& res) {
    if (!access.write_ok(req.get_header_value("Host"), req.get_header_value("X-Cellmap-Token")))
      return reply_json(res, 403, {{"error", "writes need the token printed when the server started"}});
    // A cross-site form cannot send this type without the browser asking first, which this server refuses.
    if (req.get_header_value("Content-Type").rfind("application/json", 0) != 0)
      return reply_json(res, 415, {{"error", "send application/json"}});
    json body;
    try {
      body = json::parse(req.body);
    } catch (const std::exception& e) {
      return reply_json(res, 400, {{"error", std::string("not JSON: ") + e.what()}});
    }
    auto r = session.save(body);
    reply_json(res, r.status, r.body);
  });
}

Http::~Http() = default;

int Http::bind(const std::string& host, int port) {
  auto& s = impl_->server;
  if (port == 0) return s.bind_to_any_port(host);
  return s.bind_to_port(host, port) ? port : -1;
}

void Http::listen() { impl_->server.listen_after_bind(); }

void Http::stop() { impl_->server.stop(); }

}  // namespace cellmap::serve
