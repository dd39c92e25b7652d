#pragma once
// A bound on what a YAML text expands to. yaml-cpp shares an aliased node, so a "billion laughs" (each anchor a
// list of aliases to the one before) loads in little memory, but every walk over the loaded tree visits each
// alias's whole subtree again: a few hundred bytes kept the validator busy for as long as it was let run. The text
// is run once through yaml-cpp's event parser, which reports every anchor and alias with its place, counting the
// nodes the document expands to; beyond the budget the text is refused at the alias that crossed it. An alias
// inside the node it names is refused too: yaml-cpp would build a node that contains itself.
#include <cstddef>
#include <optional>
#include <string>

namespace cellmap {

// Far above any graph, zone or edit file written by hand or by the editor (the 10,000-node test graph expands to
// 160,000 YAML nodes, the shipped pipelines to 150-215), far below what takes a walk over it more than a second.
constexpr std::size_t kYamlNodeBudget = 1000000;

struct YamlExcess {
  int line = 0;    // 1-based, of the alias that crossed the budget (or that lies inside the node it names)
  int column = 0;
  std::string message;  // "alias '*name' expands the document beyond N YAML nodes ..."
};

// The first alias at which `text` expands beyond `budget` nodes or that lies inside the node it names, or nothing. A syntax error is left to the
// loader that follows (yaml-cpp's ParserException is caught here and reported by YAML::Load with its mark).
std::optional<YamlExcess> yaml_excess(const std::string& text, std::size_t budget = kYamlNodeBudget);

}  // namespace cellmap
