#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace cellmap::serve {

// A person's cell file rewritten to hold `doc` with only what changed touched, so their comments and layout stay
// (yaml-cpp keeps no comments; its node marks say where each entry starts). A top-level value that changed is
// replaced where it stands; in the block list `list`, the old items are matched to the new ones (longest common
// subsequence of equal values): a kept item keeps its text, a changed one is rewritten in flow style at its
// place (a comment after it on its line stays), a removed one loses its lines, a new one gets a line after the
// item before it. Top-level keys gone from `doc` lose their lines; new ones are appended. `flow` writes a value.
// nullopt when `old_text` is not a block mapping yaml-cpp parses, or the result would not read back as `doc`:
// the caller then writes the file whole.
std::optional<std::string> patch_yaml(const std::string& old_text, const nlohmann::ordered_json& doc,
                                      const std::string& list, std::string (*flow)(const nlohmann::ordered_json&));

}  // namespace cellmap::serve
