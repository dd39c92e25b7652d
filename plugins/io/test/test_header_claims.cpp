// Issue 28: a header claiming 10^12 elements is refused, naming the file, before anything is allocated. Each
// reader runs in a forked child with 256 MB of address space above what the test already maps
// (cellmap/memory_limit.hpp): an allocation sized by the header fails there with bad_alloc, and the test with it.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "cellmap/memory_limit.hpp"
#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;
using cellmap::testing::Outcome;
using cellmap::testing::run_with_memory_limit;

namespace {

void expect_refused(const cellmap::testing::LimitedRun& r, const fs::path& file, const std::string& part) {
  ASSERT_EQ(r.outcome, Outcome::Refused) << cellmap::testing::outcome_name(r.outcome) << ": " << r.message;
  EXPECT_EQ(r.message.rfind(file.string() + ": ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find(part), std::string::npos) << "'" << part << "' not in: " << r.message;
  EXPECT_EQ(r.message.find('\n'), std::string::npos) << r.message;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

#define SKIP_WITHOUT_LIMIT()                    \
  if (!cellmap::testing::memory_limit_works()) \
  GTEST_SKIP() << "no address-space limit under ASan"

const std::string kHeaderPcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                               "WIDTH 1000000000000\nHEIGHT 1\nPOINTS 1000000000000\nDATA ";

TEST(HeaderClaims, PcdClaimingTenToTheTwelvePoints) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = temp_dir("claims_pcd");
  for (const std::string data : {"ascii\n0 0 0\n1 1 1\n", "binary\n0123456789ab"}) {
    write_bytes(dir / "claim.pcd", kHeaderPcd + data);
    expect_refused(run_with_memory_limit([&] { io::read_pcd(dir / "claim.pcd"); }), dir / "claim.pcd",
                   "1000000000000");
  }
}

TEST(HeaderClaims, PlyClaimingTenToTheTwelveVertices) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = temp_dir("claims_ply");
  const std::string head = "ply\nformat %s 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1000000000000\nproperty list uchar int vertex_indices\n"
                           "end_header\n";
  for (const std::string enc : {"ascii", "binary_little_endian"}) {
    std::string h = head;
    h.replace(h.find("%s"), 2, enc);
    write_bytes(dir / "claim.ply", h + (enc == "ascii" ? "0 0 0\n1 0 0\n" : std::string(24, '\0')));
    expect_refused(run_with_memory_limit([&] { io::read_ply_cloud(dir / "claim.ply"); }), dir / "claim.ply",
                   "1000000000000");
    expect_refused(run_with_memory_limit([&] { io::read_ply_mesh(dir / "claim.ply"); }), dir / "claim.ply",
                   "1000000000000");
  }
}

// A binary STL's count is 32 bits: 2^32 - 1 triangles (214 GB) over one triangle's bytes.
TEST(HeaderClaims, StlClaimingFourBillionTriangles) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = temp_dir("claims_stl");
  std::string stl(80, ' ');
  const std::uint32_t n = 0xFFFFFFFFu;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl.append(50, '\0');
  write_bytes(dir / "claim.stl", stl);
  expect_refused(run_with_memory_limit([&] { io::read_stl(dir / "claim.stl"); }), dir / "claim.stl", "4294967295");
}

// The E57 bunny with its points' recordCount made 10^12 (the page's checksum made right again).
TEST(HeaderClaims, E57ClaimingTenToTheTwelveRecords) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = temp_dir("claims_e57");
  std::string b = bytes_of(data_dir() / "scans/e57-bunny/bunnyDouble.e57");
  const std::string from = "recordCount=\"30571\">\n        <", to = "recordCount=\"1000000000000\">\n<";
  ASSERT_EQ(from.size(), to.size());
  const auto at = b.find(from);
  ASSERT_NE(at, std::string::npos);
  b.replace(at, from.size(), to);
  const std::size_t page = at / 1024 * 1024;
  ASSERT_EQ((at + from.size()) / 1024 * 1024, page) << "the edit must stay inside one page";
  const std::uint32_t crc = io::crc32c(reinterpret_cast<const unsigned char*>(b.data() + page), 1020);
  for (int k = 0; k < 4; ++k) b[page + 1020 + k] = static_cast<char>(crc >> (24 - 8 * k));
  write_bytes(dir / "claim.e57", b);
  expect_refused(run_with_memory_limit([&] { io::read_e57(dir / "claim.e57"); }), dir / "claim.e57",
                 "1000000000000 values");
}

// OBJ has no header; what could size an allocation is a face's index, which must be checked against the vertices.
TEST(HeaderClaims, ObjFaceNamingVertexTenToTheTwelve) {
  SKIP_WITHOUT_LIMIT();
  const fs::path dir = temp_dir("claims_obj");
  write_bytes(dir / "claim.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1000000000000\n");
  expect_refused(run_with_memory_limit([&] { io::read_obj(dir / "claim.obj"); }), dir / "claim.obj", "line 4");
}

}  // namespace
