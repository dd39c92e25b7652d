// Issue 28: a frame's header claiming 10^12 pixels is refused, naming the file, before anything is allocated.
// Each reader runs in a forked child with 256 MB of address space above what the test already maps
// (cellmap/memory_limit.hpp): an allocation before the check ends in bad_alloc there, and the test fails.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>

#include "cellmap/memory_limit.hpp"
#include "depth_folder_reader.hpp"
#include "depth_fusion.hpp"
#include "hl2ss_reader.hpp"
#include "image_io.hpp"
#include "pose_files.hpp"
#include "ray_tables.hpp"
#include "stream_recorder.hpp"
#include "cellmap/kit/tar.hpp"
#include "test_util.hpp"

namespace cellmap::mapping {
namespace {

namespace fs = std::filesystem;
using testing::Outcome;
using testing::run_with_memory_limit;

constexpr int W = 8, H = 6;
constexpr std::uint32_t kHuge = 1000000;  // libpng's and the PGM reader's largest side: 10^12 pixels

std::vector<std::uint16_t> depth() { return std::vector<std::uint16_t>(W * H, 1500); }

std::vector<unsigned char> bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& f, const std::vector<unsigned char>& b) {
  std::ofstream out(f, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

void put_be32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<unsigned char>(v >> (24 - 8 * k));
}

// A real 8x6 16-bit PNG whose IHDR (bytes 8-32) then claims w x h, its CRC made right so libpng reads it.
void write_forged_png(const fs::path& f, std::uint32_t w, std::uint32_t h) {
  write_png16(f, W, H, depth());
  auto b = bytes_of(f);
  put_be32(b, 16, w);
  put_be32(b, 20, h);
  put_be32(b, 29, static_cast<std::uint32_t>(crc32(0, b.data() + 12, 17)));
  write_bytes(f, b);
}

void expect_refused(const testing::LimitedRun& r, const std::vector<std::string>& parts) {
  ASSERT_EQ(r.outcome, Outcome::Refused) << testing::outcome_name(r.outcome) << ": " << r.message;
  EXPECT_EQ(r.message.find('\n'), std::string::npos) << r.message;
  for (const auto& p : parts) EXPECT_NE(r.message.find(p), std::string::npos) << "'" << p << "' not in: " << r.message;
}

#define SKIP_WITHOUT_LIMIT()                                                              \
  if (!testing::memory_limit_works()) GTEST_SKIP() << "no address-space limit under ASan"

TEST(HeaderClaims, TheLimitCatchesAnAllocationTheFileCannotFill) {
  SKIP_WITHOUT_LIMIT();
  // The harness itself: 2 GB asked for inside the child is out of memory there, whatever the machine has.
  const auto r = run_with_memory_limit([] { std::vector<char> v(std::size_t(2) << 30, 1); });
  EXPECT_EQ(r.outcome, Outcome::OutOfMemory) << testing::outcome_name(r.outcome);
}

TEST(HeaderClaims, PngClaimingTenToTheTwelvePixels) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = test::fresh_dir("claims_png");
  const fs::path f = dir / "1000.png";
  write_forged_png(f, kHuge, kHuge);
  std::vector<std::uint16_t> out;
  expect_refused(run_with_memory_limit([&] { load_depth_image(f, f.string(), {}, out); }),
                 {f.string(), "PNG header says 1000000x1000000", "more than its 136 bytes can hold"});
  expect_refused(run_with_memory_limit([&] { png_size(f, f.string()); }), {f.string(), "1000000x1000000"});
  // Against a ray table's size the header is refused before its size is even weighed against the bytes.
  expect_refused(run_with_memory_limit([&] { load_depth_image(f, f.string(), {W, H}, out); }),
                 {f.string(), "image is 1000000x1000000, expected 8x6"});
}

TEST(HeaderClaims, PgmClaimingTenToTheTwelvePixels) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = test::fresh_dir("claims_pgm");
  const fs::path f = dir / "1000.pgm";
  test::write_text(f, "P5\n1000000 1000000\n65535\n0123456789abcdef");
  std::vector<std::uint16_t> out;
  expect_refused(run_with_memory_limit([&] { load_depth_image(f, f.string(), {}, out); }),
                 {f.string(), "truncated: 16 of 2000000000000 pixel bytes"});
  expect_refused(run_with_memory_limit([&] { load_depth_image(f, f.string(), {320, 288}, out, true); }),
                 {f.string(), "image is 1000000x1000000, expected 320x288"});
}

