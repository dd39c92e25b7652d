// Parameters declared once (cellmap/bind.hpp): the spec a node's params() gives, and the members it fills
// from the validator's own conversion.
#include <gtest/gtest.h>

#include "cellmap/engine/engine.hpp"
#include "cellmap/sdk.hpp"

using namespace cellmap;

namespace {

enum class Rep { Centroid, Nearest };

struct Options {
  double leaf = 0;
  std::uint8_t small = 0;
};

class Bound final : public Node {
 public:
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static NodeSpec spec() { return NodeSpec("test.bound", "binder").output(kCloud, "nothing"); }
  void params(ParamBinder& b) {
    b.real("leaf", o_.leaf, 0.01).range(1e-6, 100).with_unit("m").describe("edge of a cubic voxel");
    b.choice("rep", rep_, "centroid", {{"centroid", Rep::Centroid}, {"nearest", Rep::Nearest}}).describe("which point");
    b.integer("small", o_.small, 7).range(0, 1000).describe("fits a byte up to 255");
    b.boolean("raycast", raycast_, false).describe("cast rays");
    b.real("miss", miss_, 0.4).range(0, 1).describe("only with raycast").when([this] { return raycast_; });
    b.real("hit", hit_, 0.7).range(0, 1).describe("above miss").check([this] { return hit_ > miss_; }, "hit must exceed miss");
    b.vector("matrix", matrix_, {}, 2).make_optional().describe("optional, no default");
    b.vector("offset", offset_, {0, 0}, 2).mark_set(offset_set_)
        .when([this] { return !matrix_; }, "cannot be set together with matrix");
    b.string("name", [this](const std::string& s) {
      if (s == "bad") throw Error("'bad' is no name");
      name_ = "<" + s + ">";
    }, "n");
  }
  void initialize() { initialized_ = true; }
  void run(Context&) override {}

  Options o_;
  Rep rep_ = Rep::Centroid;
  bool raycast_ = false;
  double miss_ = -1, hit_ = 0;
  std::optional<std::vector<double>> matrix_;
  Eigen::Vector2f offset_{-1, -1};
  bool offset_set_ = false;
  std::string name_;
  bool initialized_ = false;
};

// The node from YAML as a graph would give it; `unread` gets the set values the node never read.
std::unique_ptr<Bound> make(const std::string& yaml, std::vector<std::string>* unread = nullptr) {
  static const NodeSpec spec = node_spec<Bound>();
  const Params p(&spec.params, engine::convert_params(spec, yaml, ".", "."));
  auto n = make_instance<Bound>(p);
  if (unread) *unread = p.unread();
  return n;
}

std::string error_of(const std::string& yaml) {
  try {
    make(yaml);
  } catch (const ParamError& e) {
    return e.param() + ": " + e.what();
  }
  return "no error";
}

}  // namespace

TEST(Bind, SpecIsTheBuilderChain) {
  const NodeSpec s = node_spec<Bound>();
  ASSERT_EQ(s.params.size(), 9u);
  const ParamSpec& leaf = s.params[0];
  EXPECT_EQ(leaf.name, "leaf");
  EXPECT_EQ(leaf.type, ParamType::Real);
  EXPECT_EQ(std::get<double>(*leaf.default_value), 0.01);
  EXPECT_EQ(leaf.min, 1e-6);
  EXPECT_EQ(leaf.max, 100);
  EXPECT_EQ(leaf.unit, "m");
  EXPECT_EQ(leaf.doc, "edge of a cubic voxel");
  EXPECT_EQ(s.params[1].type, ParamType::Choice);
  EXPECT_EQ(s.params[1].choices, (std::vector<std::string>{"centroid", "nearest"}));
  EXPECT_EQ(std::get<std::string>(*s.params[1].default_value), "centroid");
  EXPECT_FALSE(s.params[6].default_value.has_value());
  EXPECT_FALSE(s.params[6].required);
  EXPECT_EQ(s.outputs.size(), 1u);
}

