#include "harness.hpp"

using cellmap::testing::Harness;
using ::testing::ElementsAre;

class Validator : public Harness {};

TEST_F(Validator, UnknownTypeSuggestsTheClosest) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.lin\n");
  EXPECT_THAT(errors("g.yaml"), ElementsAre("g.yaml:3:11: error: unknown node type 'test.lin' (did you mean 'test.line'?)"));
}

TEST_F(Validator, DuplicateId) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n  - id: a\n    type: test.line\n");
  EXPECT_THAT(errors("g.yaml"), ElementsAre("g.yaml:4:9: error: duplicate node id 'a' (first defined at g.yaml:2:9)"));
}

TEST_F(Validator, UnknownPortsAndNodes) {
  write("g.yaml",
        "nodes:\n  - id: a\n    type: test.line\n"
        "  - id: b\n    type: test.sum_x\n    inputs: {cloud: a.clod}\n"
        "  - id: c\n    type: test.sum_x\n    inputs: {clud: a.cloud, cloud: aa.cloud}\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre("g.yaml:6:21: error: unknown output port 'clod' on node 'a' (test.line) (did you mean 'cloud'?)",
                          "g.yaml:9:14: error: unknown input port 'clud' on test.sum_x (did you mean 'cloud'?)",
                          "g.yaml:9:36: error: input 'cloud' of node 'c' (test.sum_x) is wired to 'aa.cloud', but there is no node 'aa' (did you mean 'a'?)"));
}

TEST_F(Validator, RequiredInputAndParam) {
  write("g.yaml", "nodes:\n  - id: b\n    type: test.sum_x\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre("g.yaml:2:9: error: required input 'cloud' (cloud) of node 'b' (test.sum_x) is not connected"));
}

TEST_F(Validator, ParameterTypeRangeAndUnknown) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n    params: {n: many, step: -1, stp: 2}\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre("g.yaml:4:17: error: parameter 'n' of node 'a' (test.line) must be an integer, got 'many'",
                          "g.yaml:4:29: error: parameter 'step' of node 'a' (test.line) = -1 is below its minimum 0 m",
                          "g.yaml:4:33: error: unknown parameter 'stp' for test.line (did you mean 'step'?)"));
}

TEST_F(Validator, Cycle) {
  write("g.yaml",
        "nodes:\n  - id: a\n    type: test.sum_x\n    inputs: {cloud: b.cloud}\n"
        "  - id: b\n    type: test.sum_x\n    inputs: {cloud: a.cloud}\n");
  EXPECT_THAT(errors("g.yaml"), ElementsAre("g.yaml:2:9: error: cycle in the graph: a -> b -> a"));
}

TEST_F(Validator, SetButNeverRead) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.conditional\n    params: {b: 2}\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre("g.yaml:4:14: error: parameter 'b' of node 'a' (test.conditional) was set but is never read with these settings"));
  write("h.yaml", "nodes:\n  - id: a\n    type: test.conditional\n    params: {b: 2, use_b: true}\n");
  EXPECT_TRUE(errors("h.yaml").empty());
}

// A graph's default that reaches a node through "${x}" was chosen by no one for it: a shipped graph's
// align_frames: 10 must not refuse a cell that sets align: none. What someone writes or --sets must still be read.
TEST_F(Validator, ADefaultPassedOnNeedNotBeRead) {
  write("sub.yaml", "params:\n  b: 2\n  use_b: true\nnodes:\n  - id: a\n    type: test.conditional\n"
                    "    params: {b: \"${b}\", use_b: \"${use_b}\"}\n");
  write("g.yaml", "params:\n  use: false\nnodes:\n  - id: s\n    include: sub.yaml\n    params: {use_b: \"${use}\"}\n");
  EXPECT_TRUE(errors("g.yaml").empty());
  const std::string unread =
      "sub.yaml:7:14: error: parameter 'b' of node 's/a' (test.conditional) was set but is never read with these settings";
  EXPECT_THAT(errors("g.yaml", {{"use", "false"}}), ElementsAre());
  write("h.yaml", "nodes:\n  - id: s\n    include: sub.yaml\n    params: {use_b: false, b: 3}\n");
  EXPECT_THAT(errors("h.yaml"), ElementsAre(unread));
  write("k.yaml", "params:\n  b: 4\nnodes:\n  - id: s\n    include: sub.yaml\n    params: {use_b: false, b: \"${b}\"}\n");
  EXPECT_TRUE(errors("k.yaml").empty());
  EXPECT_THAT(errors("k.yaml", {{"b", "5"}}), ElementsAre(unread));
}

TEST_F(Validator, ConstructorParamErrorPointsAtTheParameter) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.conditional\n    params: {a: -1}\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre("g.yaml:4:17: error: node 'a' (test.conditional): a must not be negative when b is unused"));
}

TEST_F(Validator, OutputPathsResolveAgainstOutDir) {
  write("g.yaml", "nodes:\n  - id: a\n    type: test.line\n  - id: w\n    type: test.write_count\n    inputs: {cloud: a.cloud}\n    params: {path: sub/n.txt}\n");
  ASSERT_TRUE(errors("g.yaml").empty());
  EXPECT_EQ(plan->nodes[1].output_files.at(0).path, dir / "out" / "sub" / "n.txt");
}
