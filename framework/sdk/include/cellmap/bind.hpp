#pragma once
// Parameters declared once. A node lists each parameter in one statement that gives its spec entry (type,
// default, range, unit, doc, choices) and names the member it fills; `cellmap describe`, the schema and the
// member filling are all derived from that list, so a constructor holds no second list of names:
//
//   class VoxelGridNode final : public cellmap::Node {
//    public:
//     static cellmap::NodeSpec spec();           // ports and docs
//     void params(cellmap::ParamBinder& b) {     // every parameter, once
//       b.real("leaf", leaf_, 0.01).range(1e-6, 100).with_unit("m").describe("edge of a cubic voxel");
//       b.choice("representative", nearest_, "centroid", {{"centroid", false}, {"nearest", true}});
//     }
//     void run(cellmap::Context& ctx) override;
//   };
//
// The target of a declaration is a member (converted to its type: any integer, float, std::optional<X>, a path,
// a string, a fixed-size Eigen vector) or a setter called with the value, for a value the node keeps in another
// form. A setter's cellmap::Error becomes a ParamError that points at the parameter's line. The validator's
// conversion and range checks run before any of this; Params::get stays for reading a value outside a node.
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cellmap/node.hpp"
#include "cellmap/params.hpp"

namespace cellmap {

class ParamBinder;

// One declared parameter: the ParamSpec builder chain, plus when the node reads it and what it checks beyond
// the spec's range.
class ParamBinding {
 public:
  explicit ParamBinding(ParamSpec spec) : spec_(std::move(spec)) {}

  ParamBinding& range(double lo, double hi) { spec_.range(lo, hi); return *this; }
  ParamBinding& at_least(double lo) { spec_.at_least(lo); return *this; }
  ParamBinding& at_most(double hi) { spec_.at_most(hi); return *this; }
  ParamBinding& with_unit(std::string u) { spec_.with_unit(std::move(u)); return *this; }
  ParamBinding& describe(std::string d) { spec_.describe(std::move(d)); return *this; }
  // What the file (an input_path) is to the editor: cellmap/roles.hpp.
  ParamBinding& role(Role r) { spec_.with_role(r); return *this; }
  ParamBinding& make_required() { spec_.make_required(); return *this; }
  // No default: the target keeps its initial value (an std::optional stays empty) unless the graph sets it.
  ParamBinding& make_optional() { spec_.make_optional(); return *this; }

  // Read only while `applies()` holds, evaluated after every unconditional parameter is filled (and the
  // conditional ones declared before this). A value set while it does not hold is the validator's "set but
  // never read" error, or, with a reason, "parameter 'NAME' REASON" at the parameter's line.
  ParamBinding& when(std::function<bool()> applies, std::string reason = {}) {
    when_.push_back({std::move(applies), std::move(reason)});
    return *this;
  }
  // After every parameter is filled: ParamError(NAME, message) unless `ok()`. For what a range cannot say,
  // such as an order between two parameters. `message` is a string or a callable returning one.
  template <class Msg>
  ParamBinding& check(std::function<bool()> ok, Msg message) {
    if constexpr (std::is_convertible_v<Msg, std::string>)
      checks_.push_back({std::move(ok), [m = std::string(message)] { return m; }});
    else
      checks_.push_back({std::move(ok), std::function<std::string()>(std::move(message))});
    return *this;
  }
  // `flag` tells whether the graph set the parameter (a default does not count), known before any target is
  // filled, so a condition may depend on it.
  ParamBinding& mark_set(bool& flag) { set_flag_ = &flag; return *this; }

  const ParamSpec& spec() const { return spec_; }