TEST(Bind, DefaultsFillEveryMember) {
  std::vector<std::string> unread;
  auto n = make("", &unread);
  EXPECT_EQ(n->o_.leaf, 0.01);
  EXPECT_EQ(n->rep_, Rep::Centroid);
  EXPECT_EQ(n->o_.small, 7);
  EXPECT_EQ(n->miss_, -1);  // raycast is off: not read
  EXPECT_EQ(n->hit_, 0.7);
  EXPECT_FALSE(n->matrix_);
  EXPECT_EQ(n->offset_, Eigen::Vector2f(0, 0));
  EXPECT_FALSE(n->offset_set_);
  EXPECT_EQ(n->name_, "<n>");
  EXPECT_TRUE(n->initialized_);
  EXPECT_TRUE(unread.empty());
}

TEST(Bind, SetValuesGoThroughTheValidatorsConversion) {
  auto n = make("leaf: 2\nrep: nearest\nsmall: 200\nraycast: true\nmiss: 0.1\nmatrix: [1, 2]\nname: x");
  EXPECT_EQ(n->o_.leaf, 2.0);  // an integer in YAML, a real parameter
  EXPECT_EQ(n->rep_, Rep::Nearest);
  EXPECT_EQ(n->o_.small, 200);
  EXPECT_EQ(n->miss_, 0.1);
  EXPECT_EQ(*n->matrix_, (std::vector<double>{1, 2}));
  EXPECT_EQ(n->name_, "<x>");
  const auto o = make("offset: [1, 2.5]");
  EXPECT_TRUE(o->offset_set_);
  EXPECT_EQ(o->offset_, Eigen::Vector2f(1, 2.5f));
}

TEST(Bind, WhatTheSpecChecksFailsBeforeTheNode) {
  EXPECT_THROW(make("leaf: 0"), Error);
  EXPECT_THROW(make("rep: farthest"), Error);
}

TEST(Bind, ConditionsChecksSettersAndIntegersNameTheParameter) {
  std::vector<std::string> unread;
  make("miss: 0.2", &unread);  // raycast is off
  EXPECT_EQ(unread, std::vector<std::string>{"miss"});
  EXPECT_EQ(error_of("matrix: [1, 2]\noffset: [1, 1]"), "offset: parameter 'offset' cannot be set together with matrix");
  EXPECT_EQ(error_of("raycast: true\nmiss: 0.8"), "hit: hit must exceed miss");
  EXPECT_EQ(error_of("name: bad"), "name: 'bad' is no name");
  EXPECT_EQ(error_of("small: 256"), "small: parameter 'small' = 256 does not fit the node's integer");
}

// A graph's default passed on to the node ("${x}" of an x no one set) was chosen by no one: it may stand where
// its `when` does not hold, as it may stay unread (Validator.ADefaultPassedOnNeedNotBeRead). A corpus graph that
// passes sim's bias_amplitude on to a radial bias must run.
TEST(Bind, ADefaultPassedOnMayStandWhereItsWhenFails) {
  static const NodeSpec spec = node_spec<Bound>();
  const auto values = engine::convert_params(spec, "matrix: [1, 2]\noffset: [1, 1]", ".", ".");
  const Params passed(&spec.params, values, {"offset"});
  auto n = make_instance<Bound>(passed);
  EXPECT_EQ(n->offset_, Eigen::Vector2f(-1, -1));  // not filled: matrix is given
  EXPECT_TRUE(passed.unread() == std::vector<std::string>{"offset"});
  EXPECT_FALSE(passed.chosen("offset"));
  EXPECT_TRUE(passed.chosen("matrix"));
  const Params written(&spec.params, values);
  EXPECT_THROW(make_instance<Bound>(written), ParamError);
}

namespace {
struct Twice final : Node {
  static NodeSpec spec() { return NodeSpec("test.twice", "twice"); }
  void params(ParamBinder& b) {
    b.real("a", a, 1);
    b.integer("a", k, 1);
  }
  void run(Context&) override {}
  double a = 0;
  int k = 0;
};
}  // namespace

TEST(Bind, ANameDeclaredTwiceIsRefused) {
  try {
    node_spec<Twice>();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "parameter 'a' is declared twice");
  }
}
