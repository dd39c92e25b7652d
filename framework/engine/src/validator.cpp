#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "suggest.hpp"
#include "cellmap/real_text.hpp"
#include "plan.hpp"
#include "yaml_util.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

namespace {

std::string node_label(const GraphNode& n) { return fmt::format("node '{}' ({})", n.id, n.type); }

template <class T>
bool scalar_as(const YAML::Node& n, T& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}


class ParamConverter {
 public:
  ParamConverter(Diagnostics& d, const GraphNode& n) : diag_(d), node_(n) {}

  std::optional<ParamValue> convert(const ParamSpec& s, const RawParam& raw, const PlanOptions& opt) {
    switch (s.type) {
      case ParamType::Bool: return as_bool(s, raw);
      case ParamType::Int: return as_int(s, raw);
      case ParamType::Real: return as_real(s, raw);
      case ParamType::String:
        if (!raw.value.IsScalar()) return fail(s, raw, "a string");
        return ParamValue(raw.value.Scalar());
      case ParamType::Choice: return as_choice(s, raw);
      case ParamType::InputPath: return as_input_path(s, raw);
      case ParamType::OutputPath: return as_output_path(s, raw, opt);
      case ParamType::Vector: return as_vector(s, raw);
      case ParamType::StringList: return as_string_list(s, raw);
      case ParamType::RealMap: return as_real_map(s, raw);
      case ParamType::StringMap: return as_string_map(s, raw);
    }
    return std::nullopt;
  }

 private:
  // The message names the whole value, also when one element of a list or map is what is wrong.
  std::nullopt_t fail(const ParamSpec& s, const RawParam& raw, const std::string& want) {
    diag_.error(raw.where, fmt::format("parameter '{}' of {} must be {}, got {}", s.name, node_label(node_),
                                       want, describe(raw.value)));
    return std::nullopt;
  }

  // nan, inf and 1e400 reach here as text (a --set value): refused with the parameter's line like any bad value.
  bool real(const ParamSpec& s, const RawParam& raw, const YAML::Node& e, double& d, const char* want,
            const char* want_finite) {
    const RealText r = e.IsScalar() ? parse_real_text(e.Scalar(), d) : RealText::NotANumber;
    if (r == RealText::Number) return true;
    fail(s, raw, r == RealText::NotFinite ? want_finite : want);
    return false;
  }

  std::optional<ParamValue> as_bool(const ParamSpec& s, const RawParam& raw) {
    bool b;
    if (!scalar_as(raw.value, b)) return fail(s, raw, "true or false");
    return ParamValue(b);
  }

  std::optional<ParamValue> as_int(const ParamSpec& s, const RawParam& raw) {
    std::int64_t i;
    if (!scalar_as(raw.value, i)) return fail(s, raw, "an integer");
    if (!in_range(s, static_cast<double>(i), raw)) return std::nullopt;
    return ParamValue(i);
  }

  std::optional<ParamValue> as_real(const ParamSpec& s, const RawParam& raw) {
    double d;
    if (!real(s, raw, raw.value, d, "a number", "a finite number")) return std::nullopt;
    if (!in_range(s, d, raw)) return std::nullopt;
    return ParamValue(d);
  }

  std::optional<ParamValue> as_choice(const ParamSpec& s, const RawParam& raw) {
    if (!raw.value.IsScalar()) return fail(s, raw, "one of " + join(s.choices));
    const auto& c = raw.value.Scalar();
    if (std::find(s.choices.begin(), s.choices.end(), c) == s.choices.end()) {
      diag_.error(raw.where, fmt::format("parameter '{}' of {} must be one of {}, got '{}'{}", s.name,
                                         node_label(node_), join(s.choices), c, did_you_mean(c, s.choices)));
      return std::nullopt;
    }
    return ParamValue(c);
  }

