#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <optional>
#include <regex>
#include <system_error>
#include <set>
#include <sstream>

#include "suggest.hpp"
#include "graph.hpp"
#include "cellmap/yaml_budget.hpp"
#include "yaml_util.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

namespace {

struct ParamDef {
  YAML::Node value;
  Location where;
  fs::path base_dir;
  // False for a graph's own default and for whatever passes one on unchanged ("${x}" of an unchosen x): no one
  // chose that value for the node it reaches, so the node not reading it is no mistake (validator.cpp).
  bool chosen = true;
};
using Scope = std::map<std::string, ParamDef>;

struct SubGraph {
  std::vector<GraphNode> nodes;
  std::map<std::string, Wire> outputs;         // declared outputs, qualified
  std::map<std::string, std::string> inputs;   // declared inputs: name -> doc
};

const std::regex kWhole(R"(^\$\{([A-Za-z_][A-Za-z0-9_]*)\}$)");
const std::regex kAny(R"(\$\{([^}]*)\})");
const std::regex kId(R"(^[A-Za-z_][A-Za-z0-9_\-]*$)");
// Far deeper than any pipeline nests (the shipped graphs nest 4 files deep), shallow enough that a runaway chain is
// refused before it costs time or memory.
constexpr std::size_t kMaxIncludeDepth = 64;

std::vector<std::string> keys_of(const Scope& s) {
  std::vector<std::string> k;
  for (const auto& [n, _] : s) k.push_back(n);
  return k;
}

class Loader {
 public:
  Loader(Diagnostics& d, Graph& g) : diag_(d), graph_(g) {}

  // Loads `file` with the caller's parameter overrides; node ids get `prefix`.
  bool load(const fs::path& file, const Scope& overrides, const std::string& prefix, SubGraph& out,
            Scope* effective = nullptr) {
    const std::string fname = file.lexically_normal().string();
    const fs::path canon = canonical_of(file);
    if (includes_itself(canon, fname)) return false;
    YAML::Node root;
    if (!parse(file, fname, root)) return false;
    graph_.files.push_back(file);
    if (!root.IsMap()) {
      diag_.error(location(fname, root), "a graph file must be a map with 'nodes' (got " + describe(root) + ")");
      return false;
    }
    stack_.push_back(file);
    canonical_.push_back(canon);
    file_ = fname;
    const bool ok = load_map(root, overrides, File{fname, file.parent_path(), prefix, {}, out, {}, {}, {}}, effective);
    stack_.pop_back();
    canonical_.pop_back();
    return ok;
  }

  std::vector<fs::path> stack_;      // the files being loaded, outermost first, as they were named
  std::vector<fs::path> canonical_;  // the same, canonical, for the cycle check

 private:
  // An include whose wires are bound once every node of the including file is known.
  struct Pending {
    std::size_t first, count;  // range in out.nodes
    std::vector<InputBinding> bindings;
    std::string id;
    Location where;  // the include's id
    std::string file;  // the sub-graph, as the include names it
  };

  // What the steps of one file's load share.
  struct File {
    const std::string& fname;
    fs::path dir;
    const std::string& prefix;
    Scope scope;
    SubGraph& out;
    std::map<std::string, SubGraph> includes;
    std::vector<Pending> pending_includes;
    std::vector<std::size_t> own;  // indices of this file's own nodes
  };

  // Each file's canonical path once: canonicalising the whole chain again at every level made 2000 nested
  // includes take 54 s (a few path lookups per level and ancestor).
  static fs::path canonical_of(const fs::path& file) {
    std::error_code canon_ec;
    fs::path canon = fs::weakly_canonical(file, canon_ec);
    if (canon_ec) canon = file.lexically_normal();
    return canon;
  }

  bool includes_itself(const fs::path& canon, const std::string& fname) {
    for (std::size_t k = 0; k < stack_.size(); ++k)
      if (canonical_[k] == canon) {
        diag_.error(Location{fname, 0, 0}, "graph includes itself (include cycle through " + stack_[k].string() + ")");
        return true;
      }
    return false;
  }