 private:
  friend class ParamBinder;
  struct Condition {
    std::function<bool()> applies;
    std::string reason;
  };
  struct Check {
    std::function<bool()> ok;
    std::function<std::string()> message;
  };
  ParamSpec spec_;
  std::function<void(const Params&, const std::string&)> assign_;
  std::vector<Condition> when_;
  std::vector<Check> checks_;
  bool* set_flag_ = nullptr;
};

namespace detail {
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T, class = void>
struct is_eigen_vector : std::false_type {};
template <class T>
struct is_eigen_vector<T, std::enable_if_t<std::is_base_of_v<Eigen::MatrixBase<T>, T>>>
    : std::bool_constant<T::ColsAtCompileTime == 1 && T::RowsAtCompileTime != Eigen::Dynamic> {};
template <class T>
struct identity {
  using type = T;
};
[[noreturn]] void throw_does_not_fit(const std::string& name, std::int64_t value);
[[noreturn]] void throw_wrong_length(const std::string& name, std::size_t want, std::size_t got);

// A declared value into the member's type; integers are range-checked, as Params::get does.
template <class M, class V>
void assign_value(M& m, V&& v, const std::string& name) {
  if constexpr (is_optional<M>::value) {
    typename M::value_type x{};
    assign_value(x, std::forward<V>(v), name);
    m = std::move(x);
  } else if constexpr (std::is_integral_v<M> && !std::is_same_v<M, bool> && std::is_same_v<std::decay_t<V>, std::int64_t>) {
    const std::int64_t i = v;
    const bool fits = i >= 0 ? static_cast<std::uint64_t>(i) <= static_cast<std::uint64_t>(std::numeric_limits<M>::max())
                             : std::is_signed_v<M> && i >= static_cast<std::int64_t>(std::numeric_limits<M>::min());
    if (!fits) throw_does_not_fit(name, i);
    m = static_cast<M>(i);
  } else if constexpr (std::is_floating_point_v<M> && std::is_same_v<std::decay_t<V>, double>) {
    m = static_cast<M>(v);
  } else if constexpr (is_eigen_vector<M>::value && std::is_same_v<std::decay_t<V>, std::vector<double>>) {
    if (v.size() != static_cast<std::size_t>(M::RowsAtCompileTime)) throw_wrong_length(name, M::RowsAtCompileTime, v.size());
    for (int i = 0; i < M::RowsAtCompileTime; ++i) m[i] = static_cast<typename M::Scalar>(v[i]);
  } else {
    static_assert(std::is_constructible_v<M, V>,
                  "ParamBinder: the member's type cannot hold this parameter's value; bind a setter instead");
    m = M(std::forward<V>(v));
  }
}
}  // namespace detail

// Collects a node's declarations (for its spec) and, given the Params of one node instance, fills the members.
class ParamBinder {
 public:
  ParamBinder() = default;                                  // collecting the spec
  explicit ParamBinder(const Params& p) : params_(&p) {}    // filling a node