  std::optional<ParamValue> as_input_path(const ParamSpec& s, const RawParam& raw) {
    const YAML::Node& v = raw.value;
    if (!v.IsScalar() || v.Scalar().empty()) return fail(s, raw, "a path");
    fs::path p = v.Scalar();
    if (p.is_relative()) p = raw.base_dir / p;
    p = p.lexically_normal();
    std::error_code ec;
    if (!fs::exists(p, ec)) {
      diag_.error(raw.where, fmt::format("input file '{}' does not exist (parameter '{}' of {})", p.string(),
                                         s.name, node_label(node_)));
      return std::nullopt;
    }
    return ParamValue(p.string());
  }

  std::optional<ParamValue> as_output_path(const ParamSpec& s, const RawParam& raw, const PlanOptions& opt) {
    const YAML::Node& v = raw.value;
    if (!v.IsScalar() || v.Scalar().empty()) return fail(s, raw, "a path");
    fs::path p = v.Scalar();
    if (p.is_relative()) p = opt.out_dir / p;
    return ParamValue(p.lexically_normal().string());
  }

  std::optional<ParamValue> as_vector(const ParamSpec& s, const RawParam& raw) {
    if (!raw.value.IsSequence()) return fail(s, raw, "a list of numbers");
    std::vector<double> out;
    for (const auto& e : raw.value) {
      double d;
      if (!real(s, raw, e, d, "a list of numbers", "a list of finite numbers")) return std::nullopt;
      out.push_back(d);
      if (!in_range(s, out.back(), raw)) return std::nullopt;
    }
    if (s.length >= 0 && static_cast<int>(out.size()) != s.length) {
      diag_.error(raw.where, fmt::format("parameter '{}' of {} must have {} numbers, got {}", s.name,
                                         node_label(node_), s.length, out.size()));
      return std::nullopt;
    }
    return ParamValue(out);
  }

  std::optional<ParamValue> as_string_list(const ParamSpec& s, const RawParam& raw) {
    const YAML::Node& v = raw.value;
    std::vector<std::string> out;
    if (v.IsScalar()) out.push_back(v.Scalar());
    else if (v.IsSequence()) {
      for (const auto& e : v) {
        if (!e.IsScalar()) return fail(s, raw, "a list of strings");
        out.push_back(e.Scalar());
      }
    } else return fail(s, raw, "a list of strings");
    return ParamValue(out);
  }

  std::optional<ParamValue> as_real_map(const ParamSpec& s, const RawParam& raw) {
    if (!raw.value.IsMap()) return fail(s, raw, "a map of name: number");
    std::map<std::string, double> out;
    for (const auto& kv : raw.value) {
      double d;
      if (!real(s, raw, kv.second, d, "a map of name: number", "a map of name: finite number")) return std::nullopt;
      out[kv.first.Scalar()] = d;
    }
    return ParamValue(out);
  }

  std::optional<ParamValue> as_string_map(const ParamSpec& s, const RawParam& raw) {
    if (!raw.value.IsMap()) return fail(s, raw, "a map of name: string");
    std::map<std::string, std::string> out;
    for (const auto& kv : raw.value) {
      if (!kv.second.IsScalar()) return fail(s, raw, "a map of name: string");
      std::string val = kv.second.Scalar();
      // Values of a string map are folders more often than not (ROS packages): resolve like input paths.
      if (!val.empty() && fs::path(val).is_relative() && val.find("://") == std::string::npos)
        val = (raw.base_dir / val).lexically_normal().string();
      out[kv.first.Scalar()] = val;
    }
    return ParamValue(out);
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : "|") + x;
    return s;
  }

  bool in_range(const ParamSpec& s, double d, const RawParam& raw) {
    auto unit = s.unit.empty() ? std::string() : " " + s.unit;
    if (s.min && d < *s.min) {
      diag_.error(raw.where, fmt::format("parameter '{}' of {} = {} is below its minimum {}{}", s.name,
                                         node_label(node_), d, *s.min, unit));
      return false;
    }
    if (s.max && d > *s.max) {
      diag_.error(raw.where, fmt::format("parameter '{}' of {} = {} is above its maximum {}{}", s.name,
                                         node_label(node_), d, *s.max, unit));
      return false;
    }
    return true;
  }

  Diagnostics& diag_;
  const GraphNode& node_;
};

