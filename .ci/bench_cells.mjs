// What the whole-job benchmarks share: running the runner, medians, and the simulated cells they run on, kept
// in WORKDIR between runs (simulated when missing).
import { spawnSync } from "node:child_process";
import { existsSync } from "node:fs";
import { join } from "node:path";

export const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];

// Runs `exe ARGS` (output hidden, errors shown); throws on a non-zero exit; returns the wall time in s.
export const run = (exe, args) => {
  const t0 = process.hrtime.bigint();
  const r = spawnSync(exe, args, { stdio: ["ignore", "ignore", "inherit"] });
  if (r.status !== 0) throw new Error(`${exe} ${args.join(" ")}: exit ${r.status}`);
  return Number(process.hrtime.bigint() - t0) / 1e9;
};

// The demo cell walked with FRAMES long-throw frames, and the same walk with a 2 cm-edge spatial mesh: the demo
// cell's own mesh has 8.7k triangles (12 cm edges), the fine one 215k at 144 frames, twice the 100k triangles
// issue 16's 1 s goal names. Returns the two cell folders.
export const cells = (cellmap, root, work, frames) =>
  [[`cell-${frames}`, []], [`cell-${frames}-mesh2cm`, ["--set", "mesh_edge=0.02"]]].map(([name, extra]) => {
    const dir = join(work, name);
    if (!existsSync(join(dir, "run-report.json"))) {
      console.log(`simulating a cell with ${frames} long-throw frames into ${dir}`);
      run(cellmap, ["-q", "run", join(root, "graphs/simulate_cell.yaml"), "--set", `frames=${frames}`, ...extra,
                    "--out", dir]);
    }
    return dir;
  });
