// The protocol's pieces alone: the payload PNG, poses, the calibration reply, spatial-mapping blobs, faults.
#include <gtest/gtest.h>
#include <png.h>

#include "cellmap/kit/image_io.hpp"
#include "replay_server.hpp"
#include "spatial.hpp"
#include "client.hpp"
#include "test_util.hpp"

namespace cellmap::hl2ss::test {
namespace {

TEST(Png, Bgra8WordsRoundTripWithEveryFilter) {
  const Frame f = test_frame(3);
  std::vector<std::uint16_t> words(f.depth);
  words.insert(words.end(), f.brightness.begin(), f.brightness.end());
  for (int filter : {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG, PNG_FILTER_PAETH, PNG_ALL_FILTERS}) {
    const auto png = kit::encode_png_bgra8_words(kWidth, kHeight, words.data(), filter);
    std::vector<std::uint16_t> back;
    const auto size = kit::decode_png(png.data(), png.size(), "x.png", back, kit::PngPixels::bgra8_words);
    EXPECT_EQ(size.width, kWidth);
    EXPECT_EQ(size.height, kHeight);
    EXPECT_EQ(back, words) << "filter " << filter;
  }
}

TEST(Png, EachLayoutRefusesTheOther) {
  std::vector<std::uint16_t> words(2 * 4 * 4, 513);
  const auto bgra = kit::encode_png_bgra8_words(4, 4, words.data(), PNG_FILTER_PAETH);
  std::vector<std::uint16_t> out;
  EXPECT_EQ(error_of([&] { kit::decode_png(bgra.data(), bgra.size(), "x.png", out); }),
            "x.png: expected a greyscale 16-bit depth PNG, got colour type 6 with 8 bits");
  const auto dir = fresh_dir("png");
  std::filesystem::create_directories(dir);
  kit::write_png16(dir / "grey.png", 4, 4, std::vector<std::uint16_t>(16, 1000));
  const auto grey = kit::read_file_bytes(dir / "grey.png", "grey.png");
  EXPECT_EQ(error_of([&] {
              kit::decode_png(grey.data(), grey.size(), "grey.png", out, kit::PngPixels::bgra8_words);
            }),
            "grey.png: expected an 8-bit BGRA PNG, got colour type 0 with 16 bits");
}

TEST(Payload, RoundTrip) {
  const Frame f = test_frame(5);
  const Bytes p = encode_payload(f, kPngFilterPaeth);
  Frame back;
  decode_payload(p.data(), p.size(), "frame", back);
  EXPECT_EQ(back.depth, f.depth);
  EXPECT_EQ(back.brightness, f.brightness);
  EXPECT_EQ(back.sensor_ticks, f.sensor_ticks);
}

TEST(Payload, CorruptOrWrongSizeRefused) {
  Bytes p = encode_payload(test_frame(1), kPngFilterPaeth);
  for (std::size_t k = p.size() / 2; k < p.size() / 2 + 16; ++k) p[k] ^= 0x5a;
  Frame back;
  EXPECT_NE(error_of([&] { decode_payload(p.data(), p.size(), "frame 7", back); }).find("frame 7: corrupt PNG: "),
            std::string::npos);
  std::vector<std::uint16_t> words(2 * 16 * 16, 1);
  Bytes small = kit::encode_png_bgra8_words(16, 16, words.data(), PNG_FILTER_PAETH);
  small.resize(small.size() + 8, 0);
  EXPECT_EQ(error_of([&] { decode_payload(small.data(), small.size(), "frame 8", back); }),
            "frame 8: image is 16x16, expected 320x288");
  EXPECT_EQ(error_of([&] { decode_payload(small.data(), 5, "frame 9", back); }),
            "frame 9: payload of 5 bytes has no sensor ticks");
}

TEST(Pose, RowVectorConventionAndValidity) {
  // A world point is p @ M[:3,:3] + M[3,:3] with M as stored.
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisf(0.3f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  m.block<1, 3>(3, 0) = Eigen::RowVector3f(0.5f, 1.5f, -2.0f);
  const Eigen::RowVector3f p(0.2f, -0.4f, 1.1f);
  const Eigen::RowVector3f world = p * m.block<3, 3>(0, 0) + m.block<1, 3>(3, 0);
  EXPECT_LT((rig_to_world(m) * p.transpose().cast<double>() - world.transpose().cast<double>()).norm(), 1e-6);
  EXPECT_TRUE(stored_pose(rig_to_world(m)).isApprox(m));
  EXPECT_TRUE(pose_valid(m));
  m(3, 3) = 0;
  EXPECT_FALSE(pose_valid(m));
  m(3, 3) = 1;
  m(1, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(pose_valid(m));
}

TEST(Calibration, ReplyCarriesTheDeviceTable) {
  const auto cal = kit::read_hl2ss_calibration(device_calibration(), kWidth, kHeight);
  const auto reply = calibration_reply(cal.rays, 1000.0, cal.rig_to_camera);
  ASSERT_EQ(reply.size(), 368661u);
  const auto back = calibration_from_reply(reply, "reply");
  ASSERT_EQ(back.rays.size(), cal.rays.size());
  double worst = 0;
  for (std::size_t i = 0; i < cal.rays.size(); ++i) worst = std::max(worst, double((back.rays[i] - cal.rays[i]).norm()));
  EXPECT_LT(worst, 1e-6);  // measured 1.2e-7: the float round trip of x/z and y/z
  EXPECT_DOUBLE_EQ(back.depth_scale, 0.001);
  EXPECT_TRUE(back.rig_to_camera.matrix().isApprox(cal.rig_to_camera.matrix(), 1e-6));
  // K from the fit: a long-throw camera's focal length is about 200 px with its centre near the image's.
  const float* k = &reply[4 * kPixels + 17];
  EXPECT_NEAR(k[0], 200, 60);
  EXPECT_NEAR(k[2], 160, 20);
  EXPECT_NEAR(k[3], 144, 20);
}

TEST(Calibration, RefusedWhenItDoesNotFit) {
  const auto cal = kit::read_hl2ss_calibration(device_calibration(), kWidth, kHeight);
  auto reply = calibration_reply(cal.rays, 1000.0, cal.rig_to_camera);
  auto short_reply = reply;
  short_reply.resize(reply.size() - kWidth);
  EXPECT_EQ(error_of([&] { calibration_from_reply(short_reply, "cal"); }),
            "cal: 1473364 bytes, expected 1474644 (uv2x, uv2y 288x320, extrinsics 4x4, scale, mapx, mapy, "
            "fx fy cx cy: float32)");
  auto bad_scale = reply;
  bad_scale[2 * kPixels + 16] = 0;
  EXPECT_EQ(error_of([&] { calibration_from_reply(bad_scale, "cal"); }), "cal scale: depth scale 0 is not positive");
  auto sheared = reply;
  sheared[2 * kPixels + 1] = 0.5f;
  EXPECT_NE(error_of([&] { calibration_from_reply(sheared, "cal"); }).find("cal extrinsics"), std::string::npos);
}

TEST(Spatial, SurfaceBlobsRoundTrip) {
  TriangleMesh m;
  m.vertices = {{-2.0f, 0.0f, -1.0f}, {3.0f, 0.1f, -1.0f}, {0.5f, 2.5f, 4.0f}, {0.0f, 0.0f, 0.0f}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  for (auto [vf, inf] : {std::pair{kSnorm16x4, kUint32}, std::pair{kFloat4, kUint16}}) {
    const SurfaceMesh s = encode_surface(m, vf, inf, 0);
    Writer w;
    write_mesh_header(w, s);
    ASSERT_EQ(w.data().size(), kMeshHeaderBytes);
    Reader r(w.data().data(), w.data().size(), "header");
    std::array<std::uint32_t, 3> blobs{};
    SurfaceMesh back = read_mesh_header(r, blobs);
    EXPECT_EQ(blobs[0], s.vertices.size());
    EXPECT_EQ(blobs[1], s.indices.size());
    back.vertex_format = vf, back.index_format = inf;
    back.vertices = s.vertices, back.indices = s.indices;
    TriangleMesh out;
    decode_surface(back, "surface", 0, out);
    ASSERT_EQ(out.vertices.size(), m.vertices.size());
    EXPECT_EQ(out.triangles, m.triangles);
    // SNORM16 quantises each axis to half the box's size over 32767 steps: 2.5 m / 32767 = 76 um here.
    const float tol = vf == kSnorm16x4 ? 1e-4f : 1e-6f;
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
      EXPECT_LT((out.vertices[i] - m.vertices[i]).cwiseAbs().maxCoeff(), tol) << i;
  }
}

TEST(Faults, ParsedOrRefusedWithTheItem) {
  const auto f = parse_faults("drop@5,calibration_size,stall@0");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].kind, Fault::drop);
  EXPECT_EQ(f[0].frame, 5u);
  EXPECT_EQ(f[1].kind, Fault::calibration_size);
  EXPECT_EQ(f[2].kind, Fault::stall);
  EXPECT_EQ(error_of([] { parse_faults("drop"); }), "fault 'drop': needs the frame it strikes, e.g. drop@5");
  EXPECT_EQ(error_of([] { parse_faults("calibration_size@2"); }),
            "fault 'calibration_size@2': calibration_size takes no frame");
  EXPECT_EQ(error_of([] { parse_faults("drop@x"); }), "fault 'drop@x': 'x' is not a frame index");
  EXPECT_EQ(error_of([] { parse_faults("flood@1"); }),
            "fault 'flood@1': expected drop, corrupt_png, stall or invalid_pose @FRAME, or calibration_size");
}

}  // namespace
}  // namespace cellmap::hl2ss::test