  bool parse(const fs::path& file, const std::string& fname, YAML::Node& root) {
    try {
      std::ifstream in(file, std::ios::binary);
      if (!in) {
        diag_.error(Location{fname, 0, 0}, "cannot read graph file: " + std::string(std::strerror(errno)));
        return false;
      }
      std::ostringstream text;
      text << in.rdbuf();
      if (const auto x = yaml_excess(text.str())) {
        diag_.error(Location{fname, x->line, x->column}, x->message);
        return false;
      }
      root = YAML::Load(text.str());
    } catch (const YAML::ParserException& e) {
      diag_.error(location(fname, e.mark), "YAML syntax error: " + e.msg);
      return false;
    } catch (const std::ios_base::failure& e) {
      diag_.error(Location{fname, 0, 0}, std::string("cannot read graph file: ") + e.what());
      return false;
    }
    return true;
  }

  bool load_map(YAML::Node& root, const Scope& overrides, File f, Scope* effective) {
    check_top_level(root, f.fname);
    f.scope = declare_params(root, overrides, f);
    if (effective) *effective = f.scope;
    read_inputs(root, f);
    auto nodes = root["nodes"];
    if (!nodes) {
      diag_.error(location(f.fname, root), "graph has no 'nodes' list");
      return false;
    }
    if (!nodes.IsSequence()) {
      diag_.error(location(f.fname, nodes), "'nodes' must be a list (each item: id, type, params, inputs)");
      return false;
    }
    // Pass 1: collect nodes and load includes, so a wire may name an include that is listed later.
    for (const auto& item : nodes) read_node(item, f);
    // Pass 2: a wire naming an include goes to the include's output; graph.X stays for the caller.
    resolve_wires(f);
    read_outputs(root, f);
    return true;
  }

  void check_top_level(YAML::Node& root, const std::string& fname) {
    static const std::vector<std::string> kTop = {"cellmap", "description", "params", "inputs", "outputs", "nodes"};
    for (const auto& kv : root) {
      const auto key = kv.first.Scalar();
      if (std::find(kTop.begin(), kTop.end(), key) == kTop.end())
        diag_.error(location(fname, kv.first), "unknown top-level key '" + key + "'" + did_you_mean(key, kTop));
    }
    if (auto v = root["cellmap"]; v && (v.IsScalar() && v.Scalar() != "1"))
      diag_.error(location(fname, v), "graph format version " + v.Scalar() + " is not supported (this runner reads 1)");
  }

  // An override replaces the declaration before later declarations are substituted, so a parameter built
  // from it (cloud: "${base}/x.pcd") follows a --set of base.
  Scope declare_params(YAML::Node& root, const Scope& overrides, const File& f) {
    Scope scope;
    if (auto params = root["params"]) {
      if (!params.IsMap()) diag_.error(location(f.fname, params), "'params' must be a map of name: value");
      else
        for (const auto& kv : params) {
          const std::string name = kv.first.Scalar();
          if (auto o = overrides.find(name); o != overrides.end()) scope[name] = o->second;
          else {
            auto [v, base] = substitute(kv.second, scope, f.dir);
            scope[name] = ParamDef{v, location(f.fname, kv.second), base, passes_on_chosen(kv.second, scope)};
          }
        }
    }
    for (const auto& [name, def] : overrides)
      if (!scope.count(name))
        diag_.error(def.where, fmt::format("the graph {} has no parameter '{}'{}", f.fname, name,
                                           did_you_mean(name, keys_of(scope))));
    return scope;
  }

  void read_inputs(YAML::Node& root, File& f) {
    if (auto ins = root["inputs"]) {
      if (!ins.IsMap()) diag_.error(location(f.fname, ins), "'inputs' must be a map of name: doc");
      else
        for (const auto& kv : ins) f.out.inputs[kv.first.Scalar()] = kv.second.IsScalar() ? kv.second.Scalar() : "";
    }
  }

  void read_node(const YAML::Node& item, File& f) {
    const auto id = node_id(item, f.fname);
    if (!id) return;
    const std::string qid = f.prefix + id->Scalar();
    if (auto inc = item["include"]) read_include(item, inc, *id, qid, f);
    else read_typed(item, *id, qid, f);
  }

