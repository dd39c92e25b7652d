// Every damaged input is one Error line that names the file (and the line, where there is one).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;

namespace {

void expect_one_line_naming(const std::string& msg, const fs::path& file, const std::string& part) {
  EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find(part), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  EXPECT_NE(k, std::string::npos) << from;
  return s.replace(k, from.size(), to);
}

}  // namespace

TEST(Corrupt, MissingFileIsNamed) {
  const fs::path p = temp_dir("missing") / "nope.pcd";
  EXPECT_EQ(thrown_error([&] { io::read_cloud_file(p, "auto"); }), p.string() + ": no such file");
  EXPECT_EQ(thrown_error([&] { io::read_mesh_file(p.parent_path() / "nope.obj", "auto"); }),
            (p.parent_path() / "nope.obj").string() + ": no such file");
}

TEST(Corrupt, TruncatedCompressedPcdAtSeveralOffsets) {
  const std::string whole = read_text(pcl_test("table_scene_mug_stereo_textured.pcd"));
  const std::size_t header = whole.find("DATA binary_compressed\n") + 23;
  std::uint32_t csize;
  std::memcpy(&csize, whole.data() + header, 4);
  const std::size_t end = header + 8 + csize;  // PCL's file carries padding after the compressed block
  const fs::path dir = temp_dir("trunc");
  for (std::size_t cut : {std::size_t(40), header - 5, header, header + 4, header + 8, header + 1000, end - 1}) {
    SCOPED_TRACE(cut);
    const fs::path p = dir / ("cut" + std::to_string(cut) + ".pcd");
    write_bytes(p, whole.substr(0, cut));
    const std::string m = thrown_error([&] { io::read_pcd(p); });
    expect_one_line_naming(m, p, cut < header ? "" : "truncated");
  }
}

TEST(Corrupt, TruncatedBinaryAndAsciiPcdSayHowManyPointsThereAre) {
  const fs::path dir = temp_dir("trunc2");
  PointCloud c;
  for (int i = 0; i < 3000; ++i) c.points.emplace_back(i, i, i);
  io::write_pcd(c, dir / "b.pcd", "binary");
  std::string b = read_text(dir / "b.pcd");
  b.resize(b.size() - 12 * 1800);
  write_bytes(dir / "b.pcd", b);
  EXPECT_EQ(thrown_error([&] { io::read_pcd(dir / "b.pcd"); }),
            (dir / "b.pcd").string() + ": truncated: header says 3000 points, data holds 1200");
  io::write_pcd(c, dir / "a.pcd", "ascii");
  std::string a = read_text(dir / "a.pcd");
  a.resize(a.find("\n1200 1200 1200\n") + 1);
  write_bytes(dir / "a.pcd", a);
  EXPECT_EQ(thrown_error([&] { io::read_pcd(dir / "a.pcd"); }),
            (dir / "a.pcd").string() + ": truncated: header says 3000 points, data holds 1200");
}

TEST(Corrupt, GarbledPcdHeaders) {
  const std::string good = read_text(pcl_test("bun0.pcd"));
  const fs::path dir = temp_dir("hdr");
  struct Case { const char* from; const char* to; const char* expect; };
  const Case cases[] = {
      {"SIZE 4 4 4 4 4 4 4", "SIZE 4 4 4 4 4 4", "line 4: SIZE has 6 entries for 7 FIELDS"},
      {"TYPE F F F F F F F", "TYPE F F F F Q F F", "line 5: field 'normal_y' has TYPE 'Q', not F, I or U"},
      {"SIZE 4 4 4 4 4 4 4", "SIZE 4 4 4 4 3 4 4", "line 4: field 'normal_y' has SIZE 3, not 1, 2, 4 or 8"},
      {"WIDTH 397", "WIDTH 3x7", "line 7: WIDTH '3x7' is not a non-negative integer"},
      {"POINTS 397", "POINTS 398", "line 10: POINTS 398 is not WIDTH 397 x HEIGHT 1"},
      {"DATA ascii", "DATA zipped", "line 11: DATA 'zipped' is none of ascii, binary, binary_compressed"},
      {"FIELDS x y z", "FIELDS q y z", "line 3: FIELDS has no 'x'"},
      {"VERSION 0.7", "VERSON 0.7", "line 2: unknown header entry 'VERSON'"},
      {"0.0054215998 0.11349", "0.0054215998,0.11349", "line 12: expected 7 values, got 6"},
      {"-0.16884723", "-0.1688x4723", "line 12: cannot read '-0.1688x4723' as normal_x"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expect);
    const fs::path p = dir / "bad.pcd";
    write_bytes(p, replace(good, c.from, c.to));
    EXPECT_EQ(thrown_error([&] { io::read_pcd(p); }), p.string() + ": " + c.expect);
  }
  // Both points counts wrong together: the data decides.
  const fs::path p = dir / "count.pcd";
  write_bytes(p, replace(replace(good, "WIDTH 397", "WIDTH 500"), "POINTS 397", "POINTS 500"));
  EXPECT_EQ(thrown_error([&] { io::read_pcd(p); }), p.string() + ": truncated: header says 500 points, data holds 397");
  write_bytes(p, replace(replace(good, "WIDTH 397", "WIDTH 300"), "POINTS 397", "POINTS 300"));
  EXPECT_EQ(thrown_error([&] { io::read_pcd(p); }), p.string() + ": line 312: more data than the 300 points the header says");
}

