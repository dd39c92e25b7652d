// The StreamRecorder layout's names and file forms, as the device writes them (HoloLens2ForCV RMCameraReader.cpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "cellmap/error.hpp"
#include "cellmap/kit/stream_recorder.hpp"
#include "cellmap/kit/tar.hpp"

namespace fs = std::filesystem;
using cellmap::kit::StreamRecorderLayout;

TEST(StreamRecorder, NamesTheSensorsFiles) {
  const StreamRecorderLayout l{"rec"};
  EXPECT_EQ(l.tar(), fs::path("rec/Depth Long Throw.tar"));
  EXPECT_EQ(l.frames_folder(), fs::path("rec/Depth Long Throw"));
  EXPECT_EQ(l.lut(), fs::path("rec/Depth Long Throw_lut.bin"));
  EXPECT_EQ(l.extrinsics(), fs::path("rec/Depth Long Throw_extrinsics.txt"));
  EXPECT_EQ(l.rig2world(), fs::path("rec/Depth Long Throw_rig2world.txt"));
  EXPECT_EQ(StreamRecorderLayout::depth_name(132587964123456789), "132587964123456789.pgm");
  EXPECT_EQ(StreamRecorderLayout::brightness_name(7), "7_ab.pgm");
}

TEST(StreamRecorder, PoseLineIsTicksThenSixteenValuesRowByRow) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 3) = 0.1;
  m(1, 3) = -2.5e-7;
  m(2, 3) = 1.0 / 3.0;
  EXPECT_EQ(cellmap::kit::stream_recorder_pose_line(1000, m),
            "1000,1,0,0,0.1,0,1,0,-2.5e-07,0,0,1,0.333333333,0,0,0,1\n");
}

TEST(StreamRecorder, LutAndTarReadBackAsWritten) {
  const fs::path dir = fs::temp_directory_path() / ("kit_sr_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<Eigen::Vector3f> rays = {{0, 0, 1}, {0, 0, 0}, {0.6f, 0, 0.8f}, {1, 0, 0}, {0, 0.8f, 0.6f}, {0, 0, 1}};
  cellmap::kit::write_stream_recorder_lut(dir / "lut.bin", rays);
  const auto back = cellmap::kit::read_stream_recorder_lut(dir / "lut.bin", "lut.bin", 3, 2);
  std::vector<Eigen::Vector3f> expect = rays;
  expect[3] = Eigen::Vector3f::Zero();  // a unit ray with z = 0 never measures
  EXPECT_EQ(back, expect);
  EXPECT_THROW(cellmap::kit::read_stream_recorder_lut(dir / "lut.bin", "lut.bin", 4, 2), cellmap::Error);

  cellmap::kit::TarWriter w(dir / "a.tar");
  w.add("1_ab.pgm", std::string(700, 'a'));
  w.add("1.pgm", std::string("xyz"));
  w.close();
  const auto m = cellmap::kit::index_tar(dir / "a.tar");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "1_ab.pgm");
  EXPECT_EQ(m[1].size, 3u);
  EXPECT_EQ(fs::file_size(dir / "a.tar"), 512u + 1024u + 512u + 512u + 1024u);
  EXPECT_THROW(w.add(std::string(100, 'n'), std::string("x")), cellmap::Error);
  fs::remove_all(dir);
}