  // The item's id, or nothing (and the reason reported) when it has none that can name a node.
  std::optional<YAML::Node> node_id(const YAML::Node& item, const std::string& fname) {
    if (!item.IsMap()) {
      diag_.error(location(fname, item), "a node must be a map with id and type (got " + describe(item) + ")");
      return std::nullopt;
    }
    static const std::vector<std::string> kNodeKeys = {"id", "type", "include", "params", "inputs", "doc"};
    for (const auto& kv : item)
      if (std::find(kNodeKeys.begin(), kNodeKeys.end(), kv.first.Scalar()) == kNodeKeys.end())
        diag_.error(location(fname, kv.first),
                    "unknown node key '" + kv.first.Scalar() + "'" + did_you_mean(kv.first.Scalar(), kNodeKeys));
    auto id = item["id"];
    if (!id || !id.IsScalar()) {
      diag_.error(location(fname, item), "node has no 'id'");
      return std::nullopt;
    }
    if (!std::regex_match(id.Scalar(), kId)) {
      diag_.error(location(fname, id), "node id '" + id.Scalar() +
                                           "' must start with a letter or _ and hold only letters, digits, _ and -");
      return std::nullopt;
    }
    if (id.Scalar() == "graph") {
      diag_.error(location(fname, id), "node id 'graph' is reserved (it names a sub-graph's inputs)");
      return std::nullopt;
    }
    return id;
  }

  void read_include(const YAML::Node& item, const YAML::Node& inc, const YAML::Node& id, const std::string& qid,
                    File& f) {
    if (item["type"]) diag_.error(location(f.fname, item["type"]), "a node has either 'type' or 'include', not both");
    const auto sub = include_path(inc, f);
    if (!sub) return;
    const Scope sub_over = include_params(item, f);
    if (stack_.size() >= kMaxIncludeDepth) {
      diag_.error(location(f.fname, inc),
                  fmt::format("includes nest deeper than {} levels (the include depth limit): a runaway or "
                              "generated chain of includes", kMaxIncludeDepth));
      return;
    }
    SubGraph sg;
    if (!load_child(*sub, sub_over, qid, sg)) {
      // Its own errors are reported; wires to it would only repeat them.
      failed_includes_.insert(id.Scalar());
      return;
    }
    Pending p{f.out.nodes.size(), sg.nodes.size(), {}, id.Scalar(), location(f.fname, id),
              sub->lexically_normal().string()};
    if (auto ins = item["inputs"]) p.bindings = parse_inputs(ins, f.prefix);
    for (const auto& b : p.bindings)
      if (!sg.inputs.count(b.port)) {
        std::vector<std::string> names;
        for (const auto& [n, _] : sg.inputs) names.push_back(n);
        diag_.error(b.where, fmt::format("sub-graph '{}' ({}) has no input '{}'{}", id.Scalar(),
                                         sub->lexically_normal().string(), b.port, did_you_mean(b.port, names)));
      }
    for (auto& n : sg.nodes) f.out.nodes.push_back(std::move(n));
    if (f.includes.count(id.Scalar()) || seen_ids_.count(qid))
      diag_.error(location(f.fname, id), "duplicate node id '" + id.Scalar() + "'");
    seen_ids_.insert(qid);
    f.includes[id.Scalar()] = SubGraph{{}, sg.outputs, sg.inputs};
    f.pending_includes.push_back(std::move(p));
  }

  // The included file, or nothing (and why) when it is not a file that can be read.
  std::optional<fs::path> include_path(const YAML::Node& inc, const File& f) {
    const auto [incv, incdir] = substitute(inc, f.scope, f.dir);
    fs::path sub = incv.IsScalar() ? fs::path(incv.Scalar()) : fs::path();
    if (sub.is_relative()) sub = incdir / sub;
    // The error_code overload: a name the file system refuses (too long, say) must be this error, not an
    // uncaught filesystem_error (fuzz_graph found one).
    std::error_code ec;
    const fs::file_status st = fs::status(sub, ec);
    if (!fs::exists(st)) {
      const bool missing = !ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
      diag_.error(location(f.fname, inc), "included graph '" + sub.lexically_normal().string() + "' " +
                                              (missing ? std::string("does not exist") : "cannot be opened: " + ec.message()));
      return std::nullopt;
    }
    // A folder opens as a stream and fails only when read, past the YAML parser's own errors (fuzz_graph).
    if (!fs::is_regular_file(st)) {
      diag_.error(location(f.fname, inc), "included graph '" + sub.lexically_normal().string() + "' is not a file");
      return std::nullopt;
    }
    return sub;
  }

