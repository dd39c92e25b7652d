#include "cellmap/bind.hpp"

#include <fmt/format.h>

#include <set>

namespace cellmap {

namespace detail {
void throw_does_not_fit(const std::string& name, std::int64_t value) {
  throw ParamError(name, fmt::format("parameter '{}' = {} does not fit the node's integer", name, value));
}
void throw_wrong_length(const std::string& name, std::size_t want, std::size_t got) {
  throw ParamError(name, fmt::format("parameter '{}' needs {} values, got {}", name, want, got));
}
}  // namespace detail

std::vector<ParamSpec> ParamBinder::specs() const {
  std::vector<ParamSpec> out;
  std::set<std::string> seen;
  for (const auto& b : bindings_) {
    if (!seen.insert(b.spec_.name).second)
      throw Error(fmt::format("parameter '{}' is declared twice", b.spec_.name));
    out.push_back(b.spec_);
  }
  return out;
}

void ParamBinder::apply() const {
  if (!params_) return;
  const Params& p = *params_;
  // Set-ness first, read from the set values so that asking does not count as reading.
  for (const auto& b : bindings_)
    if (b.set_flag_) *b.set_flag_ = p.set_values().count(b.spec_.name) != 0;
  const auto fill = [&p](const ParamBinding& b) {
    try {
      b.assign_(p, b.spec_.name);
    } catch (const ParamError&) {
      throw;
    } catch (const Error& e) {
      throw ParamError(b.spec_.name, e.what());
    }
  };
  std::vector<const ParamBinding*> applied;
  for (const auto& b : bindings_)
    if (b.when_.empty()) {
      fill(b);
      applied.push_back(&b);
    }
  for (const auto& b : bindings_) {
    if (b.when_.empty()) continue;
    const ParamBinding::Condition* failed = nullptr;
    for (const auto& c : b.when_)
      if (!c.applies()) {
        failed = &c;
        break;
      }
    if (!failed) {
      fill(b);
      applied.push_back(&b);
    } else if (!failed->reason.empty() && p.chosen(b.spec_.name)) {
      throw ParamError(b.spec_.name, fmt::format("parameter '{}' {}", b.spec_.name, failed->reason));
    }
  }
  for (const ParamBinding* b : applied)
    for (const auto& c : b->checks_)
      if (!c.ok()) throw ParamError(b->spec_.name, c.message());
}

}  // namespace cellmap
