// Edit files: parsing with located errors, a bit-exact write/read round trip, applying, and the
// save / load / edit cycle through OctoMap's own file formats.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "cellmap/error.hpp"
#include "edits.hpp"
#include "tree_ops.hpp"

using namespace cellmap;
using namespace cellmap::occupancy;

namespace {

// This process's folder, removed at its exit (each run left its own behind).
std::filesystem::path tmpdir() {
  static const struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("occupancy_test_" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } folder;
  return folder.path;
}

std::string write(const std::string& name, const std::string& text) {
  const auto p = (tmpdir() / name).string();
  std::ofstream(p) << text;
  return p;
}

// As occupancy.read_edits reads a file with the robot wired (a file may then omit its frame).
std::string error_of(const std::string& path, const std::optional<std::string>& robot_base = std::string("panda_link0")) {
  try {
    read_edits(path, robot_base);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

bool same(const VoxelEditSet& a, const VoxelEditSet& b) {
  if (a.frame != b.frame || a.edits.size() != b.edits.size()) return false;
  for (std::size_t i = 0; i < a.edits.size(); ++i)
    if (a.edits[i].op != b.edits[i].op || a.edits[i].a != b.edits[i].a || a.edits[i].b != b.edits[i].b) return false;
  return true;
}

bool occupied_at(const octomap::OcTree& t, double x, double y, double z) {
  auto* n = t.search(x, y, z);
  return n && t.isNodeOccupied(n);
}
bool free_at(const octomap::OcTree& t, double x, double y, double z) {
  auto* n = t.search(x, y, z);
  return n && !t.isNodeOccupied(n);
}

const char* kYaml = R"(frame: base_link
edits:
  - {op: add, at: [0.51, 0.02, 0.33]}
  - {op: remove, at: [0.12, 0.12, 0.12]}
  - op: move
    from: [0.26, 0.26, 0.26]
    to: [0.1, 0.9, 0.3]
  - {op: fill_box, min: [1.0, 1.0, 0.0], max: [1.2, 1.1, 0.1]}
  - {op: clear_box, min: [1.05, 1.0, 0.0], max: [1.1, 1.1, 0.1]}
)";

}  // namespace

TEST(Edits, ParsesEveryOpWithSourceLines) {
  const auto set = read_edits(write("e.yaml", kYaml));
  ASSERT_EQ(set.edits.size(), 5u);
  EXPECT_EQ(set.frame, "base_link");
  EXPECT_EQ(set.edits[2].op, VoxelEdit::Op::Move);
  EXPECT_EQ(set.edits[2].b, Eigen::Vector3d(0.1, 0.9, 0.3));
  EXPECT_EQ(set.edits[3].op, VoxelEdit::Op::FillBox);
  EXPECT_EQ(set.edits[2].source, (tmpdir() / "e.yaml").string() + ":5");
}

TEST(Edits, JsonReadsTheSame) {
  const auto a = read_edits(write("a.yaml", kYaml));
  const auto b = read_edits(write("a.json", edits_to_text(a, true)));
  EXPECT_TRUE(same(a, b));
  EXPECT_EQ(edits_to_text(a, true).front(), '{');
}

TEST(Edits, WriteReadRoundTripIsBitExact) {
  VoxelEditSet set;
  set.frame = "base_link";
  set.edits.push_back({VoxelEdit::Op::Add, {0.1 + 0.2, 1.0 / 3.0, -2.5e-7}, {}, ""});
  set.edits.push_back({VoxelEdit::Op::Move, {1, 2, 3}, {4.000000000000001, 5, 6}, ""});
  set.edits.push_back({VoxelEdit::Op::ClearBox, {-1, -1, -1}, {1, 1, 1}, ""});
  for (const char* name : {"rt.yaml", "rt.json"}) {
    const auto p = (tmpdir() / name).string();
    write_edits(set, p);
    const auto back = read_edits(p);
    EXPECT_TRUE(same(set, back)) << name;
    const auto again = (tmpdir() / ("again_" + std::string(name))).string();
    write_edits(back, again);
    std::ifstream f1(p), f2(again);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f1), {}), std::string(std::istreambuf_iterator<char>(f2), {}));
  }
}

TEST(Edits, LocatedErrors) {
  const auto p1 = write("bad1.yaml", "edits:\n  - {op: add, at: [1, 2, 3]}\n  - {op: grow, at: [1, 2, 3]}\n");
  EXPECT_EQ(error_of(p1), p1 + ":3:10: edit 2: unknown op 'grow' (expected add, remove, move, fill_box or clear_box)");
  const auto p2 = write("bad2.yaml", "edits:\n  - {op: add, at: [1, 2]}\n");
  EXPECT_EQ(error_of(p2), p2 + ":2:19: edit 1: at must be a list of 3 numbers");
  const auto p3 = write("bad3.yaml", "edits:\n  - {op: fill_box, min: [0, 0, 0], max: [1, -1, 1]}\n");
  EXPECT_EQ(error_of(p3), p3 + ":2:41: edit 1: max must not be below min on any axis");
  const auto p4 = write("bad4.yaml", "edits:\n  - {op: add, at: [1, x, 3]}\n");
  EXPECT_EQ(error_of(p4), p4 + ":2:23: edit 1: at[1] must be a finite number, got 'x'");
  const auto p5 = write("bad5.json", "{\"edits\": [{\"op\": \"add\", \"at\": [1, 2, 3], \"colour\": 1}]}");
  EXPECT_EQ(error_of(p5), p5 + ":1:43: edit 1: unknown key 'colour' (expected one of: at, op)");
  const auto p6 = write("bad6.yaml", "edits: [ {op: add\n");
  EXPECT_NE(error_of(p6).find(p6 + ":"), std::string::npos);
  EXPECT_EQ(error_of((tmpdir() / "missing.yaml").string()), (tmpdir() / "missing.yaml").string() + ": no such file");
}