  template <class T>
  ParamBinding& boolean(std::string name, T&& target, bool def) {
    return add<bool>(ParamSpec::boolean(std::move(name), def), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& integer(std::string name, T&& target, std::int64_t def) {
    return add<std::int64_t>(ParamSpec::integer(std::move(name), def), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& real(std::string name, T&& target, double def) {
    return add<double>(ParamSpec::real(std::move(name), def), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& string(std::string name, T&& target, std::string def) {
    return add<std::string>(ParamSpec::string(std::move(name), std::move(def)), std::forward<T>(target));
  }
  // A string from a fixed list, into a string member or a setter.
  template <class T, std::enable_if_t<std::is_same_v<std::decay_t<T>, std::string> ||
                                          (!std::is_lvalue_reference_v<T> && std::is_invocable_v<T, const std::string&>),
                                      int> = 0>
  ParamBinding& choice(std::string name, T&& target, std::string def, std::vector<std::string> choices) {
    return add<std::string>(ParamSpec::choice(std::move(name), std::move(def), std::move(choices)),
                            std::forward<T>(target));
  }
  // A string from a fixed list, into the member value each name stands for (an enum, a bool).
  template <class M, std::enable_if_t<!std::is_same_v<M, std::string>, int> = 0>
  ParamBinding& choice(std::string name, M& target, std::string def,
                       std::vector<std::pair<std::string, typename detail::identity<M>::type>> choices) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    return add<std::string>(ParamSpec::choice(std::move(name), std::move(def), std::move(names)),
                            [&target, choices = std::move(choices)](const std::string& v) {
                              for (const auto& c : choices)
                                if (c.first == v) target = c.second;
                            });
  }
  template <class T>
  ParamBinding& input_path(std::string name, T&& target) {
    return add<std::filesystem::path>(ParamSpec::input_path(std::move(name)), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& output_path(std::string name, T&& target, std::string def = {}) {
    return add<std::filesystem::path>(ParamSpec::output_path(std::move(name), std::move(def)), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& vector(std::string name, T&& target, std::vector<double> def, int length = -1) {
    return add<std::vector<double>>(ParamSpec::vector(std::move(name), std::move(def), length), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& string_list(std::string name, T&& target, std::vector<std::string> def = {}) {
    return add<std::vector<std::string>>(ParamSpec::string_list(std::move(name), std::move(def)),
                                         std::forward<T>(target));
  }
  template <class T>
  ParamBinding& real_map(std::string name, T&& target) {
    return add<std::map<std::string, double>>(ParamSpec::real_map(std::move(name)), std::forward<T>(target));
  }
  template <class T>
  ParamBinding& string_map(std::string name, T&& target) {
    return add<std::map<std::string, std::string>>(ParamSpec::string_map(std::move(name)), std::forward<T>(target));
  }

  // The declarations in order; throws Error for a name declared twice.
  std::vector<ParamSpec> specs() const;
  // Fills every target (unconditional ones first, then the conditional ones in order), then runs the checks.
  // Throws ParamError naming the parameter.
  void apply() const;

 private:
  template <class V, class T>
  ParamBinding& add(ParamSpec spec, T&& target) {
    ParamBinding& b = bindings_.emplace_back(std::move(spec));
    // A non-const lvalue is a member, even one that can be called (an Eigen vector takes index lists).
    constexpr bool member = std::is_lvalue_reference_v<T> && !std::is_const_v<std::remove_reference_t<T>>;
    if constexpr (!member && std::is_invocable_v<T, const V&>) {
      b.assign_ = [f = std::forward<T>(target)](const Params& p, const std::string& n) mutable {
        if (auto v = p.get_optional<V>(n)) f(*v);
      };
    } else {
      static_assert(member, "ParamBinder: the target is a member (an lvalue) or a setter callable with the value");
      auto* m = &target;
      b.assign_ = [m](const Params& p, const std::string& n) {
        if (auto v = p.get_optional<V>(n)) detail::assign_value(*m, std::move(*v), n);
      };
    }
    return b;
  }

  const Params* params_ = nullptr;
  std::deque<ParamBinding> bindings_;  // a deque: each binding's address stays valid while the chain runs
};

namespace detail {
template <class T, class = void>
struct has_params : std::false_type {};
template <class T>
struct has_params<T, std::void_t<decltype(std::declval<T&>().params(std::declval<ParamBinder&>()))>>
    : std::true_type {};
template <class T, class = void>
struct has_initialize : std::false_type {};
template <class T>
struct has_initialize<T, std::void_t<decltype(std::declval<T&>().initialize())>> : std::true_type {};
}  // namespace detail

// T's whole spec: its spec() (ports, docs) and the parameters its params() declares.
template <class T>
NodeSpec node_spec() {
  NodeSpec s = T::spec();
  if constexpr (detail::has_params<T>::value) {
    T blank;
    ParamBinder b;
    blank.params(b);
    for (auto& p : b.specs()) s.params.push_back(std::move(p));
  }
  return s;
}

// One node from the Params its spec validated: default-constructed, its params() filled, then its optional
// `void initialize()` (what it derives from several parameters); or, for a node without params(), its
// `explicit T(const Params&)` constructor.
template <class T>
std::unique_ptr<T> make_instance(const Params& p) {
  if constexpr (detail::has_params<T>::value) {
    auto n = std::make_unique<T>();
    ParamBinder b(p);
    n->params(b);
    b.apply();
    if constexpr (detail::has_initialize<T>::value) n->initialize();
    return n;
  } else if constexpr (std::is_constructible_v<T, const Params&>) {
    return std::make_unique<T>(p);
  } else {
    return std::make_unique<T>();
  }
}

}  // namespace cellmap
