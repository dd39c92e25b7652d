#pragma once
#include <string>
#include <vector>

#include "cellmap/error.hpp"

namespace cellmap::engine {

// Every problem found before data flows; printed one per line as "file:line:col: error: message".
class Diagnostics {
 public:
  void error(Location where, std::string message) {
    // The same wire can be resolved from more than one place: say each thing once.
    for (const auto& i : items_)
      if (i.message == message && i.where.str() == where.str()) return;
    items_.push_back({std::move(where), std::move(message)});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    for (const auto& [where, msg] : items_)
      out.push_back((where.known() ? where.str() + ": " : std::string()) + "error: " + msg);
    return out;
  }

 private:
  struct Item {
    Location where;
    std::string message;
  };
  std::vector<Item> items_;
};

}  // namespace cellmap::engine
