// What this plugin makes opens in Debian's octomap-tools: convert_octree, edit_octree, compare_octrees.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "build.hpp"
#include "pad.hpp"
#include "room.hpp"
#include "tree_ops.hpp"

using namespace cellmap::occupancy;
namespace fs = std::filesystem;

namespace {

int run(const std::string& cmd, std::string* out = nullptr) {
  std::string full = cmd + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  if (!p) return -1;
  char buf[512];
  std::string text;
  while (fgets(buf, sizeof buf, p)) text += buf;
  if (out) *out = text;
  return pclose(p);
}

std::unique_ptr<octomap::OcTree> read_any(const std::string& path) {
  if (path.size() > 3 && path.substr(path.size() - 3) == ".bt") {
    auto t = std::make_unique<octomap::OcTree>(0.1);
    if (!t->readBinary(path)) return nullptr;
    return t;
  }
  std::unique_ptr<octomap::AbstractOcTree> a(octomap::AbstractOcTree::read(path));
  auto* t = dynamic_cast<octomap::OcTree*>(a.get());
  if (!t) return nullptr;
  a.release();
  return std::unique_ptr<octomap::OcTree>(t);
}

}  // namespace

TEST(OctomapTools, ReadWhatWeWrite) {
  const fs::path dir = fs::temp_directory_path() / ("occupancy_tools_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<RayScan> scans;
  for (unsigned i = 0; i < 2; ++i) clouds.push_back(room::scan(room::origin(i), 1000, 7 + i));
  for (unsigned i = 0; i < 2; ++i) scans.push_back({room::origin(i), clouds[i]});
  auto built = raycast_scans(scans, 0.1, {}, -1, 2, "scans");
  auto padded = pad(*built, 1);
  const std::string bt = (dir / "map.bt").string(), ot = (dir / "map.ot").string();
  ASSERT_TRUE(padded->writeBinaryConst(bt));
  ASSERT_TRUE(padded->write(ot));
  const CellCounts want = count_cells(*padded);

  // .bt -> .ot through the tool: the same occupied and free cells (binary keeps only the classes).
  const std::string conv = (dir / "conv.ot").string();
  ASSERT_EQ(run("convert_octree " + bt + " " + conv), 0);
  auto c = read_any(conv);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->getResolution(), 0.05);
  EXPECT_EQ(count_cells(*c).occupied, want.occupied);
  EXPECT_EQ(count_cells(*c).free, want.free);

  // edit_octree reads .bt and writes it back; an offset of zero changes no cell.
  const std::string edited = (dir / "edited.bt").string();
  ASSERT_EQ(run("edit_octree -o " + edited + " --offset 0 0 0 " + bt), 0);
  auto e = read_any(edited);
  ASSERT_TRUE(e);
  EXPECT_EQ(count_cells(*e).occupied, want.occupied);

  // compare_octrees on .ot: our full-probability file against its own .ot -> .ot conversion.
  const std::string copy = (dir / "copy.ot").string();
  ASSERT_EQ(run("convert_octree " + ot + " " + copy), 0);
  std::string report;
  ASSERT_EQ(run("compare_octrees " + ot + " " + copy, &report), 0) << report;
  EXPECT_NE(report.find("KLD: 0\n"), std::string::npos) << report;
  fs::remove_all(dir);
}
