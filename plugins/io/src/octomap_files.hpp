#pragma once
#include <filesystem>
#include <memory>
#include <string>

namespace octomap {
class OcTree;
}

namespace cellmap::io {

// `format`: auto (by extension), bt (OcTree::readBinary) or ot (AbstractOcTree::read). The header's node
// count is checked against the tree read, so a truncated file is an Error rather than a smaller map.
std::shared_ptr<octomap::OcTree> read_octomap(const std::filesystem::path& path, const std::string& format = "auto");
void write_octomap(const octomap::OcTree& tree, const std::filesystem::path& path, const std::string& format,
                   const std::filesystem::path& format_hint = {});

}  // namespace cellmap::io
