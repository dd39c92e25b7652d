#include "cellmap/yaml_budget.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

namespace cellmap {
namespace {

struct Stop {};  // thrown out of the parser once the budget is crossed

// Counts the nodes the document expands to: one per scalar, null, list and map, and an alias as many as its
// anchor's subtree (known once the anchored node has ended). An alias inside the node it names (`&a [1, *a]`)
// is refused: yaml-cpp builds it as a node that contains itself, and every walk over it recursed until the
// stack overflowed (found by the graph fuzz target).
class Counter final : public YAML::EventHandler {
 public:
  explicit Counter(std::size_t budget) : budget_(budget) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { pending_name_ = name; }
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { leaf(m, a); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string&) override { leaf(m, a); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    for (const auto& [open, start] : open_)
      if (open == a) refuse(m, fmt::format("alias '*{}' lies inside the node it names: the document would be "
                                           "infinite (a recursive alias); write the value out", label(a)));
    const auto it = size_.find(a);
    add(it == size_.end() ? 1 : it->second, m, a);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    open(m, a);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    open(m, a);
  }
  void OnMapEnd() override { close(); }

  std::optional<YamlExcess> excess;

 private:
  void name(YAML::anchor_t a) {
    if (a && !pending_name_.empty()) names_[a] = pending_name_;
    pending_name_.clear();
  }
  void leaf(const YAML::Mark& m, YAML::anchor_t a) {
    name(a);
    add(1, m, 0);
    if (a) size_[a] = 1;
  }
  void open(const YAML::Mark& m, YAML::anchor_t a) {
    name(a);
    add(1, m, 0);
    open_.push_back({a, total_ - 1});
  }
  void close() {
    if (open_.empty()) return;
    const auto [a, start] = open_.back();
    open_.pop_back();
    if (a) size_[a] = total_ - start;
  }
  void add(std::size_t n, const YAML::Mark& m, YAML::anchor_t alias) {
    total_ = n > budget_ - std::min(total_, budget_) ? budget_ + 1 : total_ + n;
    if (total_ <= budget_) return;
    const std::string what = alias ? fmt::format("alias '*{}' ({} nodes)", label(alias), n) : std::string("this node");
    refuse(m, fmt::format("{} expands the document beyond {} YAML nodes (the alias budget): aliases nested in "
                          "aliases multiply; write the values out, or share less",
                          what, budget_));
  }
  std::string label(YAML::anchor_t a) const {
    const auto it = names_.find(a);
    return it == names_.end() ? std::string("?") : it->second;
  }
  [[noreturn]] void refuse(const YAML::Mark& m, std::string why) {
    excess = YamlExcess{m.line + 1, m.column + 1, std::move(why)};
    throw Stop{};
  }

  std::size_t budget_;
  std::size_t total_ = 0;
  std::map<YAML::anchor_t, std::size_t> size_;
  std::map<YAML::anchor_t, std::string> names_;
  std::vector<std::pair<YAML::anchor_t, std::size_t>> open_;
  std::string pending_name_;
};

}  // namespace

std::optional<YamlExcess> yaml_excess(const std::string& text, std::size_t budget) {
  std::istringstream in(text);
  Counter counter(budget);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(counter);
  } catch (const Stop&) {
  } catch (const YAML::Exception&) {
    // A syntax error: the loader that follows reports it with its place.
  }
  return counter.excess;
}

}  // namespace cellmap
