#include "client.hpp"

#include <fmt/format.h>

#include "spatial.hpp"

namespace cellmap::hl2ss {

kit::Hl2ssCalibration fetch_calibration(const Endpoint& at) {
  const std::string what = "calibration from " + at.name();
  Socket s = Socket::connect(at.host, at.port, at.timeout);
  s.send_all(frames_request(kModeCalibration, 1, kPngFilterPaeth).data(), 1, at.timeout);
  Bytes bytes(kCalibrationFloats * 4);
  std::size_t got = 0;
  try {
    s.recv_exact(bytes.data(), bytes.size(), at.timeout, &got);
  } catch (const NetError& e) {
    if (e.kind != NetError::closed) throw NetError(e.kind, what + ": " + e.what());
    bytes.resize(got - got % 4);  // a short reply: refused below with its size
  }
  // A longer reply than the layout is as wrong as a shorter one.
  if (bytes.size() == kCalibrationFloats * 4 && s.more_data(Seconds(0.2)))
    throw Error(fmt::format("{}: more than {} bytes (a calibration for another sensor?)", what,
                            kCalibrationFloats * 4));
  std::vector<float> floats(bytes.size() / 4);
  Reader r(bytes.data(), bytes.size(), what);
  for (auto& f : floats) f = r.f32();
  return calibration_from_reply(floats, what);
}

LongThrowClient::LongThrowClient(const Endpoint& at, std::uint8_t divisor, std::uint32_t png_filter)
    : at_(at), socket_(Socket::connect(at.host, at.port, at.timeout)) {
  socket_.send_all(frames_request(kModeFramesWithPose, divisor, png_filter), at.timeout);
}

bool LongThrowClient::next(Frame& out, const std::function<bool()>& stop) {
  if (stop) {
    // The packet's first byte, in steps short enough that a stop is seen at once; the packet then reads whole.
    constexpr Seconds kStep{0.01};
    Seconds waited{0};
    while (!socket_.readable(kStep)) {
      if (stop()) return false;
      waited += kStep;
      if (waited >= at_.timeout)
        throw NetError(NetError::timeout,
                       fmt::format("no data for {:.1f} s (0 of {} bytes)", at_.timeout.count(), kHeaderBytes));
    }
    if (stop()) return false;
  }
  unsigned char head[kHeaderBytes];
  socket_.recv_exact(head, sizeof head, at_.timeout);
  Reader r(head, sizeof head, at_.name());
  out.timestamp = r.u64();
  const std::uint32_t size = r.u32();
  // A size no frame can have means the stream is out of step: nothing after it can be trusted.
  if (size > kMaxPayload)
    throw NetError(NetError::other, fmt::format("{}: packet of {} bytes (at most {})", at_.name(), size, kMaxPayload));
  payload_.resize(size);
  socket_.recv_exact(payload_.data(), size, at_.timeout);
  unsigned char pose[kPoseBytes];
  socket_.recv_exact(pose, sizeof pose, at_.timeout);
  Reader rp(pose, sizeof pose, at_.name() + " pose");
  for (int k = 0; k < 16; ++k) out.pose_stored(k / 4, k % 4) = rp.f32();
  decode_payload(payload_.data(), payload_.size(), fmt::format("{} frame {}", at_.name(), out.timestamp), out);
  return true;
}

namespace {
// A blob larger than this is not a surface of a room (hl2ss meshes are a few MB at most).
constexpr std::size_t kMaxBlob = 256u << 20;
}  // namespace

std::shared_ptr<TriangleMesh> fetch_surfaces(const Endpoint& at, const Volume& volume, double triangles_per_m3) {
  const std::string what = "spatial mapping " + at.name();
  Socket s = Socket::connect(at.host, at.port, at.timeout);
  Writer set;
  set.u8(kSetVolumes).u8(1).u32(kVolumeBox);
  for (int k = 0; k < 3; ++k) set.f32(volume.center[k]);
  for (int k = 0; k < 3; ++k) set.f32(volume.extents[k]);
  set.u8(kListSurfaces);
  s.send_all(set.data(), at.timeout);
  unsigned char count_bytes[4];
  s.recv_exact(count_bytes, 4, at.timeout);
  const std::uint32_t count = Reader(count_bytes, 4, what).u32();
  if (count > 100000) throw Error(fmt::format("{}: {} surfaces listed", what, count));
  Bytes infos(count * kSurfaceInfoBytes);
  s.recv_exact(infos.data(), infos.size(), at.timeout);
  Writer get;
  get.u8(kGetMeshes).u32(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    get.bytes(&infos[i * kSurfaceInfoBytes], 16).f64(triangles_per_m3).u32(kSnorm16x4).u32(kUint32).u32(kSnorm8x4)
        .u32(0);
  }
  s.send_all(get.data(), at.timeout);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->frame = "world";
  for (std::uint32_t i = 0; i < count; ++i) {
    unsigned char head[kMeshHeaderBytes];
    s.recv_exact(head, sizeof head, at.timeout);
    Reader r(head, sizeof head, what);
    std::array<std::uint32_t, 3> blobs{};
    SurfaceMesh m = read_mesh_header(r, blobs);
    m.vertex_format = kSnorm16x4, m.index_format = kUint32, m.normal_format = kSnorm8x4;
    if (blobs[0] > kMaxBlob || blobs[1] > kMaxBlob || blobs[2] > kMaxBlob)
      throw Error(fmt::format("{}: surface {} has blobs of {}, {}, {} bytes", what, m.index, blobs[0], blobs[1],
                              blobs[2]));
    m.vertices.resize(blobs[0]);
    m.indices.resize(blobs[1]);
    m.normals.resize(blobs[2]);
    s.recv_exact(m.vertices.data(), m.vertices.size(), at.timeout);
    s.recv_exact(m.indices.data(), m.indices.size(), at.timeout);
    s.recv_exact(m.normals.data(), m.normals.size(), at.timeout);
    if (m.status != 0) continue;  // the device could not compute this surface now: it has no mesh to give
    const std::string name = fmt::format("surface_{}", i);
    mesh->group_names.push_back(name);
    decode_surface(m, what + " " + name, static_cast<std::uint32_t>(mesh->group_names.size() - 1), *mesh);
  }
  if (mesh->vertex_normals.size() != mesh->vertices.size()) mesh->vertex_normals.clear();
  mesh->check_consistent(what);
  return mesh;
}

}  // namespace cellmap::hl2ss