  Scope include_params(const YAML::Node& item, const File& f) {
    Scope sub_over;
    if (auto ps = item["params"]) {
      if (!ps.IsMap()) diag_.error(location(f.fname, ps), "'params' must be a map");
      else
        for (const auto& kv : ps) {
          auto [v, base] = substitute(kv.second, f.scope, f.dir);
          sub_over[kv.first.Scalar()] = ParamDef{v, location(f.fname, kv.first), base, chosen(kv.second, f.scope)};
        }
    }
    return sub_over;
  }

  // A loader of its own (its ids and failed includes are the sub-graph's), sharing the chain for the cycle check.
  bool load_child(const fs::path& sub, const Scope& sub_over, const std::string& qid, SubGraph& sg) {
    const std::string saved = file_;
    Loader child(diag_, graph_);
    child.stack_ = stack_;
    child.canonical_ = canonical_;
    const bool loaded = child.load(sub, sub_over, qid + "/", sg);
    file_ = saved;
    return loaded;
  }

  void read_typed(const YAML::Node& item, const YAML::Node& id, const std::string& qid, File& f) {
    GraphNode n;
    n.id = qid;
    n.where = location(f.fname, id);
    auto type = item["type"];
    if (!type || !type.IsScalar()) {
      diag_.error(location(f.fname, item), "node '" + id.Scalar() + "' has no 'type'");
      return;
    }
    n.type = type.Scalar();
    n.type_where = location(f.fname, type);
    if (auto ps = item["params"]) {
      if (!ps.IsMap()) diag_.error(location(f.fname, ps), "'params' must be a map of name: value");
      else
        for (const auto& kv : ps) {
          auto [v, base] = substitute(kv.second, f.scope, f.dir);
          n.params[kv.first.Scalar()] = RawParam{v, location(f.fname, kv.second), base, chosen(kv.second, f.scope)};
          n.param_key_where[kv.first.Scalar()] = location(f.fname, kv.first);
        }
    }
    if (auto ins = item["inputs"]) n.inputs = parse_inputs(ins, f.prefix);
    // A duplicate id is kept: the validator reports it with both places.
    seen_ids_.insert(qid);
    f.own.push_back(f.out.nodes.size());
    f.out.nodes.push_back(std::move(n));
  }

  void resolve_wires(File& f) {
    for (auto i : f.own)
      for (auto& b : f.out.nodes[i].inputs)
        for (auto& w : b.wires) resolve(w, f);
    // Include bindings are in this scope: resolve them, then hand them to the sub-graph's graph.X wires.
    for (auto& p : f.pending_includes) {
      for (auto& b : p.bindings)
        for (auto& w : b.wires) resolve(w, f);
      bind_include(p, f);
    }
    // Wires into bindings after an include's outputs may themselves go through another include.
    for (auto& p : f.pending_includes)
      for (std::size_t k = p.first; k < p.first + p.count; ++k)
        for (auto& b : f.out.nodes[k].inputs)
          for (auto& w : b.wires) resolve(w, f);
  }

  void resolve(Wire& w, File& f) {
    const std::string local = w.node.substr(f.prefix.size());
    if (w.node.rfind(f.prefix, 0) == 0 && failed_includes_.count(local)) {
      w.node = "";  // unresolvable; the include's own errors say why
      return;
    }
    if (w.node.rfind(f.prefix, 0) == 0 && f.includes.count(local)) {
      const auto& sg = f.includes[local];
      auto it = sg.outputs.find(w.port);
      if (it == sg.outputs.end()) {
        std::vector<std::string> names;
        for (const auto& [k, _] : sg.outputs) names.push_back(k);
        diag_.error(w.where, fmt::format("sub-graph '{}' has no output '{}'{}", local, w.port,
                                         did_you_mean(w.port, names)));
        return;
      }
      const Location at = w.where;
      w = it->second;
      w.where = at;
    }
  }

