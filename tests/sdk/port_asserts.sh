#!/usr/bin/env bash
# Ports are named once, as typed constants (cellmap/ports.hpp): compiles a node that uses every port kind
# correctly (it must compile), then the same node with one mistake each (a mistyped constant, a port of the
# wrong kind, a value of the wrong type, a string instead of a constant, the removed `input<T>("name")` form)
# against the SDK headers, and expects exactly one error with that mistake's message (a mistyped name and a
# wrong input type are the compiler's own errors, in gcc's words). A precompiled header of the two SDK headers
# keeps it quick.
set -euo pipefail
export LC_ALL=C  # the compiler quotes names in ASCII
cxx=$1
include=$2
shift 2
flags=("$@")
work=$(mktemp -d /tmp/cellmap-ports-XXXXXX)
trap 'rm -rf "$work"' EXIT
printf '#include "cellmap/context.hpp"\n#include "cellmap/node.hpp"\n' > "$work/sdk.hpp"
"$cxx" -std=c++17 -x c++-header -I"$include" "${flags[@]}" "$work/sdk.hpp" -o "$work/sdk.hpp.gch"
# A node with one port of each kind; $1 goes into spec()'s chain, $2 into run().
node() {
  cat <<CPP
#include "sdk.hpp"
using namespace cellmap;
struct Cloud : Data { CELLMAP_DATA_TYPE("cloud") };
struct Pose : Data { CELLMAP_DATA_TYPE("transform") };
struct Later;  // a constant may name a type declared but not yet defined
struct N final : Node {
  static constexpr OptionalInput<Later> kLater{"later"};
  static_assert(kLater.name()[0] == 'l', "a port's name is a compile-time constant");
  static constexpr Input<Cloud> kCloud{"cloud"};
  static constexpr OptionalInput<Pose> kSeed{"seed"};
  static constexpr MultiInput<Cloud> kClouds{"clouds"};
  static constexpr Output<Cloud> kCloudOut{"cloud"};
  static constexpr Input<int> kNumber{"number"};
  static NodeSpec spec() {
    return NodeSpec("t.n", "n").input(kCloud, "in").input(kSeed, "seed", Role::Seed).input(kClouds, "more")
        .output(kCloudOut, "out")$1;
  }
  void run(Context& ctx) override {
    std::shared_ptr<const Cloud> cloud = ctx.input(kCloud);
    std::shared_ptr<const Pose> seed = ctx.input(kSeed);
    std::vector<std::shared_ptr<const Cloud>> more = ctx.inputs(kClouds);
    if (seed) ctx.output(kCloudOut, cloud); else ctx.output(kCloudOut, std::make_shared<Cloud>(*more.front()));
    $2;
  }
};
CPP
}
names=(); wants=()
# A case: the node with one mistake and the message expected; all are compiled at the end, in parallel.
check() {
  node "$2" "$3" > "$work/$1.cpp"
  names+=("$1"); wants+=("$4")
}
check typo '' 'ctx.input(kClod)' "'kClod' was not declared in this scope"
check wrong_input_type '' 'std::shared_ptr<const Pose> p = ctx.input(kCloud)' \
  "conversion from 'shared_ptr<const Cloud>' to non-scalar type 'shared_ptr<const Pose>' requested"
check inputs_of_input '' 'ctx.inputs(kCloud)' \
  'Context::inputs(port): port must be a MultiInput<T> (an Input<T> or OptionalInput<T> is read with ctx.input(port))'
check input_of_multi '' 'ctx.input(kClouds)' \
  'Context::input(port): port must be an Input<T> or OptionalInput<T> (a MultiInput<T> is read with ctx.inputs(port)'
check input_of_output '' 'ctx.input(kCloudOut)' 'Context::input(port): port must be an Input<T> or OptionalInput<T>'
check output_to_input '' 'ctx.output(kCloud, cloud)' \
  'Context::output(port, value): port must be an Output<T> (an input is read with ctx.input(port))'
check output_wrong_type '' 'ctx.output(kCloudOut, std::make_shared<Pose>())' \
  "Context::output(port, value): value must be a std::shared_ptr<T> or std::shared_ptr<const T> of the port's own T"
check output_not_shared '' 'ctx.output(kCloudOut, *cloud)' \
  "Context::output(port, value): value must be a std::shared_ptr<T> or std::shared_ptr<const T> of the port's own T"
check spec_input_of_output '.input(kCloudOut, "x")' '' \
  'NodeSpec::input(port, doc): port must be an Input<T>, OptionalInput<T> or MultiInput<T> (an Output<T> is declared with .output(port, doc))'
check spec_output_of_input '.output(kCloud, "x")' '' \
  'NodeSpec::output(port, doc): port must be an Output<T> (an input is declared with .input(port, doc))'
check spec_not_data '.input(kNumber, "x")' '' \
  "NodeSpec: a port's T must be a data type (a struct deriving from cellmap::Data with CELLMAP_DATA_TYPE)"
# The string forms are gone: a port named by a string, or given its type as a template argument, says what to write.
check string_input '' 'ctx.input("cloud")' \
  'cellmap port: name the port by the constant the node declares once, `static constexpr cellmap::Input<T> kName{"name"};`, not by a string'
check string_output '' 'ctx.output("cloud", cloud)' 'cellmap port: name the port by the constant the node declares once'
check string_spec '.input("x", "doc")' '' 'cellmap port: name the port by the constant the node declares once'
check typed_input '' 'ctx.input<Cloud>("cloud")' \
  "cellmap port: the port's constant gives its data type: write input(kCloud), inputs(kClouds), output(kCloudOut, value), not input<T>(...)"
check typed_inputs '' 'ctx.inputs<Cloud>(kClouds)' "cellmap port: the port's constant gives its data type"
check typed_spec '.output<Cloud>("cloud", "doc")' '' "cellmap port: the port's constant gives its data type"
node '' '' > "$work/ok.cpp"
{ printf 'cd %q && ' "$work"; printf '%q ' "$cxx" -std=c++17 -fsyntax-only -Winvalid-pch -I"$work" -I"$include" "${flags[@]}"
  printf '"$1.cpp" > "$1.out" 2>&1; echo $? > "$1.rc"\n'; } > "$work/compile.sh"
printf '%s\n' ok "${names[@]}" | xargs -P "$(nproc)" -n 1 sh "$work/compile.sh"
[ "$(cat "$work/ok.rc")" = 0 ] || { echo "FAIL: the correct node did not compile:"; head -20 "$work/ok.out"; exit 1; }
for i in "${!names[@]}"; do
  name=${names[$i]} want=${wants[$i]} out=$(cat "$work/${names[$i]}.out")
  [ "$(cat "$work/$name.rc")" != 0 ] || { echo "FAIL: $name compiled"; exit 1; }
  grep -qF -- "$want" <<<"$out" || { echo "FAIL: $name: no '$want' in:"; echo "$out" | head -20; exit 1; }
  [ "$(grep -c 'error:' <<<"$out")" = 1 ] || { echo "FAIL: $name: more than one error:"; echo "$out" | grep 'error:'; exit 1; }
done
echo "ports: the correct node compiles; ${#names[@]} mistakes refused, each with its one message"
