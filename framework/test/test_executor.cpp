#include <nlohmann/json.hpp>

#include "harness.hpp"
#include "report.hpp"
#include "staging.hpp"

using cellmap::testing::Harness;
namespace fs = std::filesystem;

class Executor : public Harness {
 protected:
  cellmap::engine::RunResult run(const std::string& name, int jobs, cellmap::engine::Staging& st) {
    auto e = errors(name);
    EXPECT_TRUE(e.empty()) << (e.empty() ? "" : e[0]);
    return cellmap::engine::execute(*plan, {jobs, false}, st);
  }
};

TEST_F(Executor, RunsChainAndReportsMetrics) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n    params: {n: 100, step: 1}\n"
                  "  - id: b\n    type: test.sum_x\n    inputs: {cloud: a.cloud}\n");
  cellmap::engine::Staging st;
  auto rr = run("g.yaml", 2, st);
  ASSERT_TRUE(rr.ok) << rr.error;
  ASSERT_EQ(rr.nodes[1].metrics.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<double>(rr.nodes[1].metrics[0].second), 4950.0);
  auto j = cellmap::engine::make_report(*plan, rr, reg, {}, 2);
  EXPECT_EQ(j["metrics"]["b.sum_x"].get<double>(), 4950.0);
  EXPECT_EQ(j["metrics"]["a.points"].get<int>(), 100);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["graph"]["hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
}

TEST_F(Executor, IndependentBranchesRunInParallel) {
  cellmap::testing::Rendezvous::arrived = 0;
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n"
                  "  - id: l\n    type: test.rendezvous\n    inputs: {cloud: a.cloud}\n"
                  "  - id: r\n    type: test.rendezvous\n    inputs: {cloud: a.cloud}\n");
  cellmap::engine::Staging st;
  auto rr = run("g.yaml", 2, st);
  EXPECT_TRUE(rr.ok) << rr.error;
  EXPECT_TRUE(rr.nodes[1].overlapped && rr.nodes[2].overlapped);
}

TEST_F(Executor, OneJobRunsBranchesOneAfterAnother) {
  cellmap::testing::Rendezvous::arrived = 0;
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n"
                  "  - id: l\n    type: test.rendezvous\n    inputs: {cloud: a.cloud}\n    params: {peers: 2, timeout_ms: 300}\n"
                  "  - id: r\n    type: test.rendezvous\n    inputs: {cloud: a.cloud}\n    params: {peers: 2, timeout_ms: 300}\n");
  cellmap::engine::Staging st;
  auto rr = run("g.yaml", 1, st);
  EXPECT_FALSE(rr.ok);
  EXPECT_NE(rr.error.find("peers never ran at the same time"), std::string::npos) << rr.error;
}

TEST_F(Executor, FailedRunCommitsNothingAndKeepsTheOldFile) {
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "count.txt") << "old\n";
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n"
                  "  - id: w\n    type: test.write_count\n    inputs: {cloud: a.cloud}\n    params: {fail: true}\n");
  {
    cellmap::engine::Staging st;
    auto rr = run("g.yaml", 2, st);
    EXPECT_FALSE(rr.ok);
    EXPECT_EQ(rr.error, "node 'w' (test.write_count, " + (dir / "g.yaml").string() + ":4:9): asked to fail");
    st.discard();
  }
  std::ifstream in(dir / "out" / "count.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "old");
  int files = 0;
  for (auto& e : fs::directory_iterator(dir / "out")) (void)e, ++files;
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST_F(Executor, SuccessfulRunRenamesIntoPlace) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n    params: {n: 42}\n"
                  "  - id: w\n    type: test.write_count\n    inputs: {cloud: a.cloud}\n");
  cellmap::engine::Staging st;
  auto rr = run("g.yaml", 2, st);
  ASSERT_TRUE(rr.ok) << rr.error;
  EXPECT_FALSE(fs::exists(dir / "out" / "count.txt"));
  auto written = st.commit();
  ASSERT_EQ(written.size(), 1u);
  std::ifstream in(dir / "out" / "count.txt");
  int n = 0;
  in >> n;
  EXPECT_EQ(n, 42);
}