// The parameter part of validation for one node: unknown names, conversion and ranges, required values, output
// defaults. Shared by make_plan and convert_params, so a test's node gets what a graph's does.
std::map<std::string, ParamValue> convert_node_params(const GraphNode& n, const std::vector<ParamSpec>& specs,
                                                      const PlanOptions& opt, Diagnostics& diag,
                                                      std::vector<FileParam>* inputs, std::vector<FileParam>* outputs) {
  std::map<std::string, ParamValue> values;
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  ParamConverter conv(diag, n);
  for (const auto& [name, raw] : n.params) {
    // A structured binding cannot be captured before C++20 (clang refuses it): compare through a reference.
    const std::string& key = name;
    auto it = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (it == specs.end()) {
      diag.error(n.param_key_where.at(name), fmt::format("unknown parameter '{}' for {}{}", name, n.type,
                                                         did_you_mean(name, names)));
      continue;
    }
    if (auto v = conv.convert(*it, raw, opt)) {
      values[name] = *v;
      if (it->type == ParamType::InputPath) inputs->push_back({name, std::get<std::string>(*v)});
      if (it->type == ParamType::OutputPath) outputs->push_back({name, std::get<std::string>(*v)});
    }
  }
  for (const auto& s : specs) {
    if (s.required && !n.params.count(s.name))
      diag.error(n.where, fmt::format("required parameter '{}' of {} is not set", s.name, node_label(n)));
    if (s.type == ParamType::OutputPath && !n.params.count(s.name) && s.default_value) {
      auto p = (opt.out_dir / std::get<std::string>(*s.default_value)).lexically_normal();
      values[s.name] = ParamValue(p.string());
      outputs->push_back({s.name, p});
    }
  }
  return values;
}

}  // namespace

std::map<std::string, ParamValue> convert_params(const NodeSpec& spec, const std::string& yaml,
                                                 const fs::path& base_dir, const fs::path& out_dir) {
  const std::string file = "<params of " + spec.type + ">";
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}:{}:{}: {}", file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  auto at = [&](const YAML::Node& x) { return Location{file, x.Mark().line + 1, x.Mark().column + 1}; };
  GraphNode n;
  n.id = "test";
  n.type = spec.type;
  n.where = Location{file, 1, 1};
  if (root && !root.IsNull()) {
    if (!root.IsMap()) throw Error(file + ": parameters must be a map of name: value");
    for (const auto& kv : root) {
      const std::string name = kv.first.Scalar();
      n.params[name] = RawParam{kv.second, at(kv.second), base_dir};
      n.param_key_where[name] = at(kv.first);
    }
  }
  Diagnostics diag;
  std::vector<FileParam> inputs, outputs;
  PlanOptions opt;
  opt.out_dir = out_dir;
  auto values = convert_node_params(n, spec.params, opt, diag, &inputs, &outputs);
  if (!diag.empty()) throw Error(diag.lines().front());
  return values;
}

namespace {

// make_plan's steps over one graph: index the nodes, convert their parameters, check and connect their wires,
// order them, and create them.
class Planner {
 public:
  Planner(Graph graph, const EngineRegistry& registry, const PlanOptions& opt, Diagnostics& diag)
      : plan_(std::make_unique<Plan>()), registry_(registry), opt_(opt), diag_(diag) {
    plan_->graph = std::move(graph);
  }

  std::unique_ptr<Plan> plan() {
    const std::size_t n = nodes().size();
    plan_->nodes.resize(n);
    values_.resize(n);
    deps_.resize(n);
    index_nodes();
    convert_params();
    for (std::size_t i = 0; i < n; ++i)
      if (plan_->nodes[i].reg) wire_node(i);
    order();
    if (!diag_.empty() || !opt_.create_nodes) return std::move(plan_);
    // Creating the nodes is part of validation: constructors read and check their parameters.
    for (std::size_t i = 0; i < n; ++i) create_node(i);
    return std::move(plan_);
  }

 private:
  std::vector<GraphNode>& nodes() { return plan_->graph.nodes; }

