// Benchmark, not a test: (1) load time of the editor with a 2M-point map and 50k voxels (synthetic buffers
// handed to the real page by request interception), (2) edit-to-screen latency of a voxel edit on the demo cell
// through the real server, (3) the demo cell's first load and frames per second while the camera orbits, at
// 1280x800. Prints medians. Usage: CELLMAP_TEST_CELL=DIR node bench.mjs [RUNS] [edit|orbit] (edit: the edit
// latency only; orbit: the first load and the orbit only)
import http from 'node:http';
import { browser, serve, workspace } from './harness.mjs';

const runs = Number(process.argv[2] || 3);
const only = process.argv[3] || '';
const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
const frame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// A 2M-point room (floor and two walls of 4 x 4 m, 2.5 m high) as the server sends it: every 4th point, as
// `--max-map-points` 500000 decimates it; and 50k voxels rows (x y z size faces), larger first, all faces shown.
function synthetic(points, voxels, maxPoints = 500_000) {
  const step = Math.ceil(points / maxPoints), shown = Math.ceil(points / step);
  const map = new Float32Array(shown * 3);
  for (let i = 0; i < shown; ++i) {
    const k = i % 3, u = Math.random(), v = Math.random();
    map.set(k === 0 ? [u * 4 - 1.5, v * 4 - 2, 0] : k === 1 ? [2.5, u * 4 - 2, v * 2.5] : [u * 4 - 1.5, 2, v * 2.5], i * 3);
  }
  const vox = new Float32Array(voxels * 5);
  for (let i = 0; i < voxels; ++i) {
    const s = i < voxels / 3 ? 0.05 : 0.025;
    const c = () => (Math.floor((Math.random() * 2.6 - 1.3) / s) + 0.5) * s;
    vox.set([c(), c(), Math.abs(c()), s, 63], i * 5);
  }
  return { shown, map: Buffer.from(map.buffer), voxels: Buffer.from(vox.buffer) };
}

