#pragma once
#include <cstdint>
#include <memory>
#include <type_traits>

#include "cellmap/bind.hpp"
#include "cellmap/node.hpp"
#include "cellmap/data.hpp"
#include "cellmap/version.hpp"

// The one C entry point a plugin exports. The host reads magic, abi_version and fingerprint before it touches
// anything C++; only when all match does it call register_all.
extern "C" {
#define CELLMAP_PLUGIN_MAGIC 0x50414d43u /* "CMAP" */
#define CELLMAP_PLUGIN_ENTRY_NAME "cellmap_plugin_entry"
struct cellmap_plugin_descriptor {
  std::uint32_t magic;
  std::uint32_t abi_version;
  const char* fingerprint;
  const char* name;
  const char* version;
  const char* summary;
  void (*register_all)(void* registry);  // cellmap::Registry*
};
typedef const struct cellmap_plugin_descriptor* (*cellmap_plugin_entry_fn)(void);
}

namespace cellmap {

namespace detail {
template <class T, class = void>
struct has_spec : std::false_type {};
template <class T>
struct has_spec<T, std::enable_if_t<std::is_convertible_v<decltype(T::spec()), NodeSpec>>> : std::true_type {};
}  // namespace detail

class Registry {
 public:
  virtual ~Registry() = default;
  virtual void add_node(NodeSpec spec, NodeFactory factory) = 0;
  virtual void add_type(TypeSpec spec) = 0;

  // T has `static NodeSpec spec()`, `void run(Context&)` and either `void params(ParamBinder&)` with a default
  // constructor (cellmap/bind.hpp: each parameter declared once) or a constructor taking `const Params&`. Each
  // missing piece is one readable compile error (as BehaviorTree.CPP's registerNodeType does), not a page of
  // template noise from make_unique.
  template <class T>
  void add() {
    constexpr bool node = std::is_base_of_v<Node, T>;
    constexpr bool spec = detail::has_spec<T>::value;
    constexpr bool run = !std::is_abstract_v<T>;
    constexpr bool bound = detail::has_params<T>::value;
    // An abstract T: run() says it.
    constexpr bool ctor = !run || (bound ? std::is_default_constructible_v<T>
                                         : std::is_constructible_v<T, const Params&> || std::is_default_constructible_v<T>);
    static_assert(node, "Registry::add<T>: T must derive from cellmap::Node");
    static_assert(spec, "Registry::add<T>: T needs `static cellmap::NodeSpec spec()` (its ports and docs)");
    static_assert(ctor || !bound, "Registry::add<T>: a T with `void params(cellmap::ParamBinder&)` needs a default constructor");
    static_assert(ctor || bound, "Registry::add<T>: T needs `void params(cellmap::ParamBinder& b)` and a default "
                                 "constructor, or a constructor `explicit T(const cellmap::Params& p)`");
    static_assert(run, "Registry::add<T>: T must override `void run(cellmap::Context& ctx) override`");
    if constexpr (node && spec && ctor && run)
      add_node(node_spec<T>(), [](const Params& p) -> std::unique_ptr<Node> { return make_instance<T>(p); });
  }
  template <class T>
  void add_type(std::string doc) {
    add_type(TypeSpec{std::string(T::kType), std::move(doc)});
  }
};

}  // namespace cellmap

#define CELLMAP_EXPORT __attribute__((visibility("default")))

// Usage, once per plugin:  CELLMAP_PLUGIN("io", "0.1.0", "File readers and writers") { registry.add<ReadCloudNode>(); }
#define CELLMAP_PLUGIN(NAME, VERSION, SUMMARY)                                                         \
  static void cellmap_register_nodes_(::cellmap::Registry& registry);                                 \
  static void cellmap_register_c_(void* r) { cellmap_register_nodes_(*static_cast<::cellmap::Registry*>(r)); } \
  extern "C" CELLMAP_EXPORT const cellmap_plugin_descriptor* cellmap_plugin_entry(void) {             \
    static const cellmap_plugin_descriptor d = {CELLMAP_PLUGIN_MAGIC, CELLMAP_ABI_VERSION,             \
                                                CELLMAP_BUILD_FINGERPRINT, NAME, VERSION, SUMMARY,     \
                                                &cellmap_register_c_};                                \
    return &d;                                                                                         \
  }                                                                                                    \
  static void cellmap_register_nodes_(::cellmap::Registry& registry)
