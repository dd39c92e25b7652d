#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "cellmap/data.hpp"
#include "cellmap/params.hpp"
#include "cellmap/ports.hpp"
#include "cellmap/roles.hpp"

namespace cellmap {

class Context;

struct PortSpec {
  std::string name;
  std::string type;  // a registered type name, e.g. "cloud"
  std::string doc;
  bool required = true;  // inputs only: must be wired
  bool multiple = false;  // inputs only: takes a list of wires
  std::optional<Role> role;  // what the port is to the editor (cellmap/roles.hpp)
};

// How a node takes part in a live run (`cellmap live`, docs/live.md): a batch node runs once per scheduled pass;
// a live source runs for the whole walk and emits its outputs as they grow (Context::emit); a per-frame node fed
// by a live source integrates each growth as it comes (FrameNode) and publishes on the schedule.
enum class Liveness { Batch, LiveSource, PerFrame };
// What a live source's value is a function of: the outside world (a headset's stream: two walks under one set of
// parameters differ), or its parameters and the files they name (a recording released at its own pace).
enum class LiveOrigin { Outside, Files };

// What a node type declares about itself, next to its code (BehaviorTree.CPP's providedPorts, PDAL's options):
// the engine checks a whole graph against these before any data flows.
struct NodeSpec {
  std::string type;     // "filter.voxel_grid"
  std::string summary;  // one line
  std::string doc;      // paragraphs, for `cellmap describe`
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  std::vector<MetricRole> metric_roles;  // the metrics the editor reads (cellmap/roles.hpp)
  Liveness liveness = Liveness::Batch;
  LiveOrigin live_origin = LiveOrigin::Outside;  // a live source's only

  NodeSpec(std::string type_, std::string summary_) : type(std::move(type_)), summary(std::move(summary_)) {}

  // A port by its constant (cellmap/ports.hpp), whose kind says whether it must be wired, may be, or takes a
  // list of wires; `role`, when given, says what the port is to the editor (cellmap/roles.hpp).
  template <class... NoTemplateArgs, class P>
  NodeSpec& input(const P& port, std::string doc_, std::optional<Role> role = {}) {
    constexpr bool named = detail::named_port<P, sizeof...(NoTemplateArgs)>();
    constexpr bool kind_ok = named && detail::port_traits<P>::input;
    static_assert(!named || kind_ok,
                  "NodeSpec::input(port, doc): port must be an Input<T>, OptionalInput<T> or MultiInput<T> "
                  "(an Output<T> is declared with .output(port, doc))");
    if constexpr (kind_ok) add_port<P>(inputs, port.name(), std::move(doc_), role);
    return *this;
  }
  template <class... NoTemplateArgs, class P>
  NodeSpec& output(const P& port, std::string doc_, std::optional<Role> role = {}) {
    constexpr bool named = detail::named_port<P, sizeof...(NoTemplateArgs)>();
    constexpr bool kind_ok = named && detail::port_traits<P>::output;
    static_assert(!named || kind_ok,
                  "NodeSpec::output(port, doc): port must be an Output<T> (an input is declared with .input(port, doc))");
    if constexpr (kind_ok) add_port<P>(outputs, port.name(), std::move(doc_), role);
    return *this;
  }
  // A metric a person reads: shown as `label`, the value times `scale` in `unit` with `decimals` decimals.
  NodeSpec& figure(std::string metric, std::string label, std::string unit = {}, double scale = 1, int decimals = 3) {
    metric_roles.push_back({Role::Figure, std::move(metric), std::move(label), std::move(unit), scale, decimals, 0});
    return *this;
  }
  // A figure that is a standard deviation of the result: above `limit` (in `unit`) the result is uncertain.
  NodeSpec& doubt(std::string metric, std::string label, std::string unit, double scale, int decimals, double limit) {
    metric_roles.push_back({Role::Doubt, std::move(metric), std::move(label), std::move(unit), scale, decimals, limit});
    return *this;
  }
  // Any other metric role (Role::FreeSpace, the coverage counts); `limit` for one that has it (Role::UnseenShare).
  NodeSpec& metric_role(Role role, std::string metric, double limit = 0) {
    metric_roles.push_back({role, std::move(metric), {}, {}, 1, 3, limit});
    return *this;
  }
  // Runs for the whole walk in a live run, emitting its outputs as they grow; its run() returns at the walk's end
  // with the final values. From the outside it is never a cache hit: what it produces is not a function of its
  // parameters. From files (a recording replayed) a batch run may take it from the cache as any node.
  NodeSpec& live_source(LiveOrigin origin = LiveOrigin::Outside) {
    liveness = Liveness::LiveSource;
    live_origin = origin;
    return *this;
  }
  // Implements FrameNode: fed by a live source, it integrates each new frame instead of running per pass.
  NodeSpec& per_frame() { liveness = Liveness::PerFrame; return *this; }
  NodeSpec& param(ParamSpec p) { params.push_back(std::move(p)); return *this; }
  NodeSpec& describe(std::string d) { doc = std::move(d); return *this; }

 private:
  template <class P>
  static void add_port(std::vector<PortSpec>& to, const char* name, std::string doc_, std::optional<Role> role) {
    using T = typename P::type;
    static_assert(std::is_base_of_v<Data, T>, "NodeSpec: a port's T must be a data type (a struct deriving from "
                                              "cellmap::Data with CELLMAP_DATA_TYPE)");
    if constexpr (std::is_base_of_v<Data, T>)
      to.push_back({name, std::string(T::kType), std::move(doc_), P::kind != PortKind::OptionalInput,
                    P::kind == PortKind::MultiInput, role});
  }
};

// A node instance. Its params(ParamBinder&) declares and fills every parameter (cellmap/bind.hpp), refusing a bad
// combination with a ParamError; run() reads inputs, publishes every output and may be called from any thread.
class Node {
 public:
  virtual ~Node() = default;
  virtual void run(Context& ctx) = 0;
};

// A node that can follow a growing input (NodeSpec::per_frame). In a live run the engine calls begin() once,
// add() each time its live input grew (it reads the input as run() does and integrates only what is new), and
// snapshot() when the schedule fires, which publishes the outputs run() would publish on everything added so far.
// begin() and add() come from the frame thread; snapshot() from the pass's thread, and may run while add() does
// (a snapshot that refits the whole walk must not hold the frames back): a node guards what both touch. An add()
// may emit (Context::emit) its delta, what it added, for the per-frame nodes it feeds and the page's marking.
// `last` is the walk's final snapshot, after every add(): it must equal run() on the
// whole input, so a node that approximates while the walk goes on (a calibration fitted on part of it) does the
// whole work there. run() stays the batch path.
class FrameNode : public Node {
 public:
  virtual void begin(Context& ctx) = 0;
  virtual void add(Context& ctx) = 0;
  virtual void snapshot(Context& ctx, bool last) = 0;
};

using NodeFactory = std::function<std::unique_ptr<Node>(const Params&)>;

}  // namespace cellmap