// The real server behind a front that answers /api/state and the two buffers with the synthetic cell.
function front(origin, state, data) {
  const server = http.createServer(async (req, res) => {
    const p = new URL(req.url, 'http://x').pathname;
    const send = (type, body) => { res.writeHead(200, { 'Content-Type': type, 'Cache-Control': 'no-store' }); res.end(body); };
    if (p === '/api/state') return send('application/json', JSON.stringify(state));
    if (p === '/api/buffer/map') return send('application/octet-stream', data.map);
    if (p === '/api/buffer/voxels') return send('application/octet-stream', data.voxels);
    if (p === '/api/events') { res.writeHead(200, { 'Content-Type': 'text/event-stream' }); return; }
    const r = await fetch(origin + req.url);
    send(r.headers.get('content-type') || 'application/octet-stream', Buffer.from(await r.arrayBuffer()));
  });
  return new Promise((ok) => server.listen(0, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${server.address().port}/` })));
}

// A new page on `url`, from the request to its first frame on screen.
async function loaded(browser, url, [width, height] = [1200, 760]) {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  const t0 = Date.now();
  await page.goto(url, { timeout: 300000 });
  await page.waitForFunction('window.cellmap && window.cellmap.ready', { timeout: 300000 });
  await frame(page);
  return { page, ms: Date.now() - t0 };
}

const ws = workspace();
const srv = await serve(ws);
const b = await browser();
try {
  if (!only) await loadTime();
  if (!only || only === 'edit') await editLatency();
  if (!only || only === 'orbit') await orbit();
} finally {
  await b.close();
  srv.stop();
}

async function loadTime() {
  const data = synthetic(2_000_000, 50_000);
  const real = await (await fetch(srv.origin + '/api/state')).json();
  const state = { ...real, map_points: 2_000_000, buffers: {
    map: { url: '/api/buffer/map?v=1', count: data.shown, stride: 3, version: 1, total: 2_000_000 },
    voxels: { url: '/api/buffer/voxels?v=2', count: 50_000, stride: 5, version: 2, total: 50_000 } } };
  const fr = await front(srv.origin, state, data);
  const loads = [];
  for (let r = 0; r < runs; ++r) {
    const { page, ms } = await loaded(b, fr.url);
    loads.push(ms);
    await page.close();
  }
  fr.server.close();
  console.log(`load, 2M points (${data.shown} shown) + 50k voxels: median ${median(loads)} ms of ${runs} (${loads.join(', ')})`);
}

async function editLatency() {
  const { page } = await loaded(b, srv.url);
  const lat = [], server = [], reply = [], load = [];
  for (let r = 0; r < runs; ++r) {
    const t = await page.evaluate(async (r) => {
      const app = window.cellmap.app;
      app.addEdit({ op: 'add', at: [0.325 + 0.05 * r, -0.525, 0.925] });
      const t0 = performance.now();
      const s = await app.save();
      await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
      const load = app.timings[app.timings.length - 1].ms;
      return { screen: performance.now() - t0, run: app.state.run.ms, reply: s.ms - load, load, status: s.status };
    }, r);
    if (t.status !== 200) throw new Error('save failed: ' + t.status);
    lat.push(t.screen);
    server.push(t.run);
    reply.push(t.reply);
    load.push(t.load);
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
  console.log(`voxel edit to screen on the demo cell: median ${median(lat).toFixed(0)} ms (graph re-run ${median(server).toFixed(0)} ms, ` +
    `save request to reply ${median(reply).toFixed(0)} ms, page update ${median(load).toFixed(0)} ms; ` +
    `one frame ${median(draw).toFixed(0)} ms) of ${runs}`);
}

// The demo cell's page at 1280x800 from the request to its first frame; then the camera dragged round (left
// button, a move every 16 ms for 4 s, as a hand does) while the page draws what it can: frames drawn per second
// of the drag. And one frame of each kind timed to the end of its drawing (readPixels waits for it): still (the
// whole picture) and moving (what is drawn while the camera moves).
async function orbit() {
  const big = await browser([1280, 800]);
  try {
    const loads = [], fps = [], still = [], moving = [];
    for (let r = 0; r < runs; ++r) {
      const { page, ms } = await loaded(big, srv.url, [1280, 800]);
      loads.push(ms);
      const c = await page.$eval('#viewport canvas', (el) => { const r = el.getBoundingClientRect(); return { x: r.left + r.width / 2, y: r.top + r.height / 2 }; });
      await page.mouse.move(c.x, c.y);
      await page.mouse.down();
      const f0 = await page.evaluate(() => window.cellmap.app.view.frames), s0 = Date.now();
      for (let i = 1; Date.now() - s0 < 4000; ++i) {
        await page.mouse.move(c.x + 250 * Math.sin(i / 40), c.y + 60 * Math.sin(i / 25));
        await new Promise((ok) => setTimeout(ok, 16));
      }
      const f1 = await page.evaluate(() => { const gl = window.cellmap.app.view.renderer.getContext(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4)); return window.cellmap.app.view.frames; });
      fps.push((f1 - f0) / ((Date.now() - s0) / 1000));
      await page.mouse.up();
      for (const [list, on] of [[moving, true], [still, false]])
        list.push(await page.evaluate((on) => {
          const v = window.cellmap.app.view, gl = v.renderer.getContext();
          v.applyMoving(on);
          const t = [];
          for (let k = 0; k < 5; ++k) {
            v.camera.position.applyAxisAngle(v.camera.up, 0.01);  // a new pose each time: nothing drawn before
            v.controls.update();
            const t0 = performance.now();
            v.render();
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
            t.push(performance.now() - t0);
          }
          return t.sort((a, b) => a - b)[2];
        }, on));
      await page.close();
    }
    console.log(`demo cell at 1280x800: first load median ${median(loads)} ms (${loads.join(', ')}); orbiting ${median(fps).toFixed(1)} frames/s ` +
      `(${fps.map((f) => f.toFixed(1)).join(', ')}); one frame moving ${median(moving).toFixed(0)} ms, still ${median(still).toFixed(0)} ms; of ${runs}`);
  } finally {
    await big.close();
  }
}
