// Benchmark, not a test: (1) load time of the editor with a 2M-point map and 50k voxels (synthetic buffers
// handed to the real page by request interception), (2) edit-to-screen latency of a voxel edit on the demo cell
// through the real server. Prints medians. Usage: CELLMAP_TEST_CELL=DIR node bench.mjs [RUNS]
import { browser, serve, workspace } from './harness.mjs';

const runs = Number(process.argv[2] || 3);
const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

function synthetic(points, voxels) {
  const map = new Float32Array(points * 3);
  for (let i = 0; i < points; ++i) {  // a 4 x 4 m room: floor and two walls, 2.5 m high
    const k = i % 3, u = Math.random(), v = Math.random();
    map.set(k === 0 ? [u * 4 - 1.5, v * 4 - 2, 0] : k === 1 ? [2.5, u * 4 - 2, v * 2.5] : [u * 4 - 1.5, 2, v * 2.5], i * 3);
  }
  const vox = new Float32Array(voxels * 4);
  for (let i = 0; i < voxels; ++i) {
    const s = i % 3 ? 0.025 : 0.05;
    const c = () => (Math.floor((Math.random() * 2.6 - 1.3) / s) + 0.5) * s;
    vox.set([c(), c(), Math.abs(c()), s], i * 4);
  }
  return { map: Buffer.from(map.buffer), voxels: Buffer.from(vox.buffer) };
}

const ws = workspace();
const srv = await serve(ws);
const b = await browser();
try {
  const data = synthetic(2_000_000, 50_000);
  const real = await (await fetch(srv.origin + '/api/state')).json();
  const state = { ...real, map_points: 2_000_000, buffers: {
    map: { url: '/api/buffer/map?v=1', count: 2_000_000, stride: 3, version: 1 },
    voxels: { url: '/api/buffer/voxels?v=2', count: 50_000, stride: 4, version: 2 } } };
  const loads = [];
  for (let r = 0; r < runs; ++r) {
    const page = await b.newPage();
    await page.setViewport({ width: 1200, height: 760 });
    await page.setRequestInterception(true);
    page.on('request', (q) => {
      const p = new URL(q.url()).pathname;
      if (p === '/api/state') q.respond({ contentType: 'application/json', body: JSON.stringify(state) });
      else if (p === '/api/buffer/map') q.respond({ contentType: 'application/octet-stream', body: data.map });
      else if (p === '/api/buffer/voxels') q.respond({ contentType: 'application/octet-stream', body: data.voxels });
      else if (p === '/api/events') q.abort();
      else q.continue();
    });
    const t0 = Date.now();
    await page.goto(srv.url, { timeout: 300000 });
    await page.waitForFunction('window.cellmap && window.cellmap.ready', { timeout: 300000 });
    await frame(page);
    loads.push(Date.now() - t0);
    await page.close();
  }
  console.log(`load, 2M points + 50k voxels: median ${median(loads)} ms of ${runs} (${loads.join(', ')})`);

  const page = await b.newPage();
  await page.setViewport({ width: 1200, height: 760 });
  await page.goto(srv.url, { timeout: 300000 });
  await page.waitForFunction('window.cellmap && window.cellmap.ready', { timeout: 300000 });
  const lat = [], server = [];
  for (let r = 0; r < runs; ++r) {
    const t = await page.evaluate(async (r) => {
      const app = window.cellmap.app;
      app.addEdit({ op: 'add', at: [0.325 + 0.05 * r, -0.525, 0.925] });
      const t0 = performance.now();
      const s = await app.save();
      await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
      return { screen: performance.now() - t0, run: app.state.run.ms, status: s.status };
    }, r);
    if (t.status !== 200) throw new Error('save failed: ' + t.status);
    lat.push(t.screen);
    server.push(t.run);
  }
  // One frame drawn and read back: what the software renderer (SwiftShader, in CI) costs by itself.
  const draw = [];
  for (let r = 0; r < runs; ++r)
    draw.push(await page.evaluate(() => {
      const v = window.cellmap.app.view, gl = v.renderer.getContext(), t0 = performance.now();
      v.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      return performance.now() - t0;
    }));
  console.log(`voxel edit to screen on the demo cell: median ${median(lat).toFixed(0)} ms (graph re-run ${median(server).toFixed(0)} ms; ` +
    `one frame ${median(draw).toFixed(0)} ms) of ${runs}`);
} finally {
  await b.close();
  srv.stop();
}