TEST(Corrupt, WrongLzfSizes) {
  const std::string whole = read_text(pcl_test("milk.pcd"));
  const std::size_t at = whole.find("DATA binary_compressed\n") + 23;
  std::uint32_t csize, usize;
  std::memcpy(&csize, whole.data() + at, 4);
  std::memcpy(&usize, whole.data() + at + 4, 4);
  const fs::path dir = temp_dir("lzf"), p = dir / "milk.pcd";
  auto with = [&](std::uint32_t c, std::uint32_t u) {
    std::string s = whole;
    std::memcpy(s.data() + at, &c, 4);
    std::memcpy(s.data() + at + 4, &u, 4);
    write_bytes(p, s);
    return thrown_error([&] { io::read_pcd(p); });
  };
  expect_one_line_naming(with(csize, usize + 12), p, "compressed block expands to");
  expect_one_line_naming(with(csize + 100000, usize), p, "truncated: compressed block of");
  expect_one_line_naming(with(csize - 50, usize), p, "");
  // Flip bytes inside the LZF stream.
  std::string s = whole;
  for (std::size_t k = at + 8; k < at + 8 + 64; ++k) s[k] = static_cast<char>(0xff);
  write_bytes(p, s);
  expect_one_line_naming(thrown_error([&] { io::read_pcd(p); }), p, "LZF");
}

