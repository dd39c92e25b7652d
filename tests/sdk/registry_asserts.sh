#!/usr/bin/env bash
# Registry::add<T> names what a node lacks in one static_assert line: compiles a node missing spec(), a way
# to construct it (params() with a default constructor, or a Params constructor) or run() against the SDK
# headers and expects exactly that message.
set -euo pipefail
cxx=$1
include=$2
shift 2
work=$(mktemp -d /tmp/cellmap-registry-XXXXXX)
trap 'rm -rf "$work"' EXIT
check() {
  local name=$1 body=$2 want=$3
  cat > "$work/$name.cpp" <<CPP
#include "cellmap/sdk.hpp"
using namespace cellmap;
$body
void reg(Registry& r) { r.add<N>(); }
CPP
  if out=$("$cxx" -std=c++17 -fsyntax-only -I"$include" "$@" "$work/$name.cpp" 2>&1); then
    echo "FAIL: $name compiled"; exit 1
  fi
  grep -q "$want" <<<"$out" || { echo "FAIL: $name: no '$want' in:"; echo "$out" | head -20; exit 1; }
  # The assert is the only error: the registration is not attempted, so no template noise follows.
  [ "$(grep -c 'error:' <<<"$out")" = 1 ] || { echo "FAIL: $name: more than one error:"; echo "$out" | grep 'error:'; exit 1; }
}
check no_spec 'struct N : Node { explicit N(const Params&) {} void run(Context&) override {} };' \
  'T needs `static cellmap::NodeSpec spec()`' "$@"
check no_ctor 'struct N : Node { static NodeSpec spec() { return NodeSpec("t.n", "n"); } explicit N(int) {} void run(Context&) override {} };' \
  'T needs `void params(cellmap::ParamBinder& b)` and a default constructor, or a constructor `explicit T(const cellmap::Params& p)`' "$@"
check no_default_ctor 'struct N : Node { static NodeSpec spec() { return NodeSpec("t.n", "n"); } explicit N(int) {} void params(ParamBinder&) {} void run(Context&) override {} };' \
  'a T with `void params(cellmap::ParamBinder&)` needs a default constructor' "$@"
check no_run 'struct N : Node { static NodeSpec spec() { return NodeSpec("t.n", "n"); } explicit N(const Params&) {} };' \
  'T must override `void run(cellmap::Context& ctx) override`' "$@"
check not_a_node 'struct N { static NodeSpec spec() { return NodeSpec("t.n", "n"); } explicit N(const Params&) {} void run(Context&) {} };' \
  'T must derive from cellmap::Node' "$@"
echo "Registry::add: 5 incomplete nodes refused, each with its one message"
