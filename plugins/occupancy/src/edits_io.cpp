#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "edits.hpp"
#include "cellmap/kit/base_frame.hpp"
#include "cellmap/yaml_reader.hpp"

namespace cellmap::occupancy {

VoxelEditSet read_edits(const std::string& path, const std::optional<std::string>& robot_base) {
  YamlReader r{path};
  const YAML::Node root = r.load();
  r.only_keys(root, {"frame", "edits"}, "edit file");
  VoxelEditSet set;
  set.frame = kit::file_frame(r, root, robot_base, "edit file");
  const YAML::Node list = r.required(root, "edits", "edit file");
  if (!list.IsSequence()) r.fail(list, "edits must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string what = "edit " + std::to_string(i + 1);
    if (!e.IsMap()) r.fail(e, what + ": must be a mapping with 'op'");
    const std::string op = r.str(r.required(e, "op", what), what + ": op");
    VoxelEdit ed;
    ed.source = path + ":" + std::to_string(e.Mark().line + 1);
    if (op == "add" || op == "remove") {
      r.only_keys(e, {"op", "at"}, what);
      ed.op = op == "add" ? VoxelEdit::Op::Add : VoxelEdit::Op::Remove;
      ed.a = r.vec3(r.required(e, "at", what), what + ": at");
    } else if (op == "move") {
      r.only_keys(e, {"op", "from", "to"}, what);
      ed.op = VoxelEdit::Op::Move;
      ed.a = r.vec3(r.required(e, "from", what), what + ": from");
      ed.b = r.vec3(r.required(e, "to", what), what + ": to");
    } else if (op == "fill_box" || op == "clear_box") {
      r.only_keys(e, {"op", "min", "max"}, what);
      ed.op = op == "fill_box" ? VoxelEdit::Op::FillBox : VoxelEdit::Op::ClearBox;
      ed.a = r.vec3(r.required(e, "min", what), what + ": min");
      const YAML::Node mx = r.required(e, "max", what);
      ed.b = r.vec3(mx, what + ": max");
      for (int k = 0; k < 3; ++k)
        if (ed.b[k] < ed.a[k]) r.fail(mx, what + ": max must not be below min on any axis");
    } else {
      r.fail(e["op"], what + ": unknown op '" + op + "' (expected add, remove, move, fill_box or clear_box)");
    }
    set.edits.push_back(std::move(ed));
  }
  return set;
}

std::string edits_to_text(const VoxelEditSet& set, bool json) {
  std::ostringstream o;
  const char* sep = json ? ", " : ", ";
  auto item = [&](const VoxelEdit& e) {
    std::string op(to_string(e.op));
    std::string q = json ? "\"" : "";
    std::string body = "{" + q + "op" + q + ": " + q + op + q;
    switch (e.op) {
      case VoxelEdit::Op::Add:
      case VoxelEdit::Op::Remove: body += sep + q + "at" + q + ": " + yaml_vector(e.a); break;
      case VoxelEdit::Op::Move:
        body += sep + q + "from" + q + ": " + yaml_vector(e.a) + sep + q + "to" + q + ": " + yaml_vector(e.b);
        break;
      case VoxelEdit::Op::FillBox:
      case VoxelEdit::Op::ClearBox:
        body += sep + q + "min" + q + ": " + yaml_vector(e.a) + sep + q + "max" + q + ": " + yaml_vector(e.b);
        break;
    }
    return body + "}";
  };
  if (json) {
    o << "{\n  \"frame\": " << yaml_quoted(set.frame) << ",\n  \"edits\": [";
    for (std::size_t i = 0; i < set.edits.size(); ++i) o << (i ? ",\n    " : "\n    ") << item(set.edits[i]);
    o << (set.edits.empty() ? "]\n}\n" : "\n  ]\n}\n");
  } else {
    o << "frame: " << yaml_quoted(set.frame) << "\nedits:" << (set.edits.empty() ? " []\n" : "\n");
    for (const auto& e : set.edits) o << "  - " << item(e) << "\n";
  }
  return o.str();
}

void write_edits(const VoxelEditSet& set, const std::string& path) {
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  std::ofstream f(path);
  if (!f) throw Error(path + ": cannot open for writing");
  f << edits_to_text(set, json);
  if (!f.flush()) throw Error(path + ": write failed");
}

}  // namespace cellmap::occupancy
