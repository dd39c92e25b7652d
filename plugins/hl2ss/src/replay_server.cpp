#include "replay_server.hpp"

#include <fmt/format.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "client.hpp"
#include "spatial.hpp"

namespace cellmap::hl2ss {
namespace {
using Clock = std::chrono::steady_clock;
constexpr Seconds kPoll{0.1};  // how often the loops look at stop()
}  // namespace

std::vector<Fault> parse_faults(const std::string& text) {
  static const std::pair<const char*, Fault::Kind> kinds[] = {{"drop", Fault::drop},
                                                              {"corrupt_png", Fault::corrupt_png},
                                                              {"stall", Fault::stall},
                                                              {"invalid_pose", Fault::invalid_pose},
                                                              {"calibration_size", Fault::calibration_size}};
  std::vector<Fault> out;
  if (text == "none") return out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto at = item.find('@');
    const std::string name = item.substr(0, at);
    Fault f;
    bool known = false;
    for (const auto& [n, k] : kinds)
      if (name == n) f.kind = k, known = true;
    if (!known)
      throw Error(fmt::format("fault '{}': expected drop, corrupt_png, stall or invalid_pose @FRAME, or "
                              "calibration_size", item));
    if ((f.kind == Fault::calibration_size) != (at == std::string::npos))
      throw Error(fmt::format("fault '{}': {}", item, f.kind == Fault::calibration_size
                                                          ? "calibration_size takes no frame"
                                                          : "needs the frame it strikes, e.g. drop@5"));
    if (at != std::string::npos) {
      const std::string n = item.substr(at + 1);
      if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos)
        throw Error(fmt::format("fault '{}': '{}' is not a frame index", item, n));
      f.frame = std::stoul(n);
    }
    out.push_back(f);
  }
  return out;
}

ReplayServer::ReplayServer(ReplaySource source, ReplayOptions options)
    : src_(std::move(source)), opt_(std::move(options)), frames_(opt_.port), meshes_(opt_.mesh_port) {
  if (src_.frames == 0) throw Error("replay: the recording has no frames");
  if (src_.timestamps.size() != src_.frames) throw Error("replay: one timestamp per frame expected");
}

Fault* ReplayServer::fault_at(Fault::Kind kind, std::size_t frame) {
  for (auto& f : opt_.faults)
    if (!f.fired && f.kind == kind && (kind == Fault::calibration_size || f.frame == frame)) return &f;
  return nullptr;
}

ReplayStats ReplayServer::serve() {
  std::thread meshes([this] { serve_meshes(); });
  auto idle_since = Clock::now();
  while (!stop_) {
    Socket c = frames_.accept(kPoll);
    if (!c.valid()) {
      if (done_ && Clock::now() - idle_since > opt_.linger) break;
      continue;
    }
    ++stats_.connections;
    try {
      serve_client(c);
    } catch (const Error& e) {  // the client went away or sent nonsense: serve the next one
      opt_.log(fmt::format("replay: client: {}", e.what()));
    }
    idle_since = Clock::now();
  }
  stop_ = true;
  meshes.join();
  stats_.meshes_sent = meshes_sent_;
  for (const auto& f : opt_.faults) stats_.faults_fired += f.fired;
  return stats_;
}

void ReplayServer::serve_client(Socket& c) {
  std::uint8_t mode = 0;
  c.recv_exact(&mode, 1, opt_.timeout);
  if (mode == kModeCalibration) return send_calibration(c);
  if (mode != kModeFrames && mode != kModeFramesWithPose) throw Error(fmt::format("mode {} is not served", mode));
  unsigned char rest[5];
  c.recv_exact(rest, sizeof rest, opt_.timeout);
  Reader r(rest, sizeof rest, "frames request");
  const std::uint8_t divisor = r.u8();
  const std::uint32_t filter = r.u32();
  if (divisor == 0 || filter > 6) throw Error(fmt::format("divisor {} or PNG filter {} refused", divisor, filter));
  if (mode == kModeFrames) throw Error("mode 0 (frames without poses) is not served: the map needs the poses");
  if (done_) return;  // the recording is over: the connection closes at once, as a finished stream's does
  stream(c, divisor, filter);
}

