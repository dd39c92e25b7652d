#include "cellmap/yaml_budget.hpp"
#include "harness.hpp"

using cellmap::testing::Harness;
using ::testing::ElementsAre;

class GraphLoader : public Harness {};

TEST_F(GraphLoader, YamlSyntaxErrorIsLocated) {
  write("g.yaml", "nodes:\n  - id: a\n    type: [test.line\n");
  auto e = errors("g.yaml");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("g.yaml:4:1: error: YAML syntax error:", 0), 0u) << e[0];
}

TEST_F(GraphLoader, SubstitutesParamsAndCommandLineOverrides) {
  write("g.yaml", "params:\n  n: 7\n  name: line\nnodes:\n  - id: a\n    type: test.line\n    params: {n: \"${n}\"}\n");
  ASSERT_TRUE(errors("g.yaml", {{"n", "12"}}).empty());
  EXPECT_EQ(plan->nodes[0].graph->params.at("n").value.Scalar(), "12");
  EXPECT_THAT(errors("g.yaml", {{"m", "1"}}),
              ElementsAre(testing::HasSubstr("error: the graph ")));
  EXPECT_THAT(errors("g.yaml", {{"m", "1"}}), ElementsAre(testing::HasSubstr("has no parameter 'm' (did you mean 'n'?)")));
}

TEST_F(GraphLoader, UndefinedSubstitutionIsLocated) {
  write("g.yaml", "params: {step: 0.1}\nnodes:\n  - id: a\n    type: test.line\n    params: {step: \"${stepp}\"}\n");
  EXPECT_THAT(errors("g.yaml"), ElementsAre("g.yaml:5:20: error: undefined parameter '${stepp}' (did you mean 'step'?)"));
}

TEST_F(GraphLoader, IncludeFlattensWithPrefixInputsAndOutputs) {
  write("sub/chain.yaml",
        "params: {n: 3}\n"
        "inputs: {cloud: points to sum}\n"
        "outputs: {cloud: second.cloud}\n"
        "nodes:\n"
        "  - id: first\n    type: test.sum_x\n    inputs: {cloud: graph.cloud}\n"
        "  - id: second\n    type: test.sum_x\n    inputs: {cloud: first.cloud}\n");
  write("g.yaml",
        "nodes:\n"
        "  - id: src\n    type: test.line\n"
        "  - id: chain\n    include: sub/chain.yaml\n    inputs: {cloud: src.cloud}\n"
        "  - id: last\n    type: test.sum_x\n    inputs: {cloud: chain.cloud}\n");
  ASSERT_TRUE(errors("g.yaml").empty()) << errors("g.yaml")[0];
  std::vector<std::string> ids;
  for (const auto& n : plan->graph.nodes) ids.push_back(n.id);
  EXPECT_THAT(ids, ElementsAre("src", "chain/first", "chain/second", "last"));
  EXPECT_EQ(plan->graph.nodes[1].inputs[0].wires[0].node, "src");
  EXPECT_EQ(plan->graph.nodes[3].inputs[0].wires[0].node, "chain/second");
  EXPECT_EQ(plan->graph.files.size(), 2u);
}

TEST_F(GraphLoader, IncludeErrorsNameTheSubGraph) {
  write("sub.yaml", "params: {n: 3}\ninputs: {cloud: x}\noutputs: {cloud: a.cloud}\nnodes:\n  - id: a\n    type: test.sum_x\n    inputs: {cloud: graph.cloud}\n");
  write("g.yaml",
        "nodes:\n  - id: s\n    include: sub.yaml\n    params: {m: 1}\n    inputs: {clod: x.cloud}\n"
        "  - id: t\n    type: test.sum_x\n    inputs: {cloud: s.clod}\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre("g.yaml:4:14: error: the graph sub.yaml has no parameter 'm' (did you mean 'n'?)",
                          "g.yaml:5:14: error: sub-graph 's' (sub.yaml) has no input 'clod' (did you mean 'cloud'?)",
                          "g.yaml:8:21: error: sub-graph 's' has no output 'clod' (did you mean 'cloud'?)"));
}

