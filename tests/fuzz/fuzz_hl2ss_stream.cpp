// What the hl2ss client parses off the network: the first byte picks the message, the rest is what arrived: a
// long-throw payload (PNG of BGRA8 words and sensor ticks), a calibration reply (float32s), a spatial-mapping
// mesh header with its blobs (SNORM16 positions, 32-bit indices, SNORM8 normals, as the client asks).
#include <array>
#include <cstring>

#include "fuzz_input.hpp"
#include "client.hpp"
#include "longthrow.hpp"
#include "spatial.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cellmap::hl2ss;
  if (size < 1) return 0;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 3) {
    case 0: {
      Frame f;
      cellmap::fuzz::refused_or_read([&] { decode_payload(p, n, "payload", f); });
      break;
    }
    case 1: {
      std::vector<float> floats(n / 4);
      if (!floats.empty()) std::memcpy(floats.data(), p, floats.size() * 4);
      cellmap::fuzz::refused_or_read([&] { calibration_from_reply(floats, "calibration"); });
      break;
    }
    default:
      cellmap::fuzz::refused_or_read([&] {
        Reader r(p, n, "mesh");
        std::array<std::uint32_t, 3> blobs{};
        SurfaceMesh m = read_mesh_header(r, blobs);
        const unsigned char* rest = r.take(std::size_t{blobs[0]} + blobs[1] + blobs[2]);
        m.vertices.assign(rest, rest + blobs[0]);
        m.indices.assign(rest + blobs[0], rest + blobs[0] + blobs[1]);
        m.normals.assign(rest + blobs[0] + blobs[1], rest + blobs[0] + blobs[1] + blobs[2]);
        m.vertex_format = kSnorm16x4, m.index_format = kUint32, m.normal_format = kSnorm8x4;
        cellmap::TriangleMesh out;
        decode_surface(m, "mesh", 0, out);
      });
  }
  return 0;
}
