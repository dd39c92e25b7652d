#include <fmt/format.h>

#include <cmath>
#include <map>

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
    const YAML::Node& v = raw.value;
    auto fail = [&](const std::string& want) {
      diag_.error(raw.where, fmt::format("parameter '{}' of {} must be {}, got {}", s.name, node_label(node_),
                                         want, describe(v)));
      return std::nullopt;
    };
    // nan, inf and 1e400 reach here as text (a --set value): refused with the parameter's line like any bad value.
    auto real = [&](const YAML::Node& e, double& d, const char* want, const char* want_finite) {
      const RealText r = e.IsScalar() ? parse_real_text(e.Scalar(), d) : RealText::NotANumber;
      if (r == RealText::Number) return true;
      fail(r == RealText::NotFinite ? want_finite : want);
      return false;
    };
    switch (s.type) {
      case ParamType::Bool: {
        bool b;
        if (!scalar_as(v, b)) return fail("true or false");
        return ParamValue(b);
      }
      case ParamType::Int: {
        std::int64_t i;
        if (!scalar_as(v, i)) return fail("an integer");
        if (!in_range(s, static_cast<double>(i), raw)) return std::nullopt;
        return ParamValue(i);
      }
      case ParamType::Real: {
        double d;
        if (!real(v, d, "a number", "a finite number")) return std::nullopt;
        if (!in_range(s, d, raw)) return std::nullopt;
        return ParamValue(d);
      }
      case ParamType::String:
        if (!v.IsScalar()) return fail("a string");
        return ParamValue(v.Scalar());
      case ParamType::Choice: {
        if (!v.IsScalar()) return fail("one of " + join(s.choices));
        const auto& c = v.Scalar();
        if (std::find(s.choices.begin(), s.choices.end(), c) == s.choices.end()) {
          diag_.error(raw.where, fmt::format("parameter '{}' of {} must be one of {}, got '{}'{}", s.name,
                                             node_label(node_), join(s.choices), c, did_you_mean(c, s.choices)));
          return std::nullopt;
        }
        return ParamValue(c);
      }
      case ParamType::InputPath: {
        if (!v.IsScalar() || v.Scalar().empty()) return fail("a path");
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
      case ParamType::OutputPath: {
        if (!v.IsScalar() || v.Scalar().empty()) return fail("a path");
        fs::path p = v.Scalar();
        if (p.is_relative()) p = opt.out_dir / p;
        return ParamValue(p.lexically_normal().string());
      }
      case ParamType::Vector: {
        if (!v.IsSequence()) return fail("a list of numbers");
        std::vector<double> out;
        for (const auto& e : v) {
          double d;
          if (!real(e, d, "a list of numbers", "a list of finite numbers")) return std::nullopt;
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
      case ParamType::StringList: {
        std::vector<std::string> out;
        if (v.IsScalar()) out.push_back(v.Scalar());
        else if (v.IsSequence()) {
          for (const auto& e : v) {
            if (!e.IsScalar()) return fail("a list of strings");
            out.push_back(e.Scalar());
          }
        } else return fail("a list of strings");
        return ParamValue(out);
      }
      case ParamType::RealMap: {
        if (!v.IsMap()) return fail("a map of name: number");
        std::map<std::string, double> out;
        for (const auto& kv : v) {
          double d;
          if (!real(kv.second, d, "a map of name: number", "a map of name: finite number")) return std::nullopt;
          out[kv.first.Scalar()] = d;
        }
        return ParamValue(out);
      }
      case ParamType::StringMap: {
        if (!v.IsMap()) return fail("a map of name: string");
        std::map<std::string, std::string> out;
        for (const auto& kv : v) {
          if (!kv.second.IsScalar()) return fail("a map of name: string");
          std::string val = kv.second.Scalar();
          // Values of a string map are folders more often than not (ROS packages): resolve like input paths.
          if (!val.empty() && fs::path(val).is_relative() && val.find("://") == std::string::npos)
            val = (raw.base_dir / val).lexically_normal().string();
          out[kv.first.Scalar()] = val;
        }
        return ParamValue(out);
      }
    }
    return std::nullopt;
  }

 private:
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

std::unique_ptr<Plan> make_plan(Graph graph, const EngineRegistry& registry, const PlanOptions& opt,
                                Diagnostics& diag) {
  auto plan = std::make_unique<Plan>();
  plan->graph = std::move(graph);
  auto& nodes = plan->graph.nodes;
  std::map<std::string, std::size_t> index;
  std::vector<std::string> ids;
  const auto types = registry.node_types();

  std::string load_notes;
  for (const auto& f : registry.failures()) load_notes += fmt::format("; plugin {} was not loaded: {}", f.library, f.reason);

  plan->nodes.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& n = nodes[i];
    auto& pn = plan->nodes[i];
    pn.graph = &n;
    if (auto [it, fresh] = index.emplace(n.id, i); !fresh) {
      diag.error(n.where, fmt::format("duplicate node id '{}' (first defined at {})", n.id, nodes[it->second].where.str()));
      continue;
    }
    ids.push_back(n.id);
    pn.reg = registry.find(n.type);
    if (!pn.reg) {
      diag.error(n.type_where, fmt::format("unknown node type '{}'{}{}", n.type, did_you_mean(n.type, types),
                                           load_notes));
      continue;
    }
  }

  // Parameters.
  std::vector<std::map<std::string, ParamValue>> values(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    auto& pn = plan->nodes[i];
    if (!pn.reg) continue;
    const auto& n = nodes[i];
    pn.specs = pn.reg->spec.params;
    values[i] = convert_node_params(n, pn.specs, opt, diag, &pn.input_files, &pn.output_files);
  }

  // Wires.
  std::vector<std::vector<std::size_t>> deps(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    auto& pn = plan->nodes[i];
    if (!pn.reg) continue;
    const auto& n = nodes[i];
    const auto& spec = pn.reg->spec;
    std::vector<std::string> in_names;
    for (const auto& p : spec.inputs) in_names.push_back(p.name);
    for (const auto& b : n.inputs) {
      auto port = std::find_if(spec.inputs.begin(), spec.inputs.end(), [&](const PortSpec& p) { return p.name == b.port; });
      if (port == spec.inputs.end()) {
        diag.error(b.where, fmt::format("unknown input port '{}' on {}{}", b.port, n.type, did_you_mean(b.port, in_names)));
        continue;
      }
      if (!port->multiple && b.wires.size() > 1)
        diag.error(b.where, fmt::format("input '{}' of {} takes one wire, got {}", b.port, node_label(n), b.wires.size()));
      std::vector<Source> sources;
      for (const auto& w : b.wires) {
        if (w.node.empty()) continue;  // into a sub-graph that failed to load: already reported
        auto src = index.find(w.node);
        if (src == index.end()) {
          diag.error(w.where, fmt::format("input '{}' of {} is wired to '{}', but there is no node '{}'{}", b.port,
                                          node_label(n), w.node + "." + w.port, w.node, did_you_mean(w.node, ids)));
          continue;
        }
        const auto& sp = plan->nodes[src->second];
        if (!sp.reg) continue;
        const auto& outs = sp.reg->spec.outputs;
        auto op = std::find_if(outs.begin(), outs.end(), [&](const PortSpec& p) { return p.name == w.port; });
        if (op == outs.end()) {
          std::vector<std::string> out_names;
          for (const auto& p : outs) out_names.push_back(p.name);
          diag.error(w.where, fmt::format("unknown output port '{}' on node '{}' ({}){}", w.port, w.node,
                                          sp.graph->type, did_you_mean(w.port, out_names)));
          continue;
        }
        if (op->type != port->type) {
          diag.error(w.where, fmt::format("input '{}' of {} takes {}, but '{}.{}' gives {}", b.port, node_label(n),
                                          port->type, w.node, w.port, op->type));
          continue;
        }
        sources.push_back({src->second, w.port});
        deps[i].push_back(src->second);
      }
      pn.inputs.emplace_back(b.port, std::move(sources));
    }
    for (const auto& p : spec.inputs) {
      if (!p.required) continue;
      auto b = std::find_if(n.inputs.begin(), n.inputs.end(), [&](const InputBinding& x) { return x.port == p.name; });
      if (b != n.inputs.end() && b->wires.empty() && b->unwired_by)
        diag.error(b->unwired_by->include,
                   fmt::format("sub-graph '{}' ({}) needs its input '{}' wired: its {} takes it as required input "
                               "'{}' ({})", b->unwired_by->id, b->unwired_by->file, b->unwired_by->input,
                               node_label(n), p.name, p.type));
      else if (b == n.inputs.end() || b->wires.empty())
        diag.error(n.where, fmt::format("required input '{}' ({}) of {} is not connected", p.name, p.type, node_label(n)));
    }
  }

  // Topological order; a cycle is reported with its path.
  std::vector<int> state(nodes.size(), 0);
  std::vector<std::size_t> path;
  bool cycle = false;
  std::function<void(std::size_t)> visit = [&](std::size_t v) {
    if (cycle) return;
    state[v] = 1;
    path.push_back(v);
    for (auto d : deps[v]) {
      if (state[d] == 1) {
        std::string msg;
        auto start = std::find(path.begin(), path.end(), d);
        for (auto it = start; it != path.end(); ++it) msg += nodes[*it].id + " -> ";
        msg += nodes[d].id;
        diag.error(nodes[d].where, "cycle in the graph: " + msg);
        cycle = true;
        return;
      }
      if (state[d] == 0) visit(d);
      if (cycle) return;
    }
    path.pop_back();
    state[v] = 2;
    plan->order.push_back(v);
  };
  for (std::size_t i = 0; i < nodes.size() && !cycle; ++i)
    if (state[i] == 0) visit(i);

  if (!diag.empty() || !opt.create_nodes) return plan;

  // Creating the nodes is part of validation: constructors read and check their parameters.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    auto& pn = plan->nodes[i];
    const auto& n = nodes[i];
    pn.params = Params(&pn.specs, values[i]);
    try {
      pn.instance = pn.reg->factory(pn.params);
    } catch (const ParamError& e) {
      auto it = n.params.find(e.param());
      diag.error(it != n.params.end() ? it->second.where : n.where, fmt::format("{}: {}", node_label(n), e.what()));
      continue;
    } catch (const std::exception& e) {
      diag.error(n.where, fmt::format("{}: {}", node_label(n), e.what()));
      continue;
    }
    for (const auto& name : pn.params.unread())
      if (n.params.count(name))
        diag.error(n.param_key_where.at(name),
                 fmt::format("parameter '{}' of {} was set but is never read with these settings", name, node_label(n)));
  }
  return plan;
}

}  // namespace cellmap::engine
