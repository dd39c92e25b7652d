#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cellmap/error.hpp"
#include "formats.hpp"
#include "helpers.hpp"

namespace {

using namespace cellmap;
using namespace cellmap::io;
using iotest::data_dir;
namespace fs = std::filesystem;

fs::path bunny(const char* which) { return data_dir() / "scans/e57-bunny" / which; }

std::string error_of(const fs::path& p) {
  try {
    read_e57(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The same scan stored as doubles and as 32-bit scaled integers (libe57.org's reference files): both give all
// 30,571 records, the bunny's size, and the same points to within the integers' scale.
TEST(E57, ReferenceBunnyInBothEncodings) {
  const auto d = read_e57(bunny("bunnyDouble.e57"));
  const auto i = read_cloud_file(bunny("bunnyInt32.e57"), "auto");
  ASSERT_EQ(d.cloud->size(), 30571u);
  ASSERT_EQ(i.cloud->size(), 30571u);
  EXPECT_EQ(i.file_type, "e57");
  Eigen::Vector3f lo = d.cloud->points[0];
  Eigen::Vector3f hi = lo;
  double worst = 0;
  for (std::size_t k = 0; k < d.cloud->size(); ++k) {
    lo = lo.cwiseMin(d.cloud->points[k]);
    hi = hi.cwiseMax(d.cloud->points[k]);
    worst = std::max(worst, double((d.cloud->points[k] - i.cloud->points[k]).norm()));
  }
  const Eigen::Vector3f size = hi - lo;
  // The Stanford bunny scan is about 15 x 15 x 12 cm.
  EXPECT_GT(size.minCoeff(), 0.08f);
  EXPECT_LT(size.maxCoeff(), 0.25f);
  EXPECT_LT(worst, 1e-4) << "double and scaled-integer encodings disagree";
}

TEST(E57, CorruptTruncatedAndForeignFilesAreOneLineErrors) {
  const fs::path dir = iotest::temp_dir("e57");
  std::string b = bytes_of(bunny("bunnyDouble.e57"));
  ASSERT_GT(b.size(), 5000u);
  std::string flipped = b;
  flipped[3000] ^= 0x10;  // inside page 2
  iotest::write_bytes(dir / "flipped.e57", flipped);
  EXPECT_EQ(error_of(dir / "flipped.e57"),
            (dir / "flipped.e57").string() + ": page 2 (bytes 2048-3071) fails its checksum: the file is corrupt");
  iotest::write_bytes(dir / "short.e57", b.substr(0, b.size() - 1024));
  EXPECT_EQ(error_of(dir / "short.e57"), (dir / "short.e57").string() + ": truncated or padded: the header gives " +
                                             std::to_string(b.size()) + " bytes, the file has " +
                                             std::to_string(b.size() - 1024));
  // A forged recordCount (the page's checksum made to match): an error naming the field, not an allocation.
  std::string forged = b;
  const auto at = forged.find("recordCount=\"30571\"");
  ASSERT_NE(at, std::string::npos);
  forged.replace(at, 19, "recordCount=\"99999\"");
  const std::size_t page = at / 1024 * 1024;
  const std::uint32_t crc = crc32c(reinterpret_cast<const unsigned char*>(forged.data() + page), 1020);
  for (int k = 0; k < 4; ++k) forged[page + 1020 + k] = static_cast<char>(crc >> (24 - 8 * k));
  iotest::write_bytes(dir / "forged.e57", forged);
  EXPECT_EQ(error_of(dir / "forged.e57"), (dir / "forged.e57").string() +
                                              ": data3D 0 cartesianX: 99999 values of 64 bits, but its bytestream "
                                              "holds 244568 bytes");
  iotest::write_bytes(dir / "cloud.e57", "ply\nformat ascii 1.0\n");
  EXPECT_EQ(error_of(dir / "cloud.e57"), (dir / "cloud.e57").string() + ": not an E57 file (no ASTM-E57 signature)");
}

}  // namespace
