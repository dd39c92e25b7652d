#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "cellmap/error.hpp"
#include "cellmap/roles.hpp"

namespace cellmap {

enum class ParamType {
  Bool,
  Int,
  Real,
  String,
  Choice,      // a string from a fixed list
  InputPath,   // a file or folder that must exist; relative to the graph file's folder
  OutputPath,  // a file the node writes; relative to the run's --out folder; written atomically
  Vector,      // a list of reals, optionally of fixed length
  StringList,
  RealMap,     // name -> real (e.g. joint positions)
  StringMap,   // name -> string (e.g. ROS package folders)
};
std::string_view to_string(ParamType t);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                std::vector<std::string>, std::map<std::string, double>,
                                std::map<std::string, std::string>>;

// A declared parameter: libpointmatcher-style, every one has a type, a default (or is required), a range, a
// unit and a doc string, so `cellmap describe` and the JSON schema are generated, never written by hand.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<ParamValue> default_value;  // none and !required: optional, Params::has() tells
  bool required = false;
  std::optional<double> min, max;  // Int, Real, and each element of Vector
  int length = -1;                 // Vector: required element count, -1 for any
  std::vector<std::string> choices;
  std::string unit;
  std::string doc;
  std::optional<Role> role;  // input_path only: what the file is to the editor (cellmap/roles.hpp)

  // Builders, so a spec reads as one statement next to the node.
  static ParamSpec boolean(std::string name, bool def);
  static ParamSpec integer(std::string name, std::int64_t def);
  static ParamSpec real(std::string name, double def);
  static ParamSpec string(std::string name, std::string def);
  static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices);
  static ParamSpec input_path(std::string name);
  static ParamSpec output_path(std::string name, std::string def = {});
  static ParamSpec vector(std::string name, std::vector<double> def, int length = -1);
  static ParamSpec string_list(std::string name, std::vector<std::string> def = {});
  static ParamSpec real_map(std::string name);
  static ParamSpec string_map(std::string name);

  ParamSpec& range(double lo, double hi) { min = lo; max = hi; return *this; }
  ParamSpec& at_least(double lo) { min = lo; return *this; }
  ParamSpec& at_most(double hi) { max = hi; return *this; }
  ParamSpec& with_unit(std::string u) { unit = std::move(u); return *this; }
  ParamSpec& describe(std::string d) { doc = std::move(d); return *this; }
  ParamSpec& with_role(Role r) { role = r; return *this; }
  ParamSpec& make_required() { required = true; default_value.reset(); return *this; }
  ParamSpec& make_optional() { required = false; default_value.reset(); return *this; }
};

// The parameter values one node instance gets. Reading is tracked: a value the user set that the node never
// read is reported as an error, so a misplaced or dead setting cannot pass silently.
class Params {
 public:
  Params() = default;
  // `passed_on`: those of the set values that only pass a graph's default on ("${x}" of an x no one set), which no
  // one chose for this node.
  Params(const std::vector<ParamSpec>* specs, std::map<std::string, ParamValue> set_values,
         std::set<std::string> passed_on = {});

  // True when the graph set it (defaults do not count).
  bool has(const std::string& name) const;
  // True when the graph set it and someone chose the value: written for the node, or --set, not a graph's default
  // passed on. A value no one chose may be left unread, and may stand where its node does not read it. Asking does
  // not count as reading.
  bool chosen(const std::string& name) const { return values_.count(name) != 0 && passed_on_.count(name) == 0; }
  // The set value, else the default; throws ParamError for an undeclared name, a missing required value or a
  // type the value cannot convert to. Supported T: bool, int, std::int64_t, std::size_t, double, float,
  // std::string, std::filesystem::path, std::vector<double>, std::vector<std::string>,
  // std::map<std::string,double>, std::map<std::string,std::string>.
  template <class T>
  T get(const std::string& name) const;
  // Like get, but std::nullopt when neither set nor defaulted.
  template <class T>
  std::optional<T> get_optional(const std::string& name) const {
    if (!has(name) && !has_default(name)) { mark_read(name); return std::nullopt; }
    return get<T>(name);
  }

  // Names set by the graph that no get()/has() asked for.
  std::vector<std::string> unread() const;
  const std::map<std::string, ParamValue>& set_values() const { return values_; }

 private:
  const ParamSpec& spec(const std::string& name) const;
  bool has_default(const std::string& name) const;
  const ParamValue& value(const std::string& name) const;
  void mark_read(const std::string& name) const { read_.insert(name); }

  const std::vector<ParamSpec>* specs_ = nullptr;
  std::map<std::string, ParamValue> values_;
  std::set<std::string> passed_on_;
  mutable std::set<std::string> read_;
};

// The types Params::get reads, listed once: the header declares their instantiations extern and params.cpp
// defines them, so a type added here is both or neither.
using RealMap_ = std::map<std::string, double>;
using StringMap_ = std::map<std::string, std::string>;
#define CELLMAP_PARAM_TYPES(X)                                                                                     \
  X(bool) X(int) X(std::int64_t) X(std::size_t) X(double) X(float) X(std::string) X(std::filesystem::path)          \
  X(std::vector<double>) X(std::vector<std::string>) X(RealMap_) X(StringMap_)

// Explicit instantiations live in the SDK library.
#define CELLMAP_PARAMS_GET_(T) extern template T Params::get<T>(const std::string&) const;
CELLMAP_PARAM_TYPES(CELLMAP_PARAMS_GET_)
#undef CELLMAP_PARAMS_GET_

}  // namespace cellmap
