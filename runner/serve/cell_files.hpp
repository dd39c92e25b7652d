#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace cellmap::serve {

// The three files of a cell that the editor writes, each as the graph names it (empty: the graph reads none).
struct CellFiles {
  std::filesystem::path edits;  // occupancy.read_edits `path`
  std::filesystem::path zones;  // zones.read `path`
  std::filesystem::path seed;   // robot.seed `file`
};

// A file's YAML as JSON, for the page (numbers stay numbers; comments are not kept).
nlohmann::ordered_json yaml_file_to_json(const std::filesystem::path& file);

// The text a save writes: YAML that occupancy.read_edits, zones.read and robot.seed read back to the same values.
// Throws std::invalid_argument naming the field when the page sent something of the wrong shape (the plugin's
// reader checks the rest when the graph runs again).
std::string edits_yaml(const nlohmann::ordered_json& edits);
std::string zones_yaml(const nlohmann::ordered_json& zones);
std::string seed_yaml(const nlohmann::ordered_json& seed);

// Whole-file contents, or nullopt when the file does not exist.
std::optional<std::string> read_text(const std::filesystem::path& file);

}  // namespace cellmap::serve