TEST(Corrupt, BadObjIndices) {
  const fs::path dir = temp_dir("obj"), p = dir / "bad.obj";
  write_bytes(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(p); }),
            p.string() + ": line 4: face refers to vertex 4, but 3 are defined so far");
  write_bytes(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(p); }),
            p.string() + ": line 4: face refers to vertex -4, but 3 are defined so far");
  write_bytes(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(p); }),
            p.string() + ": line 4: face refers to vertex 0, but 3 are defined so far");
  write_bytes(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(p); }),
            p.string() + ": line 4: face refers to normal 1, but 0 are defined so far");
  write_bytes(p, "v 0 0 0\nv 1 0\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(p); }), p.string() + ": line 2: vertex needs 3 coordinates, got 2");
  write_bytes(p, "v 0 0 0\nv 1 0 0\nf 1 2\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(p); }), p.string() + ": line 3: face has 2 vertices, needs at least 3");
}

TEST(Corrupt, TruncatedPlyAndStl) {
  const std::string cube = read_text(pcl_test("cube.ply"));
  const fs::path dir = temp_dir("plystl");
  write_bytes(dir / "cube.ply", cube.substr(0, cube.size() - 20));
  EXPECT_EQ(thrown_error([&] { io::read_ply_mesh(dir / "cube.ply"); }),
            (dir / "cube.ply").string() + ": truncated: header says 12 face elements, data holds 10");
  write_bytes(dir / "cube.ply", cube.substr(0, cube.find("end_header")));
  expect_one_line_naming(thrown_error([&] { io::read_ply_cloud(dir / "cube.ply"); }), dir / "cube.ply",
                         "no end_header");
  write_bytes(dir / "cube.ply", replace(cube, "element face 12", "element face 12 x"));
  EXPECT_EQ(thrown_error([&] { io::read_ply_mesh(dir / "cube.ply"); }),
            (dir / "cube.ply").string() + ": line 8: element line needs a name and a count");

  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (int i = 0; i < 10; ++i) m.triangles.push_back({0, 1, 2});
  io::write_stl(m, dir / "t.stl", "binary");
  const std::string stl = read_text(dir / "t.stl");
  write_bytes(dir / "t.stl", stl.substr(0, stl.size() - 120));
  EXPECT_EQ(thrown_error([&] { io::read_stl(dir / "t.stl"); }),
            (dir / "t.stl").string() + ": truncated: header says 10 triangles, data holds 7");
  io::write_stl(m, dir / "a.stl", "ascii");
  const std::string asc = read_text(dir / "a.stl");
  write_bytes(dir / "a.stl", asc.substr(0, asc.size() - 40));
  expect_one_line_naming(thrown_error([&] { io::read_stl(dir / "a.stl"); }), dir / "a.stl", "truncated");
}

TEST(Corrupt, NotThatFormatAtAll) {
  const fs::path dir = temp_dir("junk");
  write_bytes(dir / "x.pcd", "hello world\n");
  EXPECT_EQ(thrown_error([&] { io::read_pcd(dir / "x.pcd"); }),
            (dir / "x.pcd").string() + ": line 1: not a PCD file (starts with 'hello')");
  write_bytes(dir / "x.ply", "");
  EXPECT_EQ(thrown_error([&] { io::read_ply_cloud(dir / "x.ply"); }),
            (dir / "x.ply").string() + ": line 1: not a PLY file (no 'ply' magic)");
  EXPECT_EQ(thrown_error([&] { io::read_cloud_file(dir / "x.las", "auto"); }),
            (dir / "x.las").string() +
                ": cannot tell the format from the extension '.las' (known: .pcd, .ply, .xyz, .obj, .stl, .e57); set `format`");
}

// Empty and all-invalid inputs have nothing to map: each reader says so in one line (issue 13).
TEST(Corrupt, EmptyAndAllInvalidInputsAreRefused) {
  const fs::path dir = temp_dir("empty_inputs");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ";
  write_bytes(dir / "nan.pcd", head + "ascii\nnan 0 0\n1 inf 2\n");
  EXPECT_EQ(thrown_error([&] { io::read_pcd(dir / "nan.pcd"); }),
            (dir / "nan.pcd").string() + ": every one of its 2 points has a non-finite coordinate: no point to map");
  const float nan = std::numeric_limits<float>::quiet_NaN(), bin[6] = {nan, 0, 0, 0, nan, 0};
  write_bytes(dir / "nanb.pcd", head + "binary\n" + std::string(reinterpret_cast<const char*>(bin), sizeof bin));
  EXPECT_EQ(thrown_error([&] { io::read_pcd(dir / "nanb.pcd"); }),
            (dir / "nanb.pcd").string() + ": every one of its 2 points has a non-finite coordinate: no point to map");
  io::CloudReadOptions allow;
  allow.allow_empty = true;
  const auto r = io::read_pcd(dir / "nanb.pcd", allow);
  EXPECT_EQ(r.cloud->size(), 0u);
  EXPECT_EQ(r.nan_dropped, 2u);

  write_bytes(dir / "empty.xyz", "# nothing\n");
  EXPECT_EQ(thrown_error([&] { io::read_xyz(dir / "empty.xyz"); }), (dir / "empty.xyz").string() + ": holds no points: nothing to map");
  write_bytes(dir / "none.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
  EXPECT_EQ(thrown_error([&] { io::read_ply_cloud(dir / "none.ply"); }), (dir / "none.ply").string() + ": holds no points: nothing to map");
  EXPECT_EQ(thrown_error([&] { io::read_ply_mesh(dir / "none.ply"); }), (dir / "none.ply").string() + ": no vertices and no faces: not a mesh");

  write_bytes(dir / "empty.obj", "# exported nothing\no empty\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(dir / "empty.obj"); }), (dir / "empty.obj").string() + ": no vertices and no faces: not a mesh");
  EXPECT_EQ(thrown_error([&] { io::read_mesh_file(dir / "empty.obj", "auto"); }), (dir / "empty.obj").string() + ": no vertices and no faces: not a mesh");
  write_bytes(dir / "points.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_EQ(thrown_error([&] { io::read_obj(dir / "points.obj"); }),
            (dir / "points.obj").string() + ": 2 vertices but no faces: not a mesh (io.read_cloud reads vertices alone)");
  EXPECT_EQ(io::read_cloud_file(dir / "points.obj", "obj").cloud->size(), 2u);
  write_bytes(dir / "empty.stl", "solid e\nendsolid e\n");
  EXPECT_EQ(thrown_error([&] { io::read_stl(dir / "empty.stl"); }), (dir / "empty.stl").string() + ": no vertices and no faces: not a mesh");
}

// A compressed block claiming far more than LZF can expand to is refused before its buffer is allocated: a
// 100M-point header over 10 bytes of data must not reserve 1.2 GB (allocation bounded by the file's size).
TEST(Corrupt, CompressedPcdClaimingMoreThanLzfCanHold) {
  const fs::path dir = temp_dir("lzf_claim");
  std::string pcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100000000\nHEIGHT 1\n"
                    "POINTS 100000000\nDATA binary_compressed\n";
  const std::uint32_t sizes[2] = {10, 1200000000u};
  pcd.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
  pcd.append(10, '\x01');
  write_bytes(dir / "claim.pcd", pcd);
  EXPECT_EQ(thrown_error([&] { io::read_pcd(dir / "claim.pcd"); }),
            (dir / "claim.pcd").string() +
                ": compressed block of 10 bytes cannot expand to the 1200000000 bytes the header's 100000000 points need");
}

// fuzz_ply found it: an ascii list length of "nan" (or 1e30) was cast to an integer before being checked.
TEST(Corrupt, PlyListLengthThatIsNotACount) {
  const fs::path crash = fs::path("tests/fuzz/regressions/ply/nan_list_length.ply");
  for (const char* len : {"nan", "1e30", "-inf"}) {
    const fs::path dir = temp_dir("ply_list_len");
    write_bytes(dir / "f.ply", std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                           "end_header\n0 0 0\n1 0 0\n0 1 0\n") + len + " 0 1 2\n");
    EXPECT_EQ(thrown_error([&] { io::read_ply_mesh(dir / "f.ply"); }),
              (dir / "f.ply").string() + ": line 13: bad list length '" + (std::string(len) == "1e30" ? "1e+30" : len) +
                  "' for vertex_indices")
        << len;
  }
  const std::string msg = thrown_error([&] { io::read_ply_cloud(crash); });
  EXPECT_NE(msg.find("bad list length 'nan'"), std::string::npos) << msg;
}
