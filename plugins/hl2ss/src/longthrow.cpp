#include "longthrow.hpp"

#include <fmt/format.h>
#include <png.h>

#include <cmath>
#include <limits>

#include "cellmap/kit/image_io.hpp"

namespace cellmap::hl2ss {

Bytes frames_request(std::uint8_t mode, std::uint8_t divisor, std::uint32_t png_filter) {
  Writer w;
  w.u8(mode).u8(divisor).u32(png_filter);
  return w.data();
}

void decode_payload(const unsigned char* p, std::size_t n, const std::string& what, Frame& out) {
  if (n < 8) throw Error(fmt::format("{}: payload of {} bytes has no sensor ticks", what, n));
  // The size from IHDR (bytes 16-23, big-endian, after the signature and the chunk's length and type) before the
  // decoder allocates for it: a garbled header must cost one skipped frame, not gigabytes.
  if (n - 8 >= 24 && png_sig_cmp(p, 0, 8) == 0) {
    const auto be32 = [p](std::size_t at) {
      return (std::uint32_t{p[at]} << 24) | (std::uint32_t{p[at + 1]} << 16) | (std::uint32_t{p[at + 2]} << 8) | p[at + 3];
    };
    if (be32(16) != kWidth || be32(20) != kHeight)
      throw Error(fmt::format("{}: image is {}x{}, expected {}x{}", what, be32(16), be32(20), kWidth, kHeight));
  }
  std::vector<std::uint16_t> words;
  const auto size = kit::decode_png(p, n - 8, what, words, kit::PngPixels::bgra8_words);
  if (size.width != kWidth || size.height != kHeight)
    throw Error(fmt::format("{}: image is {}x{}, expected {}x{}", what, size.width, size.height, kWidth, kHeight));
  out.depth.assign(words.begin(), words.begin() + kPixels);
  out.brightness.assign(words.begin() + kPixels, words.end());
  Reader r(p + n - 8, 8, what);
  out.sensor_ticks = r.u64();
}

namespace {
int libpng_filter(std::uint32_t hl2ss_filter) {
  switch (hl2ss_filter) {
    case 1: return PNG_FILTER_NONE;
    case 2: return PNG_FILTER_SUB;
    case 3: return PNG_FILTER_UP;
    case 4: return PNG_FILTER_AVG;
    case 5: return PNG_FILTER_PAETH;
    default: return PNG_ALL_FILTERS;  // 0 unspecified and 6 adaptive: the encoder chooses per row
  }
}
}  // namespace

Bytes encode_payload(const Frame& f, std::uint32_t png_filter) {
  std::vector<std::uint16_t> words(2 * kPixels, 0);
  std::copy(f.depth.begin(), f.depth.end(), words.begin());
  if (!f.brightness.empty()) std::copy(f.brightness.begin(), f.brightness.end(), words.begin() + kPixels);
  // Each 4-byte pixel of the kWidth x kHeight image holds two of the 2 * kPixels words.
  Bytes out = kit::encode_png_bgra8_words(kWidth, kHeight, words.data(), libpng_filter(png_filter));
  Writer w;
  w.u64(f.sensor_ticks);
  out.insert(out.end(), w.data().begin(), w.data().end());
  return out;
}

bool pose_valid(const Eigen::Matrix4f& m) { return m.allFinite() && m(3, 3) != 0.0f; }

Eigen::Isometry3d rig_to_world(const Eigen::Matrix4f& stored) {
  Eigen::Isometry3d t;
  t.matrix() = stored.transpose().cast<double>();
  return t;
}

Eigen::Matrix4f stored_pose(const Eigen::Isometry3d& rig_to_world) {
  return rig_to_world.matrix().transpose().cast<float>();
}

kit::Hl2ssCalibration calibration_from_reply(const std::vector<float>& f, const std::string& what) {
  if (f.size() != kCalibrationFloats)
    throw Error(fmt::format("{}: {} bytes, expected {} (uv2x, uv2y {}x{}, extrinsics 4x4, scale, mapx, mapy, "
                            "fx fy cx cy: float32)",
                            what, f.size() * 4, kCalibrationFloats * 4, kHeight, kWidth));
  std::vector<float> xy(2 * kPixels);
  for (std::size_t i = 0; i < kPixels; ++i) {
    xy[2 * i] = f[i];
    xy[2 * i + 1] = f[kPixels + i];
  }
  std::array<float, 16> ext;
  std::copy(f.begin() + 2 * kPixels, f.begin() + 2 * kPixels + 16, ext.begin());
  const float scale = f[2 * kPixels + 16];
  return kit::hl2ss_calibration_from(kWidth, kHeight, xy, scale, what + " scale", ext, what + " extrinsics");
}

std::vector<float> calibration_reply(const std::vector<Eigen::Vector3f>& rays, double units_per_metre,
                                     const Eigen::Isometry3d& rig_to_camera) {
  if (rays.size() != kPixels)
    throw Error(fmt::format("ray table of {} rays, expected {} ({}x{})", rays.size(), kPixels, kWidth, kHeight));
  std::vector<float> f(kCalibrationFloats, 0.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // K: u = fx * x/z + cx, v = fy * y/z + cy, fitted by least squares on the pixels that measure.
  double sx = 0, sxx = 0, su = 0, sxu = 0, sy = 0, syy = 0, sv = 0, syv = 0, count = 0;
  for (std::size_t i = 0; i < kPixels; ++i) {
    const Eigen::Vector3f& r = rays[i];
    const bool ok = r.allFinite() && r.z() > 1e-6f;
    const float x = ok ? r.x() / r.z() : nan, y = ok ? r.y() / r.z() : nan;
    f[i] = x;
    f[kPixels + i] = y;
    const double u = static_cast<double>(i % kWidth), v = static_cast<double>(i / kWidth);
    f[2 * kPixels + 17 + i] = static_cast<float>(u);
    f[3 * kPixels + 17 + i] = static_cast<float>(v);
    if (!ok) continue;
    sx += x, sxx += double(x) * x, su += u, sxu += x * u;
    sy += y, syy += double(y) * y, sv += v, syv += y * v;
    count += 1;
  }
  const Eigen::Matrix4f stored = rig_to_camera.matrix().transpose().cast<float>();
  for (int k = 0; k < 16; ++k) f[2 * kPixels + k] = stored(k / 4, k % 4);
  f[2 * kPixels + 16] = static_cast<float>(units_per_metre);
  const double fx = (count * sxu - sx * su) / (count * sxx - sx * sx);
  const double fy = (count * syv - sy * sv) / (count * syy - sy * sy);
  float* k = &f[4 * kPixels + 17];
  k[0] = static_cast<float>(fx);
  k[1] = static_cast<float>(fy);
  k[2] = static_cast<float>((su - fx * sx) / count);
  k[3] = static_cast<float>((sv - fy * sy) / count);
  return f;
}

}  // namespace cellmap::hl2ss
