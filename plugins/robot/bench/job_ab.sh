#!/usr/bin/env bash
# The whole job of one cell with two runners, alternated (before, after, before, ...): the process wall time and one
# node type's wall and CPU time from each run's run-report.json, then the medians and the ratios before / after.
#   job_ab.sh BEFORE_CELLMAP AFTER_CELLMAP CELL.yaml [RUNS (5)] [NODE_TYPE (robot.clear_self)]
# Each runner loads the libraries of its own build (BIN/../lib first on LD_LIBRARY_PATH), so a build copied elsewhere
# runs its own kit. Outputs go to a temporary folder, removed at the end.
set -euo pipefail
before=$(realpath "$1") after=$(realpath "$2") cell=$(realpath "$3") runs=${4:-5} node_type=${5:-robot.clear_self}
work=$(mktemp -d "${TMPDIR:-/tmp}/job_ab.XXXXXX")
trap 'rm -rf "$work"' EXIT
for i in $(seq "$runs"); do
  for which in before after; do
    bin=$before; [ $which = after ] && bin=$after
    rm -rf "$work/out"
    t0=$(date +%s.%N)
    LD_LIBRARY_PATH="$(dirname "$bin")/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$bin" -q run "$cell" --out "$work/out" >/dev/null
    t1=$(date +%s.%N)
    node -e '
      const r = require(process.argv[1]), n = r.nodes.filter(x => x.type === process.argv[2]);
      if (!n.length) { console.error("job_ab.sh: no node of type " + process.argv[2]); process.exit(2); }
      const w = n.reduce((s, x) => s + x.wall_s, 0), c = n.reduce((s, x) => s + x.cpu_s, 0);
      console.log([process.argv[3], (process.argv[5] - process.argv[4]).toFixed(3), w.toFixed(3), c.toFixed(3)].join(" "));
    ' "$work/out/run-report.json" "$node_type" $which "$t0" "$t1" | tee -a "$work/runs"
  done
done
node -e '
  const rows = require("fs").readFileSync(process.argv[1], "utf8").trim().split("\n").map(l => l.split(" "));
  const med = a => { a = a.slice().sort((x, y) => x - y); return a[Math.floor(a.length / 2)]; };
  const m = {};
  for (const w of ["before", "after"]) {
    const r = rows.filter(x => x[0] === w);
    m[w] = [1, 2, 3].map(i => med(r.map(x => +x[i])));
  }
  const names = ["job wall s", process.argv[2] + " wall s", process.argv[2] + " cpu s"];
  names.forEach((n, i) => console.log(`${n}: before ${m.before[i].toFixed(3)} after ${m.after[i].toFixed(3)} ` +
                                      `before/after ${(m.before[i] / m.after[i]).toFixed(2)}`));
' "$work/runs" "$node_type"
