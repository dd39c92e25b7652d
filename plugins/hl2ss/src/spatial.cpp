#include "spatial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "client.hpp"

namespace cellmap::hl2ss {

std::size_t vertex_bytes(std::uint32_t f) { return f == kFloat4 ? 16 : f == kSnorm16x4 ? 8 : 0; }
std::size_t index_bytes(std::uint32_t f) { return f == kUint32 ? 4 : f == kUint16 ? 2 : 0; }
namespace {
std::size_t normal_bytes(std::uint32_t f) { return f == kFloat4 ? 16 : f == kSnorm8x4 ? 4 : 0; }

void put_u16(Writer& w, std::uint16_t u) { w.u8(u & 0xff).u8(static_cast<std::uint8_t>(u >> 8)); }
std::uint16_t get_u16(Reader& r) {
  const std::uint16_t lo = r.u8();
  return static_cast<std::uint16_t>(lo | (r.u8() << 8));
}

void put_vec4(Writer& w, std::uint32_t format, const Eigen::Vector3f& v, float fourth) {
  if (format == kFloat4) {
    w.f32(v.x()).f32(v.y()).f32(v.z()).f32(fourth);
  } else if (format == kSnorm16x4) {
    for (int k = 0; k < 3; ++k) {
      put_u16(w, static_cast<std::uint16_t>(std::lround(std::clamp(v[k], -1.0f, 1.0f) * 32767.0f)));
    }
    put_u16(w, static_cast<std::uint16_t>(std::lround(fourth * 32767.0f)));
  } else {  // kSnorm8x4
    for (int k = 0; k < 3; ++k) w.u8(static_cast<std::uint8_t>(static_cast<std::int8_t>(std::lround(v[k] * 127.0f))));
    w.u8(0);
  }
}

Eigen::Vector4f get_vec4(Reader& r, std::uint32_t format) {
  Eigen::Vector4f v;
  if (format == kFloat4) {
    for (int k = 0; k < 4; ++k) v[k] = r.f32();
  } else if (format == kSnorm16x4) {
    for (int k = 0; k < 4; ++k)
      v[k] = std::max(-1.0f, static_cast<std::int16_t>(get_u16(r)) / 32767.0f);
  } else {
    for (int k = 0; k < 4; ++k) v[k] = std::max(-1.0f, static_cast<std::int8_t>(r.u8()) / 127.0f);
  }
  return v;
}
}  // namespace

SurfaceMesh encode_surface(const TriangleMesh& m, std::uint32_t vf, std::uint32_t inf, std::uint32_t nf) {
  if (!vertex_bytes(vf)) throw Error(fmt::format("vertex format {} is not served (2 float, 13 snorm16)", vf));
  if (!index_bytes(inf)) throw Error(fmt::format("index format {} is not served (42 uint32, 57 uint16)", inf));
  if (nf && !normal_bytes(nf)) throw Error(fmt::format("normal format {} is not served (2 float, 31 snorm8)", nf));
  if (inf == kUint16 && m.vertices.size() > 65535)
    throw Error(fmt::format("{} vertices do not fit 16-bit indices", m.vertices.size()));
  SurfaceMesh s;
  s.vertex_format = vf, s.index_format = inf, s.normal_format = nf;
  Eigen::AlignedBox3f box;
  for (const auto& v : m.vertices) box.extend(v);
  const Eigen::Vector3f centre = box.isEmpty() ? Eigen::Vector3f(Eigen::Vector3f::Zero()) : Eigen::Vector3f(box.center());
  const Eigen::Vector3f half = box.isEmpty() ? Eigen::Vector3f::Ones() : Eigen::Vector3f(box.sizes() / 2);
  s.scale = vf == kSnorm16x4 ? Eigen::Vector3f(half.cwiseMax(1e-6f)) : Eigen::Vector3f::Ones();
  Eigen::Matrix4f to_world = Eigen::Matrix4f::Identity();
  to_world.block<3, 1>(0, 3) = centre;
  s.pose_stored = to_world.transpose();
  s.bounds = {centre.x(), centre.y(), centre.z(), half.x(), half.y(), half.z(), 0, 0, 0, 1};
  Writer v, i, n;
  for (const auto& p : m.vertices) put_vec4(v, vf, (p - centre).cwiseQuotient(s.scale), 1.0f);
  for (const auto& t : m.triangles)
    for (auto k : t) {
      if (inf == kUint16) put_u16(i, static_cast<std::uint16_t>(k));
      else i.u32(k);
    }
  if (nf)
    for (const auto& nv : m.vertex_normals) put_vec4(n, nf, nv, 0.0f);
  s.vertices = std::move(v.data());
  s.indices = std::move(i.data());
  s.normals = std::move(n.data());
  return s;
}

void decode_surface(const SurfaceMesh& s, const std::string& what, std::uint32_t group, TriangleMesh& out) {
  const std::size_t vb = vertex_bytes(s.vertex_format), ib = index_bytes(s.index_format);
  if (!vb || !ib)
    throw Error(fmt::format("{}: vertex format {} or index format {} not supported", what, s.vertex_format,
                            s.index_format));
  if (s.vertices.size() % vb || s.indices.size() % (3 * ib))
    throw Error(fmt::format("{}: {} vertex bytes, {} index bytes do not fit their formats", what, s.vertices.size(),
                            s.indices.size()));
  const Eigen::Matrix4f to_world = s.pose_stored.transpose();
  const auto base = static_cast<std::uint32_t>(out.vertices.size());
  const std::size_t nv = s.vertices.size() / vb;
  Reader rv(s.vertices.data(), s.vertices.size(), what + " vertices");
  for (std::size_t k = 0; k < nv; ++k) {
    const Eigen::Vector4f v = get_vec4(rv, s.vertex_format);
    const float w = v.w() != 0.0f ? v.w() : 1.0f;
    const Eigen::Vector3f local = v.head<3>().cwiseProduct(s.scale) / w;
    out.vertices.push_back((to_world * local.homogeneous()).head<3>());
  }
  Reader ri(s.indices.data(), s.indices.size(), what + " indices");
  const std::size_t nt = s.indices.size() / (3 * ib);
  for (std::size_t t = 0; t < nt; ++t) {
    std::array<std::uint32_t, 3> tri{};
    for (auto& k : tri) {
      k = ib == 4 ? ri.u32() : get_u16(ri);
      if (k >= nv) throw Error(fmt::format("{}: triangle {} has vertex {} of {}", what, t, k, nv));
      k += base;
    }
    out.triangles.push_back(tri);
    out.triangle_group.push_back(group);
  }
  const std::size_t nb = normal_bytes(s.normal_format);
  if (nb && s.normals.size() == nv * nb) {
    if (out.vertex_normals.size() != base) return;  // an earlier surface had none: keep the arrays consistent
    Reader rn(s.normals.data(), s.normals.size(), what + " normals");
    for (std::size_t k = 0; k < nv; ++k)
      out.vertex_normals.push_back((to_world.block<3, 3>(0, 0) * get_vec4(rn, s.normal_format).head<3>()).normalized());
  }
}

void write_mesh_header(Writer& w, const SurfaceMesh& s) {
  w.u32(s.index).u32(s.status).u32(static_cast<std::uint32_t>(s.vertices.size()))
      .u32(static_cast<std::uint32_t>(s.indices.size())).u32(static_cast<std::uint32_t>(s.normals.size()));
  for (int k = 0; k < 3; ++k) w.f32(s.scale[k]);
  for (int k = 0; k < 16; ++k) w.f32(s.pose_stored(k / 4, k % 4));
  for (float b : s.bounds) w.f32(b);
}

SurfaceMesh read_mesh_header(Reader& r, std::array<std::uint32_t, 3>& blob_bytes) {
  SurfaceMesh s;
  s.index = r.u32();
  s.status = r.u32();
  for (auto& b : blob_bytes) b = r.u32();
  for (int k = 0; k < 3; ++k) s.scale[k] = r.f32();
  for (int k = 0; k < 16; ++k) s.pose_stored(k / 4, k % 4) = r.f32();
  for (float& b : s.bounds) b = r.f32();
  return s;
}

}  // namespace cellmap::hl2ss