TEST_F(GraphLoader, IncludeCycleIsRefused) {
  write("a.yaml", "nodes:\n  - id: b\n    include: b.yaml\n");
  write("b.yaml", "nodes:\n  - id: a\n    include: a.yaml\n");
  auto e = errors("a.yaml");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_THAT(e[0], testing::HasSubstr("graph includes itself"));
}

TEST_F(GraphLoader, UnknownKeysGetSuggestions) {
  write("g.yaml", "nodez: []\n");
  EXPECT_THAT(errors("g.yaml"), ElementsAre("g.yaml:1:1: error: unknown top-level key 'nodez' (did you mean 'nodes'?)",
                                            "g.yaml:1:1: error: graph has no 'nodes' list"));
}

TEST_F(GraphLoader, HashIsStableAndChangesWithParams) {
  write("g.yaml", "params: {n: 5}\nnodes:\n  - id: a\n    type: test.line\n    params: {n: \"${n}\"}\n");
  ASSERT_TRUE(errors("g.yaml").empty());
  const auto h1 = plan->graph.hash();
  ASSERT_TRUE(errors("g.yaml").empty());
  EXPECT_EQ(plan->graph.hash(), h1);
  ASSERT_TRUE(errors("g.yaml", {{"n", "6"}}).empty());
  EXPECT_NE(plan->graph.hash(), h1);
}

// The alias budget (cellmap/yaml_budget.hpp) counts what a text expands to, not what it spells: here the map, three
// keys, the anchored list of four nodes and two aliases of four each, 16 in all.
TEST(YamlBudget, CountsAnAliasAsItsAnchorsSubtree) {
  const std::string text = "a: &x [1, 2, 3]\nb: *x\nc: *x\n";
  EXPECT_FALSE(cellmap::yaml_excess(text, 16));
  const auto x = cellmap::yaml_excess(text, 15);
  ASSERT_TRUE(x);
  EXPECT_EQ(x->line, 3);
  EXPECT_EQ(x->column, 4);
  EXPECT_EQ(x->message.rfind("alias '*x' (4 nodes) expands the document beyond 15 YAML nodes", 0), 0u) << x->message;
  EXPECT_FALSE(cellmap::yaml_excess("a: [unclosed\n", 15)) << "a syntax error is the loader's to report";
}

// An alias inside the node it names makes yaml-cpp build a node that contains itself; the validator recursed on it
// until the stack overflowed (the graph fuzz target's finding). Refused at the alias, however deep it sits.
TEST(YamlBudget, AnAliasInsideTheNodeItNamesIsRefused) {
  const auto x = cellmap::yaml_excess("a: &a [1, *a]\n");
  ASSERT_TRUE(x);
  EXPECT_EQ(x->line, 1);
  EXPECT_EQ(x->column, 11);
  EXPECT_EQ(x->message, "alias '*a' lies inside the node it names: the document would be infinite (a recursive "
                        "alias); write the value out");
  const auto deep = cellmap::yaml_excess("m: &m\n  k: [x, {y: [*m]}]\n");
  ASSERT_TRUE(deep);
  EXPECT_EQ(deep->line, 2);
  EXPECT_FALSE(cellmap::yaml_excess("a: &a [1]\nb: [*a, *a]\n")) << "an alias after its node has ended is fine";
}

// Through the graph loader: refused at the alias, with the file's name, before the graph is walked.
TEST_F(GraphLoader, NestedAliasesBeyondTheBudgetAreRefusedAtTheAlias) {
  std::string laughs = "params:\n  l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k < 8; ++k)
    laughs += "  l" + std::to_string(k) + ": &l" + std::to_string(k) + " [" +
              [&] {
                std::string a;
                for (int i = 0; i < 10; ++i) a += (i ? ", *l" : "*l") + std::to_string(k - 1);
                return a;
              }() +
              "]\n";
  write("g.yaml", laughs + "nodes:\n  - id: a\n    type: test.line\n");
  EXPECT_THAT(errors("g.yaml"),
              ElementsAre(testing::StartsWith("g.yaml:7:47: error: alias '*l4' (111111 nodes) expands the document "
                                              "beyond 1000000 YAML nodes (the alias budget)")));
}
