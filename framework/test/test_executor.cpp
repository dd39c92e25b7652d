#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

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
  // out/ holds count.txt as it was before the run ("old") and nothing else: the run committed nothing.
  void expect_only_the_old_file() {
    std::ifstream in(dir / "out" / "count.txt");
    std::string s;
    in >> s;
    EXPECT_EQ(s, "old");
    int files = 0;
    for (auto& e : fs::directory_iterator(dir / "out")) (void)e, ++files;
    EXPECT_EQ(files, 1) << "a temporary file was left behind";
  }
};

TEST_F(Executor, RunsChainAndReportsMetrics) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n    params: {n: 100, step: 1}\n"
                  "  - id: b\n    type: test.sum_x\n    inputs: {cloud: a.cloud}\n");
  cellmap::engine::Staging st(dir / "out");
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
  cellmap::engine::Staging st(dir / "out");
  auto rr = run("g.yaml", 2, st);
  EXPECT_TRUE(rr.ok) << rr.error;
  EXPECT_TRUE(rr.nodes[1].overlapped && rr.nodes[2].overlapped);
}

TEST_F(Executor, OneJobRunsBranchesOneAfterAnother) {
  cellmap::testing::Rendezvous::arrived = 0;
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n"
                  "  - id: l\n    type: test.rendezvous\n    inputs: {cloud: a.cloud}\n    params: {peers: 2, timeout_ms: 300}\n"
                  "  - id: r\n    type: test.rendezvous\n    inputs: {cloud: a.cloud}\n    params: {peers: 2, timeout_ms: 300}\n");
  cellmap::engine::Staging st(dir / "out");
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
    cellmap::engine::Staging st(dir / "out");
    auto rr = run("g.yaml", 2, st);
    EXPECT_FALSE(rr.ok);
    EXPECT_EQ(rr.error, "node 'w' (test.write_count, " + (dir / "g.yaml").string() + ":4:9): asked to fail");
    st.discard();
  }
  expect_only_the_old_file();
}

// A run its caller gave up (RunHooks::abandon: a live pass that the walk's last supersedes) starts no node after
// that, says so, and its staged file is discarded as a failed run's is.
TEST_F(Executor, AbandonedRunStartsNoFurtherNodeAndCommitsNothing) {
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "count.txt") << "old\n";
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n"
                  "  - id: w\n    type: test.write_count\n    inputs: {cloud: a.cloud}\n"
                  "  - id: s\n    type: test.sum_x\n    inputs: {cloud: a.cloud}\n");
  ASSERT_TRUE(errors("g.yaml").empty());
  std::atomic<bool> abandon{false};
  cellmap::engine::ExecOptions opt{1, false};  // one worker: w runs before s
  opt.abandon = &abandon;
  opt.on_outputs = [&](std::size_t node, const auto&, const auto&) {
    if (plan->nodes[node].graph->id == "w") abandon = true;
  };
  {
    cellmap::engine::Staging st(dir / "out");
    auto rr = cellmap::engine::execute(*plan, opt, st);
    EXPECT_FALSE(rr.ok);
    EXPECT_TRUE(rr.cancelled);
    EXPECT_EQ(rr.error, "abandoned");
    for (const auto& n : rr.nodes) {
      if (n.id == "w") EXPECT_TRUE(n.ran);
      if (n.id == "s") EXPECT_FALSE(n.ran) << "a node started after the run was abandoned";
    }
    st.discard();
  }
  expect_only_the_old_file();
}

TEST_F(Executor, SuccessfulRunRenamesIntoPlace) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n    params: {n: 42}\n"
                  "  - id: w\n    type: test.write_count\n    inputs: {cloud: a.cloud}\n");
  cellmap::engine::Staging st(dir / "out");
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

// A commit killed between two renames: run in a child that stops after `renames` of them and exits, as SIGKILL
// would leave the folder; recover() in this process (the child is gone) must put every earlier output back.
static void commit_and_die(const fs::path& out, std::size_t renames) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      auto* st = new cellmap::engine::Staging(out);  // never destroyed: a killed process cleans nothing
      for (const char* name : {"a.txt", "b.txt", "new.txt", "report.json"})
        std::ofstream(st->stage(out / name)) << "new " << name;
      st->commit(renames);
    } catch (...) {
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the committing child failed";
}

static std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(Executor, KillInsideTheCommitIsRolledBackByTheNextRun) {
  for (std::size_t renames : {0u, 1u, 2u, 3u}) {
    const fs::path out = dir / ("out" + std::to_string(renames));
    fs::create_directories(out);
    for (const char* name : {"a.txt", "b.txt", "report.json"}) std::ofstream(out / name) << "old " << name;
    commit_and_die(out, renames);
    int journals = 0;
    for (auto& e : fs::directory_iterator(out)) journals += e.path().extension() == ".journal";
    EXPECT_EQ(journals, 1) << "after " << renames << " renames";
    const auto r = cellmap::engine::recover(out);
    EXPECT_TRUE(r.problems.empty());
    EXPECT_EQ(r.journals, 1);
    for (const char* name : {"a.txt", "b.txt", "report.json"}) EXPECT_EQ(slurp(out / name), std::string("old ") + name);
    std::vector<std::string> left;
    for (auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"a.txt", "b.txt", "report.json"})) << "after " << renames << " renames";
    EXPECT_EQ(cellmap::engine::recover(out).journals, 0) << "a second recovery finds nothing to do";
  }
}

TEST_F(Executor, CommitWithoutAKillLeavesNoJournalOrBackup) {
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "a.txt") << "old";
  {
    cellmap::engine::Staging st(out);
    std::ofstream(st.stage(out / "a.txt")) << "new";
    st.commit();
  }
  std::vector<std::string> left;
  for (auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"a.txt"});
  EXPECT_EQ(slurp(out / "a.txt"), "new");
}

TEST_F(Executor, AJournalCutShortWhileBeingWrittenTouchesNothing) {
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "a.txt") << "old";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a pid that is gone, as a killed run's is
  const std::string pid = std::to_string(child);
  std::ofstream(out / (".cellmap-commit-" + pid + ".journal.tmp")) << "cellmap-commit 1\n" << (out / "a.txt").string();
  fs::create_hard_link(out / "a.txt", out / (".a.txt.cellmap-bak-" + pid));
  std::ofstream(out / (".a.txt.cellmap-" + pid + "-0.tmp")) << "new, half";
  const auto r = cellmap::engine::recover(out);
  EXPECT_TRUE(r.problems.empty());
  EXPECT_EQ(r.journals, 0) << "a journal still being written records no commit to roll back";
  EXPECT_EQ(slurp(out / "a.txt"), "old");
  std::vector<std::string> left;
  for (auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"a.txt"});
}