void ReplayServer::send_calibration(Socket& c) {
  std::size_t floats = src_.calibration.size();
  if (Fault* f = fault_at(Fault::calibration_size, 0)) {
    f->fired = true;
    floats -= kWidth;  // one row short: the layout of a 319-row sensor, which no client may accept
    opt_.log("replay: fault: calibration one row short");
  }
  Writer w;
  for (std::size_t i = 0; i < floats; ++i) w.f32(src_.calibration[i]);
  c.send_all(w.data(), opt_.timeout);
}

void ReplayServer::stream(Socket& c, std::uint8_t divisor, std::uint32_t filter) {
  // Frame times count from where this connection (or loop) started: a reconnect restarts the clock.
  auto start = Clock::now();
  std::size_t first = next_;
  const std::uint64_t span = src_.timestamps.back() - src_.timestamps.front();
  const std::uint64_t period = src_.frames > 1 ? span / (src_.frames - 1) : 2'000'000;
  Frame f;
  while (!stop_) {
    if (next_ == src_.frames) {
      if (++loop_ >= opt_.loops) {
        done_ = true;
        return;
      }
      next_ = first = 0;
      start = Clock::now() + std::chrono::duration_cast<Clock::duration>(Seconds(period * 1e-7));
    }
    const std::size_t i = next_;
    if (i % divisor != 0) {
      ++next_;
      continue;
    }
    const double due = opt_.rate > 0 ? static_cast<double>(i - first) / opt_.rate
                                     : static_cast<double>(src_.timestamps[i] - src_.timestamps[first]) * 1e-7;
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(Seconds(due)));
    Bytes payload;
    frame_payload(i, filter, f, payload);
    f.timestamp = src_.timestamps[i] + static_cast<std::uint64_t>(loop_) * (span + period);
    if (Fault* x = fault_at(Fault::invalid_pose, i)) {
      x->fired = true;
      f.pose_stored(3, 3) = 0.0f;
      opt_.log(fmt::format("replay: fault: frame {} with an invalid pose", i));
    }
    if (Fault* x = fault_at(Fault::corrupt_png, i)) {
      x->fired = true;
      for (std::size_t k = payload.size() / 2; k < payload.size() / 2 + 16; ++k) payload[k] ^= 0x5a;
      opt_.log(fmt::format("replay: fault: frame {} with a corrupt PNG", i));
    }
    Writer w;
    w.u64(f.timestamp).u32(static_cast<std::uint32_t>(payload.size()));
    w.bytes(payload.data(), payload.size());
    for (int k = 0; k < 16; ++k) w.f32(f.pose_stored(k / 4, k % 4));
    const Bytes& packet = w.data();
    Fault* cut = fault_at(Fault::drop, i);
    if (!cut) cut = fault_at(Fault::stall, i);
    if (cut) {
      cut->fired = true;
      c.send_all(packet.data(), packet.size() / 2, opt_.timeout);
      opt_.log(fmt::format("replay: fault: frame {} {}", i, cut->kind == Fault::drop ? "dropped mid-packet"
                                                                                    : "stalled mid-packet"));
      if (cut->kind == Fault::stall)
        for (auto until = Clock::now() + opt_.stall; !stop_ && Clock::now() < until;)
          if (c.wait_closed(kPoll)) break;
      return;  // the frame is sent again, whole, to the next connection
    }
    c.send_all(packet, opt_.timeout);
    ++next_;
    ++stats_.frames_sent;
  }
}