  // Each id once, each type found in the registry (a type not found names the plugins that failed to load).
  void index_nodes() {
    const auto types = registry_.node_types();
    std::string load_notes;
    for (const auto& f : registry_.failures())
      load_notes += fmt::format("; plugin {} was not loaded: {}", f.library, f.reason);
    for (std::size_t i = 0; i < nodes().size(); ++i) {
      const auto& n = nodes()[i];
      auto& pn = plan_->nodes[i];
      pn.graph = &n;
      if (auto [it, fresh] = index_.emplace(n.id, i); !fresh) {
        diag_.error(n.where,
                    fmt::format("duplicate node id '{}' (first defined at {})", n.id, nodes()[it->second].where.str()));
        continue;
      }
      ids_.push_back(n.id);
      pn.reg = registry_.find(n.type);
      if (!pn.reg)
        diag_.error(n.type_where, fmt::format("unknown node type '{}'{}{}", n.type, did_you_mean(n.type, types),
                                              load_notes));
    }
  }

  void convert_params() {
    for (std::size_t i = 0; i < nodes().size(); ++i) {
      auto& pn = plan_->nodes[i];
      if (!pn.reg) continue;
      pn.specs = pn.reg->spec.params;
      values_[i] = convert_node_params(nodes()[i], pn.specs, opt_, diag_, &pn.input_files, &pn.output_files);
    }
  }

  void wire_node(std::size_t i) {
    auto& pn = plan_->nodes[i];
    const auto& n = nodes()[i];
    const auto& spec = pn.reg->spec;
    std::vector<std::string> in_names;
    for (const auto& p : spec.inputs) in_names.push_back(p.name);
    for (const auto& b : n.inputs) {
      auto port =
          std::find_if(spec.inputs.begin(), spec.inputs.end(), [&](const PortSpec& p) { return p.name == b.port; });
      if (port == spec.inputs.end()) {
        diag_.error(b.where,
                    fmt::format("unknown input port '{}' on {}{}", b.port, n.type, did_you_mean(b.port, in_names)));
        continue;
      }
      if (!port->multiple && b.wires.size() > 1)
        diag_.error(b.where,
                    fmt::format("input '{}' of {} takes one wire, got {}", b.port, node_label(n), b.wires.size()));
      std::vector<Source> sources;
      for (const auto& w : b.wires) {
        if (w.node.empty()) continue;  // into a sub-graph that failed to load: already reported
        if (const auto src = source_of(w, b, *port, n)) {
          sources.push_back({*src, w.port});
          deps_[i].push_back(*src);
        }
      }
      pn.inputs.emplace_back(b.port, std::move(sources));
    }
    check_required_inputs(n, spec);
  }

  // The node a wire comes from, or nothing (and why, unless its node is already reported) when it cannot feed
  // `port`.
  std::optional<std::size_t> source_of(const Wire& w, const InputBinding& b, const PortSpec& port, const GraphNode& n) {
    auto src = index_.find(w.node);
    if (src == index_.end()) {
      diag_.error(w.where, fmt::format("input '{}' of {} is wired to '{}', but there is no node '{}'{}", b.port,
                                       node_label(n), w.node + "." + w.port, w.node, did_you_mean(w.node, ids_)));
      return std::nullopt;
    }
    const auto& sp = plan_->nodes[src->second];
    if (!sp.reg) return std::nullopt;
    const auto& outs = sp.reg->spec.outputs;
    auto op = std::find_if(outs.begin(), outs.end(), [&](const PortSpec& p) { return p.name == w.port; });
    if (op == outs.end()) {
      std::vector<std::string> out_names;
      for (const auto& p : outs) out_names.push_back(p.name);
      diag_.error(w.where, fmt::format("unknown output port '{}' on node '{}' ({}){}", w.port, w.node,
                                       sp.graph->type, did_you_mean(w.port, out_names)));
      return std::nullopt;
    }
    if (op->type != port.type) {
      diag_.error(w.where, fmt::format("input '{}' of {} takes {}, but '{}.{}' gives {}", b.port, node_label(n),
                                       port.type, w.node, w.port, op->type));
      return std::nullopt;
    }
    return src->second;
  }

