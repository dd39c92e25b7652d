#pragma once
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cellmap/data.hpp"
#include "cellmap/error.hpp"
#include "cellmap/ports.hpp"
#include "cellmap/types/metrics.hpp"

namespace spdlog {
class logger;
}

namespace cellmap {

// What a running node sees of the engine. Implemented by the engine; a plugin only calls it.
class Context {
 public:
  virtual ~Context() = default;

  virtual const std::string& node_id() const = 0;
  virtual spdlog::logger& log() = 0;
  // Threads this node may use (the engine's budget for it); OpenMP regions should pass it to num_threads.
  virtual int threads() const = 0;

  // The value wired into an Input<T> or OptionalInput<T> (cellmap/ports.hpp); nullptr when an optional input
  // is not wired.
  template <class... NoTemplateArgs, class P>
  std::shared_ptr<const detail::port_type<P>> input(const P& port) const {
    constexpr bool named = detail::named_port<P, sizeof...(NoTemplateArgs)>();
    constexpr PortKind kind = detail::port_traits<P>::kind;
    constexpr bool kind_ok = named && (kind == PortKind::Input || kind == PortKind::OptionalInput);
    static_assert(!named || kind_ok,
                  "Context::input(port): port must be an Input<T> or OptionalInput<T> "
                  "(a MultiInput<T> is read with ctx.inputs(port), an Output<T> written with ctx.output)");
    if constexpr (kind_ok) {
      auto v = inputs_raw(port.name());
      if (!v.empty()) return checked_cast<detail::port_type<P>>(v.front(), port.name());
    }
    return nullptr;
  }
  // Every value wired into a MultiInput<T>, in graph order.
  template <class... NoTemplateArgs, class P>
  std::vector<std::shared_ptr<const detail::port_type<P>>> inputs(const P& port) const {
    constexpr bool named = detail::named_port<P, sizeof...(NoTemplateArgs)>();
    constexpr bool kind_ok = named && detail::port_traits<P>::kind == PortKind::MultiInput;
    static_assert(!named || kind_ok,
                  "Context::inputs(port): port must be a MultiInput<T> "
                  "(an Input<T> or OptionalInput<T> is read with ctx.input(port))");
    std::vector<std::shared_ptr<const detail::port_type<P>>> out;
    if constexpr (kind_ok)
      for (auto& v : inputs_raw(port.name())) out.push_back(checked_cast<detail::port_type<P>>(v, port.name()));
    return out;
  }
  // Publishes `value`, a std::shared_ptr<T> or std::shared_ptr<const T>, to an Output<T>.
  template <class... NoTemplateArgs, class P, class V>
  void output(const P& port, V&& value) {
    constexpr bool named = detail::named_port<P, sizeof...(NoTemplateArgs)>();
    constexpr bool kind_ok = named && detail::port_traits<P>::output;
    constexpr bool value_ok = detail::is_shared_ptr_of<std::decay_t<V>, detail::port_type<P>>::value;
    static_assert(!named || kind_ok,
                  "Context::output(port, value): port must be an Output<T> (an input is read with ctx.input(port))");
    static_assert(!kind_ok || value_ok,
                  "Context::output(port, value): value must be a std::shared_ptr<T> or std::shared_ptr<const T> of "
                  "the port's own T");
    if constexpr (kind_ok && value_ok) output_raw(port.name(), DataPtr(std::forward<V>(value)));
  }

  // A live source's value so far (NodeSpec::live_source): the engine hands it to the per-frame nodes it feeds.
  // Outside a live run it is dropped: a batch run sees only what output() publishes at the end.
  template <class... NoTemplateArgs, class P, class V>
  void emit(const P& port, V&& value) {
    constexpr bool named = detail::named_port<P, sizeof...(NoTemplateArgs)>();
    constexpr bool kind_ok = named && detail::port_traits<P>::output;
    constexpr bool value_ok = detail::is_shared_ptr_of<std::decay_t<V>, detail::port_type<P>>::value;
    static_assert(!named || kind_ok, "Context::emit(port, value): port must be an Output<T>");
    static_assert(!kind_ok || value_ok,
                  "Context::emit(port, value): value must be a std::shared_ptr<T> or std::shared_ptr<const T> of "
                  "the port's own T");
    if constexpr (kind_ok && value_ok) emit_raw(port.name(), DataPtr(std::forward<V>(value)));
  }

  // A figure for the run report, under "<node id>.<name>".
  virtual void metric(const std::string& name, MetricValue value) = 0;
  // Fraction done, 0..1; cheap and thread-safe: call it from inner loops. Throws Cancelled after an interrupt.
  virtual void progress(double fraction) = 0;
  virtual bool cancelled() const = 0;

  // Where to write an output file that must end at `final_path`: the engine renames it into place only when
  // the whole run succeeds, so a failed run never leaves a half-written file nor replaces a good one.
  virtual std::filesystem::path stage_file(const std::filesystem::path& final_path) = 0;

 protected:
  virtual std::vector<DataPtr> inputs_raw(const std::string& port) const = 0;
  virtual void output_raw(const std::string& port, DataPtr value) = 0;
  virtual void emit_raw(const std::string& port, DataPtr value) { (void)port; (void)value; }

 private:
  template <class T>
  static std::shared_ptr<const T> checked_cast(const DataPtr& v, const std::string& port) {
    if (!v || v->type_name() != T::kType)
      throw Error("input '" + port + "' holds " + (v ? std::string(v->type_name()) : "nothing") +
                  ", expected " + std::string(T::kType));
    return std::static_pointer_cast<const T>(v);
  }
};

}  // namespace cellmap
