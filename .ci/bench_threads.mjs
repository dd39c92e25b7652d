// Does a second thread ever make a node slower? Each threaded node of the shipped pipelines, alone in a graph,
// on that pipeline's own intermediate data (the raw-depth graph's fused, voxelised, outlier-free and smoothed
// clouds of a 144-frame cell; the demo-size and a 215k-triangle spatial mesh), run by the runner with --jobs 1
// and --jobs 2 alternately. Prints each node's median wall time on one and on two threads and their ratio; a
// ratio below 0.95 is flagged. Usage: node bench_threads.mjs CELLMAP ROOT WORKDIR [RUNS [ONLY]]. WORKDIR holds the cells
// bench_job.mjs simulates (cell-144, cell-144-mesh2cm); they are simulated here when missing. ONLY, if given,
// keeps the cases whose description contains it.
import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join, resolve } from "node:path";

import { cells, median, run as runExe } from "./bench_cells.mjs";

const [cellmapArg, rootArg, workArg, runsArg, only] = process.argv.slice(2);
// Graph paths resolve against the graph file, so every path written into one is absolute.
const [cellmap, root, work] = [cellmapArg, rootArg, workArg].map((p) => resolve(p));
const runs = Number(runsArg || 5);
const run = (args) => runExe(cellmap, args);
const [cell, fine] = cells(cellmap, root, work, 144);
const dir = join(work, "threads");
mkdirSync(dir, { recursive: true });
const graph = (name, body) => {
  const path = join(dir, `${name}.yaml`);
  writeFileSync(path, `cellmap: 1\nnodes:\n${body}`);
  return path;
};

// The raw-depth pipeline's stages, written once as the inputs of the single-node graphs below (the same node
// parameters as graphs/cell_raw_depth.yaml and graphs/common/clean.yaml).
const stages = join(dir, "stages");
if (!existsSync(join(stages, "mls.pcd"))) {
  console.log("bench_threads: writing the raw-depth pipeline's intermediate clouds");
  run(["-q", "run", graph("stages", `
  - {id: recording, type: mapping.read_stream_recorder, params: {folder: "${cell}/recording"}}
  - {id: fuse, type: mapping.depth_fuser, inputs: {depth: recording.depth}, params: {min_range: 1.0, max_range: 3.3}}
  - {id: zup, type: filter.transform, inputs: {cloud: fuse.cloud}, params: {preset: y_up_to_z_up, frame: map}}
  - {id: voxel, type: filter.voxel_grid, inputs: {cloud: zup.cloud}, params: {leaf: 0.01}}
  - {id: outliers, type: filter.radius_outlier, inputs: {cloud: voxel.cloud}, params: {radius: 0.05, min_neighbors: 9}}
  - {id: mls, type: filter.mls, inputs: {cloud: outliers.cloud}, params: {radius: 0.03, order: 2}}
  - {id: planes, type: filter.planes, inputs: {cloud: mls.cloud}, params: {max_planes: 3, distance: 0.01, project_distance: 0.01, min_inliers: 2000}}
  - {id: w_fused, type: io.write_cloud, inputs: {cloud: fuse.cloud}, params: {path: fused.pcd}}
  - {id: w_zup, type: io.write_cloud, inputs: {cloud: zup.cloud}, params: {path: zup.pcd}}
  - {id: w_voxel, type: io.write_cloud, inputs: {cloud: voxel.cloud}, params: {path: voxel.pcd}}
  - {id: w_outliers, type: io.write_cloud, inputs: {cloud: outliers.cloud}, params: {path: outliers.pcd}}
  - {id: w_mls, type: io.write_cloud, inputs: {cloud: mls.cloud}, params: {path: mls.pcd}}
  - {id: w_planes, type: io.write_cloud, inputs: {cloud: planes.cloud}, params: {path: planes.pcd}}
`), "--out", stages]);
}
const read = (file) => `  - {id: in, type: io.read_cloud, params: {path: "${join(stages, file)}"}}\n`;
const mesh = (obj) => `  - {id: mesh, type: io.read_mesh, params: {path: "${obj}"}}
  - {id: zup, type: filter.transform, inputs: {mesh: mesh.mesh}, params: {preset: y_up_to_z_up, frame: map}}\n`;