// The file's frame is the robot's base frame: a file without one is in it, one naming another is refused with
// its line and both names; with no robot known, the file must name its frame.
TEST(Edits, FrameIsTheRobotsBase) {
  const auto bare = write("bare.yaml", "edits:\n  - {op: add, at: [1, 2, 3]}\n");
  EXPECT_EQ(read_edits(bare, std::string("panda_link0")).frame, "panda_link0");
  EXPECT_EQ(error_of(bare, std::nullopt), bare + ":1:1: edit file names no frame: add `frame: LINK`, or wire the "
                                                 "robot (robot.model), whose base frame a file without one is in");
  const auto other = write("other.yaml", "frame: base_link\nedits: []\n");
  EXPECT_EQ(error_of(other), other + ":1:8: frame 'base_link' is not the robot's base frame 'panda_link0'");
  EXPECT_EQ(read_edits(other).frame, "base_link");
}

TEST(Edits, ApplySnapsToTheGrid) {
  auto tree = make_tree(0.05, {});
  tree->updateNode(0.12, 0.12, 0.12, true);
  tree->updateNode(0.26, 0.26, 0.26, true);
  const auto set = read_edits(write("apply.yaml", kYaml));
  EditStats st;
  apply_edits(*tree, set, true, &st);
  EXPECT_TRUE(occupied_at(*tree, 0.5001, 0.0499, 0.3001));  // the voxel [0.50,0.55) x [0,0.05) x [0.30,0.35)
  EXPECT_TRUE(free_at(*tree, 0.12, 0.12, 0.12));
  EXPECT_TRUE(free_at(*tree, 0.26, 0.26, 0.26));
  EXPECT_TRUE(occupied_at(*tree, 0.1, 0.9, 0.3));
  EXPECT_TRUE(occupied_at(*tree, 1.01, 1.01, 0.01));
  EXPECT_TRUE(occupied_at(*tree, 1.16, 1.01, 0.01));
  EXPECT_TRUE(free_at(*tree, 1.06, 1.01, 0.01));
  EXPECT_EQ(st.voxels["fill_box"], 5 * 3 * 3);
  EXPECT_EQ(st.voxels["clear_box"], 2 * 3 * 3);
  EXPECT_EQ(st.edits["move"], 1);

  // Applying it again: the removed voxel is gone, so strict mode names the edit's line.
  try {
    apply_edits(*tree, set, true);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), set.edits[1].source + ": remove from (0.12, 0.12, 0.12): no occupied voxel there");
  }
  EditStats st2;
  apply_edits(*tree, set, false, &st2);
  EXPECT_EQ(st2.skipped, 2);
}

TEST(Edits, SaveLoadEditRepeatedly) {
  auto tree = make_tree(0.05, {});
  for (double x = 0.0; x < 1.0; x += 0.05) tree->updateNode(x + 0.01, 0.51, 0.01, true);
  VoxelEditSet set;
  set.edits.push_back({VoxelEdit::Op::Add, {2.01, 2.01, 0.01}, {}, "e:1"});
  const auto dir = tmpdir();
  octomap::OcTree reference(*tree);
  for (int round = 0; round < 3; ++round) {
    // Export then import changes nothing: the .ot (full log-odds) and .bt (thresholded) files read back
    // with the same cells.
    const auto ot = (dir / "cycle.ot").string(), bt = (dir / "cycle.bt").string();
    ASSERT_TRUE(tree->write(ot));
    // writeBinary (non-const) would turn the tree itself to maximum likelihood; the const one does not.
    ASSERT_TRUE(static_cast<const octomap::OcTree&>(*tree).writeBinaryConst(bt));
    std::unique_ptr<octomap::AbstractOcTree> r(octomap::AbstractOcTree::read(ot));
    auto* loaded = dynamic_cast<octomap::OcTree*>(r.get());
    ASSERT_NE(loaded, nullptr);
    EXPECT_EQ(leaves_of(*loaded), leaves_of(*tree));
    octomap::OcTree from_bt(0.05);
    ASSERT_TRUE(from_bt.readBinary(bt));
    EXPECT_EQ(count_cells(from_bt).occupied, count_cells(*tree).occupied);
    // Edit the loaded map and carry on with it.
    set.edits[0].a += Eigen::Vector3d(0.05, 0, 0);
    apply_edits(*loaded, set, true);
    apply_edits(reference, set, true);
    tree = std::make_unique<octomap::OcTree>(*loaded);
  }
  EXPECT_EQ(leaves_of(*tree), leaves_of(reference));
  EXPECT_EQ(count_cells(*tree).occupied, 20u + 3u);
}
