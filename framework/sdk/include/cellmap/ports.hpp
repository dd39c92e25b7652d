#pragma once
// Ports named once (MediaPipe's `static constexpr Input<T> kIn{"IN"}`). A node declares each port as a typed
// constant, and spec() and run() both name the port through it, so a mistyped port is an undeclared identifier
// and a value of the wrong type or a port of the wrong kind is a compile error, not a failed run:
//   static constexpr cellmap::Input<cellmap::PointCloud> kCloud{"cloud"};
//   static constexpr cellmap::Output<cellmap::PointCloud> kCloudOut{"cloud"};
//   spec():  .input(kCloud, "points to move").output(kCloudOut, "the moved points")
//   run():   auto in = ctx.input(kCloud); ... ctx.output(kCloudOut, std::move(out));
// The kind says how the port is wired: Input must be, OptionalInput may be (ctx.input gives nullptr when it is
// not), MultiInput takes a list of wires (ctx.inputs). T may be incomplete where the constant is declared.
#include <cstddef>
#include <memory>
#include <type_traits>

namespace cellmap {

struct Data;

enum class PortKind { Input, OptionalInput, MultiInput, Output };

namespace detail {
struct PortTag {};
}  // namespace detail

// What the four kinds below share: the name, the data type T and the kind.
template <class T, PortKind K>
class Port : public detail::PortTag {
 public:
  using type = T;
  static constexpr PortKind kind = K;
  constexpr explicit Port(const char* name) : name_(name) {}
  // The port's name in graphs, as spec() declares it and `cellmap describe` prints it.
  constexpr const char* name() const { return name_; }

 private:
  const char* name_;
};

// Four types, not aliases of Port, so a compiler's notes name the kind: `P = cellmap::Input<PointCloud>`.
template <class T> struct Input : Port<T, PortKind::Input> { using Port<T, PortKind::Input>::Port; };
template <class T> struct OptionalInput : Port<T, PortKind::OptionalInput> { using Port<T, PortKind::OptionalInput>::Port; };
template <class T> struct MultiInput : Port<T, PortKind::MultiInput> { using Port<T, PortKind::MultiInput>::Port; };
template <class T> struct Output : Port<T, PortKind::Output> { using Port<T, PortKind::Output>::Port; };

namespace detail {
template <class P>
constexpr bool is_port = std::is_base_of_v<PortTag, P>;

template <class P, bool = is_port<P>>
struct port_traits {
  using type = Data;  // not a port: what the calls return while their static_assert says why
  static constexpr bool input = false, output = false;
  static constexpr PortKind kind = PortKind::Input;
};
template <class P>
struct port_traits<P, true> {
  using type = typename P::type;
  static constexpr PortKind kind = P::kind;
  static constexpr bool input = kind != PortKind::Output, output = kind == PortKind::Output;
};
template <class P>
using port_type = typename port_traits<P>::type;

// What every call that takes a port checks first: a constant, not a string, and no template argument (the constant
// gives the type). `explicit_args` counts the template arguments the call was given.
template <class P, std::size_t explicit_args>
constexpr bool named_port() {
  static_assert(explicit_args == 0, "cellmap port: the port's constant gives its data type: write input(kCloud), "
                                    "inputs(kClouds), output(kCloudOut, value), not input<T>(...)");
  static_assert(explicit_args != 0 || is_port<P>,
                "cellmap port: name the port by the constant the node declares once, "
                "`static constexpr cellmap::Input<T> kName{\"name\"};`, not by a string");
  return explicit_args == 0 && is_port<P>;
}

template <class V, class T>
struct is_shared_ptr_of : std::false_type {};
template <class U, class T>
struct is_shared_ptr_of<std::shared_ptr<U>, T> : std::is_same<std::remove_const_t<U>, T> {};
}  // namespace detail

}  // namespace cellmap