const cases = [
  { node: "fuse", what: "depth fuser, 144 frames", g: `
  - {id: recording, type: mapping.read_stream_recorder, params: {folder: "${cell}/recording"}}
  - {id: fuse, type: mapping.depth_fuser, inputs: {depth: recording.depth}, params: {min_range: 1.0, max_range: 3.3}}\n` },
  { node: "zup", what: "transform, fused cloud", g: read("fused.pcd") +
    `  - {id: zup, type: filter.transform, inputs: {cloud: in.cloud}, params: {preset: y_up_to_z_up, frame: map}}\n` },
  { node: "voxel", what: "voxel grid 1 cm, fused cloud", g: read("zup.pcd") +
    `  - {id: voxel, type: filter.voxel_grid, inputs: {cloud: in.cloud}, params: {leaf: 0.01}}\n` },
  { node: "outliers", what: "radius outliers, voxelised", g: read("voxel.pcd") +
    `  - {id: outliers, type: filter.radius_outlier, inputs: {cloud: in.cloud}, params: {radius: 0.05, min_neighbors: 9}}\n` },
  { node: "mls", what: "MLS 3 cm, outlier-free", g: read("outliers.pcd") +
    `  - {id: mls, type: filter.mls, inputs: {cloud: in.cloud}, params: {radius: 0.03, order: 2}}\n` },
  { node: "planes", what: "RANSAC planes, smoothed", g: read("mls.pcd") +
    `  - {id: planes, type: filter.planes, inputs: {cloud: in.cloud}, params: {max_planes: 3, distance: 0.01, project_distance: 0.01, min_inliers: 2000}}\n` },
  { node: "crop", what: "crop sphere 1.3 m, clean map", g: read("planes.pcd") +
    `  - {id: crop, type: filter.crop, inputs: {cloud: in.cloud}, params: {shape: sphere, center: [0.6, 1.6, -1.6], radius: 1.3}}\n` },
  { node: "build", what: "occupancy mark 5 cm, clean map", g: read("planes.pcd") +
    `  - {id: build, type: occupancy.build, inputs: {cloud: in.cloud}, params: {mode: mark, leaf: 0.05}}\n` },
  { node: "sample", what: "mesh sampler, demo mesh (8.7k triangles)", g: mesh(`${cell}/spatial_mesh.obj`) +
    `  - {id: sample, type: mapping.mesh_sampler, inputs: {mesh: zup.mesh}, params: {mode: density, density: 40000, seed: 1}}\n` },
  { node: "sample", what: "mesh sampler, 215k triangles", g: mesh(`${fine}/spatial_mesh.obj`) +
    `  - {id: sample, type: mapping.mesh_sampler, inputs: {mesh: zup.mesh}, params: {mode: density, density: 40000, seed: 1}}\n` },
  { node: "register", what: "robot.register, clean map", g: read("planes.pcd") + `
  - {id: robot, include: "${join(root, "graphs/cells/demo_robot.yaml")}"}
  - {id: seed, type: robot.seed, inputs: {robot: robot.robot}, params: {file: "${join(root, "graphs/cells/demo_seed.yaml")}"}}
  - {id: register, type: robot.register, inputs: {map: in.cloud, robot: robot.cloud, seed: seed.transform}}\n` },
];

console.log(`\n== threads: each node alone, --jobs 1 against --jobs 2, medians of ${runs} runs`);
console.log(`${"node".padEnd(44)} ${"1 thread".padStart(10)} ${"2 threads".padStart(10)} ${"1/2".padStart(6)}`);
let slower = 0;
for (const [i, c] of cases.entries()) {
  if (only && !c.what.includes(only)) continue;
  const path = graph(`case${i}`, c.g);
  const out = join(dir, `out${i}`);
  const t = { 1: [], 2: [] }, threads = {};
  for (let r = 0; r < runs; ++r)
    for (const j of [1, 2]) {
      rmSync(out, { recursive: true, force: true });
      run(["-q", "run", path, "--jobs", String(j), "--out", out]);
      const n = JSON.parse(readFileSync(join(out, "run-report.json"), "utf8")).nodes.find((x) => x.id === c.node);
      if (!n) throw new Error(`${path}: no node '${c.node}' in its run report`);
      t[j].push(n.wall_s);
      threads[j] = n.threads;
    }
  const a = median(t[1]), b = median(t[2]), ratio = a / b;
  if (ratio < 0.95) ++slower;
  console.log(`${c.what.padEnd(44)} ${(a * 1e3).toFixed(1).padStart(8)}ms ${(b * 1e3).toFixed(1).padStart(8)}ms ` +
              `${ratio.toFixed(2).padStart(6)}${ratio < 0.95 ? "  <- slower on two" : ""}` +
              `${threads[2] === 1 ? "  (given one thread)" : ""}`);
}
console.log(slower ? `${slower} node(s) slower on two threads` : "no node is slower on two threads");