  // A required input left unwired by an include is reported at the include, which is where it is to be wired.
  void check_required_inputs(const GraphNode& n, const NodeSpec& spec) {
    for (const auto& p : spec.inputs) {
      if (!p.required) continue;
      auto b = std::find_if(n.inputs.begin(), n.inputs.end(), [&](const InputBinding& x) { return x.port == p.name; });
      if (b != n.inputs.end() && b->wires.empty() && b->unwired_by)
        diag_.error(b->unwired_by->include,
                    fmt::format("sub-graph '{}' ({}) needs its input '{}' wired: its {} takes it as required input "
                                "'{}' ({})", b->unwired_by->id, b->unwired_by->file, b->unwired_by->input,
                                node_label(n), p.name, p.type));
      else if (b == n.inputs.end() || b->wires.empty())
        diag_.error(n.where,
                    fmt::format("required input '{}' ({}) of {} is not connected", p.name, p.type, node_label(n)));
    }
  }

  // Topological order; a cycle is reported with its path.
  void order() {
    state_.assign(nodes().size(), 0);
    for (std::size_t i = 0; i < nodes().size() && !cycle_; ++i)
      if (state_[i] == 0) visit(i);
  }

  void visit(std::size_t v) {
    if (cycle_) return;
    state_[v] = 1;
    path_.push_back(v);
    for (auto d : deps_[v]) {
      if (state_[d] == 1) {
        std::string msg;
        auto start = std::find(path_.begin(), path_.end(), d);
        for (auto it = start; it != path_.end(); ++it) msg += nodes()[*it].id + " -> ";
        msg += nodes()[d].id;
        diag_.error(nodes()[d].where, "cycle in the graph: " + msg);
        cycle_ = true;
        return;
      }
      if (state_[d] == 0) visit(d);
      if (cycle_) return;
    }
    path_.pop_back();
    state_[v] = 2;
    plan_->order.push_back(v);
  }

  void create_node(std::size_t i) {
    auto& pn = plan_->nodes[i];
    const auto& n = nodes()[i];
    std::set<std::string> passed_on;
    for (const auto& [name, raw] : n.params)
      if (!raw.chosen) passed_on.insert(name);
    pn.params = Params(&pn.specs, values_[i], std::move(passed_on));
    try {
      pn.instance = pn.reg->factory(pn.params);
    } catch (const ParamError& e) {
      auto it = n.params.find(e.param());
      diag_.error(it != n.params.end() ? it->second.where : n.where, fmt::format("{}: {}", node_label(n), e.what()));
      return;
    } catch (const std::exception& e) {
      diag_.error(n.where, fmt::format("{}: {}", node_label(n), e.what()));
      return;
    }
    // A value only passed on from a graph's default (align_frames 10 with a cell's align none) was chosen by no one
    // for this node, so leaving it unread is no mistake; every value someone wrote or --set must be read.
    for (const auto& name : pn.params.unread())
      if (n.params.count(name) && pn.params.chosen(name))  // not an output path the validator filled in
        diag_.error(n.param_key_where.at(name),
                    fmt::format("parameter '{}' of {} was set but is never read with these settings", name,
                                node_label(n)));
  }

  std::unique_ptr<Plan> plan_;
  const EngineRegistry& registry_;
  const PlanOptions& opt_;
  Diagnostics& diag_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::string> ids_;
  std::vector<std::map<std::string, ParamValue>> values_;
  std::vector<std::vector<std::size_t>> deps_;
  std::vector<int> state_;  // of the depth-first order: 0 not seen, 1 on the path, 2 done
  std::vector<std::size_t> path_;
  bool cycle_ = false;
};

}  // namespace

std::unique_ptr<Plan> make_plan(Graph graph, const EngineRegistry& registry, const PlanOptions& opt,
                                Diagnostics& diag) {
  return Planner(std::move(graph), registry, opt, diag).plan();
}

}  // namespace cellmap::engine
