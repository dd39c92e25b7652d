#pragma once
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>

namespace cellmap::serve {

// The three files of a cell that the editor writes, found by their roles (empty: the graph reads none).
struct CellFiles {
  std::filesystem::path edits;  // Role::EditsFile
  std::filesystem::path zones;  // Role::ZonesFile
  std::filesystem::path seed;   // Role::SeedFile
};

// A file's YAML as JSON, for the page (numbers stay numbers; a quoted scalar stays a string).
nlohmann::ordered_json yaml_file_to_json(const std::filesystem::path& file);
nlohmann::ordered_json yaml_to_json(const YAML::Node& node);

// The text a save writes: YAML that the readers of the edits, zones and seed files read back to the same values
// (the formats docs/editor.md gives).
// `old` is the file as it is: its comments and layout stay, and only the entries that changed are rewritten
// (patch_yaml); without one, or one that is not a block mapping, the file is written whole, one item per line.
// Throws std::invalid_argument naming the field when the page sent something of the wrong shape (the plugin's
// reader checks the rest when the graph runs again).
std::string edits_yaml(const nlohmann::ordered_json& edits, const std::optional<std::string>& old);
std::string zones_yaml(const nlohmann::ordered_json& zones, const std::optional<std::string>& old);
std::string seed_yaml(const nlohmann::ordered_json& seed, const std::optional<std::string>& old);

// Whole-file contents, or nullopt when the file does not exist.
std::optional<std::string> read_text(const std::filesystem::path& file);

}  // namespace cellmap::serve