  // The sub-graph's graph.X wires (in its nodes and its outputs) become the include's bindings of X.
  void bind_include(Pending& p, File& f) {
    const std::string marker = f.prefix + p.id + "/graph";
    for (std::size_t k = p.first; k < p.first + p.count; ++k)
      for (auto& b : f.out.nodes[k].inputs) {
        std::vector<Wire> replaced;
        for (auto& w : b.wires) {
          if (w.node != marker) { replaced.push_back(w); continue; }
          auto it = std::find_if(p.bindings.begin(), p.bindings.end(),
                                 [&](const InputBinding& ib) { return ib.port == w.port; });
          if (it == p.bindings.end()) {
            // Left unwired: the validator reports a required input as not connected, at the include.
            if (b.wires.size() == 1) b.unwired_by = InputBinding::Unwired{p.where, p.id, p.file, w.port};
            continue;
          }
          for (auto wi : it->wires) replaced.push_back(wi);
        }
        b.wires = std::move(replaced);
      }
    for (auto& [name, w] : f.includes[p.id].outputs)
      if (w.node == marker) {
        auto it = std::find_if(p.bindings.begin(), p.bindings.end(),
                               [&, n = w.port](const InputBinding& ib) { return ib.port == n; });
        if (it != p.bindings.end() && !it->wires.empty()) w = it->wires.front();
      }
  }

  void read_outputs(YAML::Node& root, File& f) {
    if (auto outs = root["outputs"]) {
      if (!outs.IsMap()) diag_.error(location(f.fname, outs), "'outputs' must be a map of name: node.port");
      else
        for (const auto& kv : outs) {
          auto w = parse_wire(kv.second, f.prefix);
          if (!w) continue;
          resolve(*w, f);
          f.out.outputs[kv.first.Scalar()] = *w;
        }
    }
  }
  // A value written here is chosen; "${x}" alone is as chosen as x is.
  static bool chosen(const YAML::Node& n, const Scope& scope) {
    std::smatch m;
    if (!n.IsScalar() || !std::regex_match(n.Scalar(), m, kWhole)) return true;
    const auto it = scope.find(m[1]);
    return it == scope.end() || it->second.chosen;
  }
  // A graph's default is chosen only when it is "${x}" of a chosen x.
  static bool passes_on_chosen(const YAML::Node& n, const Scope& scope) {
    std::smatch m;
    return n.IsScalar() && std::regex_match(n.Scalar(), m, kWhole) && chosen(n, scope);
  }

  std::pair<YAML::Node, fs::path> substitute(const YAML::Node& n, const Scope& scope, const fs::path& dir) {
    if (n.IsScalar()) {
      const std::string& s = n.Scalar();
      std::smatch m;
      if (std::regex_match(s, m, kWhole)) {
        auto it = scope.find(m[1]);
        if (it == scope.end()) {
          diag_.error(location(file_, n), fmt::format("undefined parameter '${{{}}}'{}", std::string(m[1]),
                                                      did_you_mean(m[1], keys_of(scope))));
          return {n, dir};
        }
        return {it->second.value, it->second.base_dir};
      }
      if (s.find("${") == std::string::npos) return {n, dir};
      // A relative path is anchored where its first component was written: "${data}/x.pcd" resolves against the
      // folder of whoever set data (the current directory for a --set), not the folder of the text pasting it.
      fs::path anchor = dir;
      std::string outs;
      auto begin = s.cbegin();
      for (std::sregex_iterator it(s.begin(), s.end(), kAny), end; it != end; ++it) {
        outs.append(begin, s.cbegin() + it->position());
        const std::string name = (*it)[1];
        auto def = scope.find(name);
        if (def == scope.end()) {
          diag_.error(location(file_, n), fmt::format("undefined parameter '${{{}}}'{}", name,
                                                      did_you_mean(name, keys_of(scope))));
        } else if (!def->second.value.IsScalar()) {
          diag_.error(location(file_, n), fmt::format("'${{{}}}' is {} and cannot be part of a string", name,
                                                      describe(def->second.value)));
        } else {
          if (it->position() == 0) anchor = def->second.base_dir;
          outs += def->second.value.Scalar();
        }
        begin = s.cbegin() + it->position() + it->length();
      }
      outs.append(begin, s.cend());
      return {YAML::Node(outs), anchor};
    }
    if (n.IsSequence()) {
      YAML::Node seq(YAML::NodeType::Sequence);
      bool changed = false;
      for (const auto& e : n) {
        auto [v, _] = substitute(e, scope, dir);
        changed |= !(v == e);
        // A node of the parsed file carries the whole document's memory: adding it to a new node merges (copies)
        // that memory, once per substituted parameter, which made validation quadratic in the graph's size.
        seq.push_back(YAML::Clone(v));
      }
      return {changed ? seq : n, dir};
    }
    if (n.IsMap()) {
      YAML::Node map(YAML::NodeType::Map);
      bool changed = false;
      for (const auto& kv : n) {
        auto [v, _] = substitute(kv.second, scope, dir);
        changed |= !(v == kv.second);
        map[kv.first.Scalar()] = YAML::Clone(v);
      }
      return {changed ? map : n, dir};
    }
    return {n, dir};
  }

