#include "octomap_files.hpp"

#include <fmt/format.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "file_buffer.hpp"
#include "formats.hpp"
#include "numbers.hpp"

namespace cellmap::io {
namespace {

struct TreeHeader {
  std::string id;
  std::uint64_t size = 0;
  double res = 0;
  std::size_t data_offset = 0;  // the first byte after the 'data' line
};

// Both formats start with text lines up to "data"; reading them here gives line-numbered errors that
// liboctomap (which prints to stderr and returns null) cannot.
TreeHeader parse_header(const FileBuffer& f, bool binary) {
  const std::string& file = f.name();
  const char* magic = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  LineCursor lines(f.data(), f.data() + f.size());
  std::string_view line;
  if (!lines.next(line) || trim(line).substr(0, std::strlen(magic)) != magic)
    fail_line(file, 1, fmt::format("not an OctoMap {} file (expected '{}')", binary ? ".bt" : ".ot", magic));
  TreeHeader h;
  bool have_size = false, have_res = false;
  while (lines.next(line)) {
    const int n = lines.line_no();
    Tokens t(trim(line));
    std::string_view key, val;
    if (!t.next(key) || key[0] == '#') continue;
    if (key == "data") {
      if (h.id.empty() && !binary) fail_line(file, n, "no 'id' line before 'data'");
      if (!have_size) fail_line(file, n, "no 'size' line before 'data'");
      if (!have_res) fail_line(file, n, "no 'res' line before 'data'");
      h.data_offset = static_cast<std::size_t>(lines.position() - f.data());
      return h;
    }
    if (!t.next(val)) fail_line(file, n, fmt::format("'{}' has no value", key));
    if (key == "id") h.id = std::string(val);
    else if (key == "size") {
      if (!parse_uint(val, h.size)) fail_line(file, n, fmt::format("size '{}' is not a count", val));
      have_size = true;
    } else if (key == "res") {
      if (!parse_double(val, h.res) || !(h.res > 0)) fail_line(file, n, fmt::format("res '{}' is not a positive length", val));
      have_res = true;
    } else {
      fail_line(file, n, fmt::format("unknown header entry '{}'", key.substr(0, 40)));
    }
  }
  fail(file, "truncated header: no 'data' line");
}

std::string pick(const std::filesystem::path& path, const std::string& format) {
  if (format != "auto") return format;
  const std::string e = extension_of(path);
  if (e == "bt" || e == "ot") return e;
  fail(path.string(), fmt::format("cannot tell the OctoMap format from the extension '.{}' (.bt or .ot); set `format`", e));
}

// The node stream of an .ot OcTree, as liboctomap's writeNodesRecurs lays it out: each node its 4-byte value,
// then a byte whose bits name its children, which follow in order. liboctomap's reader recurses on those bits
// with no depth bound and no check of the stream, so a cut or forged file can recurse until the stack ends
// (ASan found it on a file cut in half). Walked here first, with an explicit stack bounded by the 16 levels.
void check_ot_nodes(const FileBuffer& f, std::size_t offset, std::uint64_t declared) {
  const char* p = f.data() + offset;
  const char* end = f.data() + f.size();
  if (declared == 0) return;
  std::uint64_t nodes = 0;
  std::vector<int> pending{1};  // children still to read, per level from the root
  while (!pending.empty()) {
    if (pending.back() == 0) {
      pending.pop_back();
      continue;
    }
    --pending.back();
    if (end - p < 5)
      fail(f.name(), fmt::format("truncated: header says {} nodes, the data ends after {}", declared, nodes));
    p += 4;
    const auto children = static_cast<unsigned char>(*p++);
    if (++nodes > declared)
      fail(f.name(), fmt::format("header says {} nodes, the data holds more", declared));
    if (children == 0) continue;
    if (pending.size() > 16)
      fail(f.name(), fmt::format("node {} has children below an OcTree's 16 levels", nodes));
    pending.push_back(__builtin_popcount(children));
  }
}

}  // namespace

std::shared_ptr<octomap::OcTree> read_octomap(const std::filesystem::path& path, const std::string& format) {
  const std::string fmt_ = pick(path, format);
  if (fmt_ != "bt" && fmt_ != "ot") fail(path.string(), fmt::format("unknown OctoMap format '{}'", fmt_));
  const bool binary = fmt_ == "bt";
  TreeHeader h;
  {
    FileBuffer f(path);
    h = parse_header(f, binary);
    if (!binary && (h.id.empty() || h.id == "OcTree")) check_ot_nodes(f, h.data_offset, h.size);
  }
  if (!h.id.empty() && h.id != "OcTree")
    fail(path.string(), fmt::format("holds an octomap::{}, not an OcTree", h.id));
  std::shared_ptr<octomap::OcTree> tree;
  if (binary) {
    tree = std::make_shared<octomap::OcTree>(h.res);
    std::ifstream in(path, std::ios::binary);
    if (!tree->readBinary(in))
      fail(path.string(), fmt::format("truncated: header says {} nodes, liboctomap could not read them", h.size));
  } else {
    std::unique_ptr<octomap::AbstractOcTree> t(octomap::AbstractOcTree::read(path.string()));
    auto* oc = dynamic_cast<octomap::OcTree*>(t.get());
    if (!oc) fail(path.string(), fmt::format("truncated: header says {} nodes, liboctomap could not read them", h.size));
    t.release();
    tree.reset(oc);
  }
  if (tree->size() != h.size)
    fail(path.string(), fmt::format("truncated: header says {} nodes, data holds {}", h.size, tree->size()));
  return tree;
}

void write_octomap(const octomap::OcTree& tree, const std::filesystem::path& path, const std::string& format,
                   const std::filesystem::path& format_hint) {
  const std::string f = pick(format_hint.empty() ? path : format_hint, format);
  if (f != "bt" && f != "ot") fail(path.string(), fmt::format("unknown OctoMap format '{}'", f));
  // Stream overloads only, and the .bt header written here: Debian's liboctomap is built with its debug
  // output on, and its writeBinary/writeBinaryConst print " done." on stderr in the middle of the runner's table.
  // The header is the library's own, byte for byte, so its readers and octovis take the file unchanged.
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path.string(), "cannot open for writing");
  bool ok = true;
  if (f == "bt") {
    out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it "
           "is!)\n#\n";
    out << "id " << tree.getTreeType() << std::endl;
    out << "size " << tree.size() << std::endl;
    out << "res " << tree.getResolution() << std::endl;
    out << "data" << std::endl;
    tree.writeBinaryData(out);
  } else {
    ok = tree.write(out);
  }
  out.close();
  if (!ok || !out) fail(path.string(), "cannot write the tree");
}

}  // namespace cellmap::io