void ReplayServer::frame_payload(std::size_t i, std::uint32_t filter, Frame& f, Bytes& payload) {
  // Up to this much is kept (a 3,000-frame walk's payloads are about 400 MB; the demo walk's 17 MB).
  constexpr std::size_t kKeep = std::size_t{512} << 20;
  if (encoded_.size() != src_.frames || encoded_filter_ != filter) {
    encoded_.assign(src_.frames, std::nullopt);
    encoded_filter_ = filter;
    encoded_bytes_ = 0;
  }
  if (const auto& e = encoded_[i]) {
    payload = e->payload;
    f.pose_stored = e->pose_stored;
    return;
  }
  src_.load(i, f);
  payload = encode_payload(f, filter);
  if (encoded_bytes_ + payload.size() <= kKeep) {
    encoded_[i] = Encoded{payload, f.pose_stored};
    encoded_bytes_ += payload.size();
  }
}

void ReplayServer::serve_meshes() {
  while (!stop_) {
    Socket c = meshes_.accept(kPoll);
    if (!c.valid()) continue;
    try {
      serve_mesh_client(c);
    } catch (const Error& e) {
      opt_.log(fmt::format("replay: spatial mapping client: {}", e.what()));
    }
  }
}

void ReplayServer::serve_mesh_client(Socket& c) {
  static const SurfaceId kId = {'c', 'e', 'l', 'l', 'm', 'a', 'p', '-', 'r', 'e', 'p', 'l', 'a', 'y', 0, 1};
  const bool have = src_.mesh && !src_.mesh->triangles.empty();
  while (!stop_) {
    std::uint8_t command = 0;
    try {
      c.recv_exact(&command, 1, opt_.timeout);
    } catch (const NetError&) {
      return;  // the client is done
    }
    if (command == kSetVolumes) {
      // Every volume sees the one surface: the replay's mesh is what the device would have mapped.
      unsigned char count = 0;
      c.recv_exact(&count, 1, opt_.timeout);
      for (int v = 0; v < count; ++v) {
        unsigned char kind_bytes[4];
        c.recv_exact(kind_bytes, 4, opt_.timeout);
        const std::uint32_t kind = Reader(kind_bytes, 4, "volume").u32();
        static const std::size_t floats[] = {6, 24, 10, 4};  // box, frustum, oriented box, sphere
        if (kind > 3) throw Error(fmt::format("volume kind {} unknown", kind));
        Bytes skip(floats[kind] * 4);
        c.recv_exact(skip.data(), skip.size(), opt_.timeout);
      }
    } else if (command == kListSurfaces) {
      Writer w;
      w.u32(have ? 1 : 0);
      if (have) w.bytes(kId.data(), kId.size()).u64(133'000'000'000'000'000ull);  // a FILETIME in 2022
      c.send_all(w.data(), opt_.timeout);
    } else if (command == kGetMeshes) {
      unsigned char count_bytes[4];
      c.recv_exact(count_bytes, 4, opt_.timeout);
      const std::uint32_t count = Reader(count_bytes, 4, "tasks").u32();
      if (count > 1000) throw Error(fmt::format("{} mesh tasks", count));
      for (std::uint32_t t = 0; t < count; ++t) {
        unsigned char task[40];
        c.recv_exact(task, sizeof task, opt_.timeout);
        Reader r(task + 16, 24, "task");
        r.f64();
        const std::uint32_t vf = r.u32(), inf = r.u32(), nf = r.u32();
        SurfaceMesh m;
        if (have && std::equal(kId.begin(), kId.end(), task)) {
          m = encode_surface(*src_.mesh, vf, inf, src_.mesh->vertex_normals.empty() ? 0 : nf);
        } else {
          m.status = 1;  // no such surface
        }
        m.index = t;
        Writer w;
        write_mesh_header(w, m);
        w.bytes(m.vertices.data(), m.vertices.size()).bytes(m.indices.data(), m.indices.size());
        w.bytes(m.normals.data(), m.normals.size());
        c.send_all(w.data(), opt_.timeout);
        ++meshes_sent_;
      }
    } else {
      throw Error(fmt::format("spatial mapping command {} unknown", command));
    }
  }
}

}  // namespace cellmap::hl2ss
