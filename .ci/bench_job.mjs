// The whole job as a user waits for it: the shipped raw-depth graph on a simulated cell's recording and the
// shipped mesh graph on its spatial mesh, each run end to end by the runner (a new process: plugin loading,
// reading, every node, writing every output) five times. Prints the medians of the process's wall time, of
// the run report's peak RSS, and each node's wall time, and the raw-depth run's peak RSS against the size of
// its fused cloud. Usage: node bench_job.mjs CELLMAP ROOT WORKDIR [RUNS] [FRAMES]. With CELLMAP_BENCH_BASELINE set
// to another build's runner (an earlier commit's, say), its runs alternate with ours and the ratio is printed:
// the same-run before/after figure on a loaded machine.
import { readFileSync, rmSync } from "node:fs";
import { join } from "node:path";

import { cells, median, run as runExe } from "./bench_cells.mjs";

const [cellmap, root, work, runsArg, framesArg] = process.argv.slice(2);
const runs = Number(runsArg || 5), frames = Number(framesArg || 144);
const baseline = process.env.CELLMAP_BENCH_BASELINE;
const run = (args, exe = cellmap) => runExe(exe, args);
const [cell, fine] = cells(cellmap, root, work, frames);

const jobs = [
  { name: "raw_depth", graph: "graphs/cell_raw_depth.yaml", set: `recording=${cell}/recording` },
  { name: "mesh", graph: "graphs/cell_mesh.yaml", set: `mesh=${cell}/spatial_mesh.obj` },
  { name: "mesh_fine", graph: "graphs/cell_mesh.yaml", set: `mesh=${fine}/spatial_mesh.obj` },
];
const MiB = 1048576;
for (const job of jobs) {
  const out = join(work, job.name);
  const wall = [], rss = [], nodes = new Map(), base = [], baseRss = [];
  let report;
  for (let i = 0; i < runs; ++i) {
    if (baseline) {
      rmSync(out, { recursive: true, force: true });
      base.push(run(["-q", "run", join(root, job.graph), "--set", job.set, "--out", out], baseline));
      baseRss.push(JSON.parse(readFileSync(join(out, "run-report.json"), "utf8")).total.peak_rss_bytes);
    }
    rmSync(out, { recursive: true, force: true });
    wall.push(run(["-q", "run", join(root, job.graph), "--set", job.set, "--out", out]));
    report = JSON.parse(readFileSync(join(out, "run-report.json"), "utf8"));
    rss.push(report.total.peak_rss_bytes);
    for (const n of report.nodes) {
      if (!nodes.has(n.id)) nodes.set(n.id, { type: n.type, wall: [], cpu: [] });
      nodes.get(n.id).wall.push(n.wall_s);
      nodes.get(n.id).cpu.push(n.cpu_s);
    }
  }
  const m = report.metrics;
  const what = job.name === "raw_depth" ? `${m["fuse.frames"] ?? "?"} frames` : `${m["mesh.triangles"] ?? "?"} triangles`;
  console.log(`\n== ${job.name} (${job.graph}, ${what}, ${report.total.jobs} jobs): medians of ${runs} runs`);
  console.log(`whole process ${median(wall).toFixed(3)} s (runs: ${wall.map((w) => w.toFixed(2)).join(" ")}), ` +
              `peak RSS ${(median(rss) / MiB).toFixed(1)} MiB`);
  if (baseline)
    console.log(`baseline ${baseline}: ${median(base).toFixed(3)} s (runs: ${base.map((w) => w.toFixed(2)).join(" ")}), ` +
                `peak RSS ${(median(baseRss) / MiB).toFixed(1)} MiB; baseline / ours = ${(median(base) / median(wall)).toFixed(2)}x`);
  const rows = [...nodes].map(([id, n]) => ({ id, type: n.type, wall: median(n.wall), cpu: median(n.cpu) }));
  const total = median(wall);
  rows.sort((a, b) => b.wall - a.wall);
  console.log(`${"node".padEnd(40)} ${"wall s".padStart(8)} ${"cpu s".padStart(8)} ${"share".padStart(6)}`);
  for (const r of rows.slice(0, 12))
    console.log(`${(r.id + " (" + r.type + ")").padEnd(40)} ${r.wall.toFixed(3).padStart(8)} ` +
                `${r.cpu.toFixed(3).padStart(8)} ${((100 * r.wall) / total).toFixed(0).padStart(5)}%`);
  const fused = m["fuse.points"];
  if (job.name === "raw_depth" && fused) {
    // A fused point is its position (3 floats); the fuser gives no normals or colours.
    const bytes = fused * 12;
    console.log(`fused cloud ${fused} points = ${(bytes / MiB).toFixed(1)} MiB; peak RSS / fused cloud = ` +
                `${(median(rss) / bytes).toFixed(2)}x`);
  }
}