// The hl2ss layout: its calibration fixes the frame size, so a frame claiming more is refused by its header.
TEST(HeaderClaims, Hl2ssFrameClaimingMoreThanTheRayTable) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = test::fresh_dir("claims_hl2ss");
  fs::create_directories(dir / "calibration");
  fs::create_directories(dir / "frames");
  std::vector<float> xy;
  for (int i = 0; i < W * H; ++i) xy.insert(xy.end(), {0.01f * (i % W), 0.01f * (i / W)});
  std::vector<unsigned char> b(xy.size() * 4);
  std::memcpy(b.data(), xy.data(), b.size());
  write_bytes(dir / "calibration/uv2xy.bin", b);
  const float scale = 1000, ext[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  write_bytes(dir / "calibration/scale.bin", {reinterpret_cast<const unsigned char*>(&scale),
                                              reinterpret_cast<const unsigned char*>(&scale) + 4});
  write_bytes(dir / "calibration/extrinsics.bin",
              {reinterpret_cast<const unsigned char*>(ext), reinterpret_cast<const unsigned char*>(ext) + 64});
  const std::string id = test::matrix_text(Eigen::Matrix4d::Identity(), " ");
  test::write_text(dir / "poses.txt", "1000 " + id + "\n1001 " + id + "\n");
  write_png16(dir / "frames/1000.png", W, H, depth());
  write_forged_png(dir / "frames/1001.png", kHuge, kHuge);
  Hl2ssOptions o;
  o.calibration = dir / "calibration";
  o.frames = dir / "frames";
  o.poses = dir / "poses.txt";
  o.width = W;
  o.height = H;
  const auto seq = read_hl2ss(o);
  expect_refused(run_with_memory_limit([&] {
                   DepthImage im;
                   seq->load(1, im);
                 }),
                 {"1001.png (frame 1, timestamp 1001)", "image is 1000000x1000000, expected 8x6"});
}

// A depth folder sizes its rays from the first frame's header: a forged one must not size a 12 TB ray table.
TEST(HeaderClaims, DepthFolderWhoseFirstFrameClaimsTenToTheTwelvePixels) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = test::fresh_dir("claims_folder");
  fs::create_directories(dir / "depth");
  write_forged_png(dir / "depth/00000.png", kHuge, kHuge);
  write_png16(dir / "depth/00001.png", W, H, depth());
  const std::string id = "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  test::write_text(dir / "trajectory.log", "0 0 2\n" + id + "1 1 2\n" + id);
  DepthFolderOptions o;
  o.folder = dir;
  o.trajectory = dir / "trajectory.log";
  o.camera = {10, 10, 3.5, 2.5};
  expect_refused(run_with_memory_limit([&] { read_depth_folder(o); }),
                 {"00000.png", "PNG header says 1000000x1000000"});
}

// StreamRecorder: a folder frame and a tar member claiming 10^12 pixels, refused against the 320x288 table.
TEST(HeaderClaims, StreamRecorderFrameClaimingTenToTheTwelvePixels) {
  SKIP_WITHOUT_LIMIT();
  for (const bool tar : {false, true}) {
    const fs::path dir = test::fresh_dir(tar ? "claims_sr_tar" : "claims_sr");
    kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", std::vector<Eigen::Vector3f>(320 * 288, Eigen::Vector3f(0, 0, 1)));
    const std::string id = test::matrix_text(Eigen::Matrix4d::Identity(), ",");
    test::write_text(dir / "Depth Long Throw_extrinsics.txt", id + "\n");
    test::write_text(dir / "Depth Long Throw_rig2world.txt", "1000," + id + "\n");
    const std::string head = "P5\n1000000 1000000\n65535\n0123456789abcdef";
    if (tar) {
      kit::write_tar(dir / "Depth Long Throw.tar", {{"1000.pgm", std::vector<unsigned char>(head.begin(), head.end())}});
    } else {
      fs::create_directories(dir / "Depth Long Throw");
      test::write_text(dir / "Depth Long Throw/1000.pgm", head);
    }
    StreamRecorderOptions o;
    o.folder = dir;
    const auto seq = read_stream_recorder(o);
    expect_refused(run_with_memory_limit([&] {
                     DepthImage im;
                     seq->load(0, im);
                   }),
                   {"1000.pgm (frame 0, timestamp 1000)", "image is 1000000x1000000, expected 320x288"});
  }
}

}  // namespace
}  // namespace cellmap::mapping
