// .bt/.ot through liboctomap, checked by Debian's octomap-tools.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <regex>
#include <sstream>

#include "cellmap/error.hpp"
#include "helpers.hpp"
#include "octomap_files.hpp"

using namespace iotest;

namespace {

octomap::OcTree sample_tree() {
  octomap::OcTree t(0.05);
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y) {
      t.updateNode(octomap::point3d(x * 0.05f, y * 0.05f, 0.0f), true);
      t.updateNode(octomap::point3d(x * 0.05f, y * 0.05f, 0.5f), false);
    }
  t.updateInnerOccupancy();
  return t;
}

std::size_t count_occupied(const octomap::OcTree& t) {
  std::size_t n = 0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) n += t.isNodeOccupied(*it);
  return n;
}

std::string error_of(const fs::path& p) {
  try {
    cellmap::io::read_octomap(p);
  } catch (const cellmap::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Octomap, RoundTripsBothFormats) {
  const octomap::OcTree t = sample_tree();
  const fs::path dir = temp_dir("octo");
  cellmap::io::write_octomap(t, dir / "m.bt", "auto");
  cellmap::io::write_octomap(t, dir / "m.ot", "auto");
  for (const char* f : {"m.bt", "m.ot"}) {
    SCOPED_TRACE(f);
    const auto back = cellmap::io::read_octomap(dir / f);
    EXPECT_EQ(back->size(), t.size());
    EXPECT_EQ(back->getNumLeafNodes(), t.getNumLeafNodes());
    EXPECT_DOUBLE_EQ(back->getResolution(), 0.05);
    EXPECT_EQ(count_occupied(*back), count_occupied(t));
  }
  // .ot keeps log-odds exactly.
  const auto ot = cellmap::io::read_octomap(dir / "m.ot");
  EXPECT_TRUE(*ot == t);
  // Our .bt (header written here, so liboctomap prints nothing) is the library's own output byte for byte.
  std::ostringstream library;
  ASSERT_TRUE(t.writeBinaryConst(library));
  EXPECT_EQ(iotest::read_text(dir / "m.bt"), library.str());
}

TEST(Octomap, OctomapToolsOpenWhatWeWrite) {
  const octomap::OcTree t = sample_tree();
  const fs::path dir = temp_dir("octotools");
  cellmap::io::write_octomap(t, dir / "m.bt", "bt");
  cellmap::io::write_octomap(t, dir / "m.ot", "ot");
  std::string out;
  // convert_octree reads our .bt and writes a .ot that we read back to the same tree.
  ASSERT_EQ(run("convert_octree " + (dir / "m.bt").string() + " " + (dir / "conv.ot").string(), &out), 0) << out;
  const auto conv = cellmap::io::read_octomap(dir / "conv.ot");
  EXPECT_EQ(conv->size(), t.size());
  EXPECT_EQ(count_occupied(*conv), count_occupied(t));
  // edit_octree reads our .bt, shifts it, and writes a .bt we read.
  ASSERT_EQ(run("edit_octree -o " + (dir / "edit.bt").string() + " --offset 1 0 0 " + (dir / "m.bt").string(), &out), 0)
      << out;
  const auto edited = cellmap::io::read_octomap(dir / "edit.bt");
  EXPECT_EQ(edited->getNumLeafNodes(), t.getNumLeafNodes());
  // compare_octrees (only .ot) reads our .ot and a copy convert_octree made of it: same nodes, zero divergence.
  ASSERT_EQ(run("convert_octree " + (dir / "m.ot").string() + " " + (dir / "same.ot").string(), &out), 0) << out;
  ASSERT_EQ(run("compare_octrees " + (dir / "m.ot").string() + " " + (dir / "same.ot").string(), &out), 0) << out;
  const std::regex done("Done \\((\\d+) nodes\\)");
  std::vector<std::size_t> sizes;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), done); it != std::sregex_iterator(); ++it)
    sizes.push_back(std::stoul((*it)[1]));
  EXPECT_EQ(sizes, (std::vector<std::size_t>{t.size(), t.size()})) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("KLD: ([-0-9.e+]+)"))) << out;
  EXPECT_EQ(std::stod(m[1]), 0.0) << out;
}

TEST(Octomap, DamagedFilesAreErrors) {
  const octomap::OcTree t = sample_tree();
  const fs::path dir = temp_dir("octobad");
  cellmap::io::write_octomap(t, dir / "m.bt", "bt");
  cellmap::io::write_octomap(t, dir / "m.ot", "ot");
  for (const char* f : {"m.bt", "m.ot"}) {
    const std::string s = read_text(dir / f);
    const fs::path cut = dir / (std::string("cut_") + f);
    write_bytes(cut, s.substr(0, s.size() / 2));
    EXPECT_NE(error_of(cut).find(cut.string() + ": truncated: header says " + std::to_string(t.size()) + " nodes"),
              std::string::npos)
        << error_of(cut);
  }
  write_bytes(dir / "x.bt", "# Octomap OcTree binary file\nid OcTree\nsize 10\nres -1\ndata\n");
  EXPECT_EQ(error_of(dir / "x.bt"), (dir / "x.bt").string() + ": line 4: res '-1' is not a positive length");
  write_bytes(dir / "c.ot", "# Octomap OcTree file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n");
  EXPECT_EQ(error_of(dir / "c.ot"), (dir / "c.ot").string() + ": holds an octomap::ColorOcTree, not an OcTree");
  write_bytes(dir / "p.bt", "PCD\n");
  EXPECT_NE(error_of(dir / "p.bt").find(": line 1: not an OctoMap .bt file"), std::string::npos);
  // A chain of nodes each naming one child, 40 deep: liboctomap's reader would recurse on it without a bound.
  std::string chain = "# Octomap OcTree file\nid OcTree\nsize 40\nres 0.1\ndata\n";
  for (int i = 0; i < 40; ++i) chain += std::string("\0\0\0\0\x01", 5);
  write_bytes(dir / "deep.ot", chain);
  EXPECT_EQ(error_of(dir / "deep.ot"), (dir / "deep.ot").string() + ": node 17 has children below an OcTree's 16 levels");
  write_bytes(dir / "more.ot", "# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n" +
                                   std::string("\0\0\0\0\x01\0\0\0\0\0", 10));
  EXPECT_EQ(error_of(dir / "more.ot"), (dir / "more.ot").string() + ": header says 1 nodes, the data holds more");
}