  std::optional<Wire> parse_wire(const YAML::Node& n, const std::string& prefix) {
    if (!n.IsScalar()) {
      diag_.error(location(file_, n), "a wire must be 'node.port' (got " + describe(n) + ")");
      return std::nullopt;
    }
    const std::string& s = n.Scalar();
    const auto dot = s.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) {
      diag_.error(location(file_, n), "a wire must be 'node.port' (got '" + s + "')");
      return std::nullopt;
    }
    return Wire{prefix + s.substr(0, dot), s.substr(dot + 1), location(file_, n)};
  }

  std::vector<InputBinding> parse_inputs(const YAML::Node& ins, const std::string& prefix) {
    std::vector<InputBinding> out;
    if (!ins.IsMap()) {
      diag_.error(location(file_, ins), "'inputs' must be a map of port: node.port (or a list of them)");
      return out;
    }
    for (const auto& kv : ins) {
      InputBinding b{kv.first.Scalar(), location(file_, kv.first), {}};
      if (kv.second.IsSequence()) {
        for (const auto& e : kv.second)
          if (auto w = parse_wire(e, prefix)) b.wires.push_back(*w);
      } else if (auto w = parse_wire(kv.second, prefix)) {
        b.wires.push_back(*w);
      }
      out.push_back(std::move(b));
    }
    return out;
  }

  Diagnostics& diag_;
  Graph& graph_;
  std::string file_;
  std::set<std::string> seen_ids_;
  std::set<std::string> failed_includes_;
};

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

}  // namespace

Graph load_graph(const fs::path& file, const std::vector<Override>& sets, Diagnostics& diag) {
  Graph g;
  g.file = file;
  Scope over;
  for (const auto& s : sets) {
    YAML::Node v;
    if (const auto x = yaml_excess(s.text)) {
      diag.error({}, fmt::format("--set {}: {}", s.name, x->message));
      continue;
    }
    try {
      v = YAML::Load(s.text);
    } catch (const YAML::Exception& e) {
      diag.error({}, fmt::format("--set {}={}: not a YAML value: {}", s.name, s.text, e.msg));
      continue;
    }
    over[s.name] = ParamDef{v, Location{"--set " + s.name, 0, 0}, fs::current_path()};
  }
  Loader loader(diag, g);
  SubGraph sg;
  Scope effective;
  loader.load(file, over, "", sg, &effective);
  for (auto& n : sg.nodes)
    for (auto& b : n.inputs)
      for (auto& w : b.wires)
        if (w.node == "graph")
          diag.error(w.where, "'graph." + w.port + "' names a sub-graph input, but this graph is not included by another");
  for (const auto& [k, d] : effective) g.params[k] = d.value.IsScalar() ? d.value.Scalar() : emit(d.value);
  g.nodes = std::move(sg.nodes);
  return g;
}

std::string GraphNode::canonical() const {
  std::ostringstream os;
  os << id << " " << type << "\n";
  for (const auto& [k, p] : params) os << "  " << k << ": " << emit(p.value) << "\n";
  for (const auto& b : inputs) {
    os << "  <" << b.port << ":";
    for (const auto& w : b.wires) os << " " << w.node << "." << w.port;
    os << "\n";
  }
  return os.str();
}

std::string Graph::canonical() const {
  std::string s;
  for (const auto& n : nodes) s += n.canonical();
  return s;
}

std::string Graph::hash() const {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : canonical()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

}  // namespace cellmap::engine
