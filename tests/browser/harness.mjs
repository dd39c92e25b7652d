// Starts `cellmap serve` on a copy of the repository's graphs (so the cell files it writes are the copy's) and
// drives Debian's chromium headless through puppeteer-core.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

export const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
export const cellmap = process.env.CELLMAP || path.join(root, 'build/bin/cellmap');
export const cell = process.env.CELLMAP_TEST_CELL;  // a simulated demo cell (run.sh makes one)
// Another page than the runner's own (CELLMAP_WEB=DIR: e.g. an older one, to see a test fail on it).
const web = process.env.CELLMAP_WEB ? ['--web', process.env.CELLMAP_WEB] : [];

// Every workspace is removed when the test file's process ends (each is a 41 MB copy with its outputs, and 32 of
// them a run had filled /tmp with 7 GB), unless a test failed: then they stay, and the path of each is printed.
const made = [];
process.on('exit', (code) => {
  for (const dir of made) {
    if (code === 0) fs.rmSync(dir, { recursive: true, force: true });
    else console.error(`kept for the failure: ${dir}`);
  }
});

// A fresh copy of graphs/ and an output folder; returns their paths.
export function workspace() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cellmap-editor-'));
  made.push(dir);
  fs.cpSync(path.join(root, 'graphs'), path.join(dir, 'graphs'), { recursive: true });
  return { dir, graphs: path.join(dir, 'graphs'), out: path.join(dir, 'out'),
    edits: path.join(dir, 'graphs/cells/demo_edits.yaml'), zones: path.join(dir, 'graphs/cells/demo_zones.yaml') };
}

// Runs the demo's raw-depth pipeline (or another graph of graphs/ that takes a `recording`) under `cellmap
// serve`; resolves once it prints its address.
export function serve(ws, host = '127.0.0.1', extra = [], graph = 'cell_raw_depth.yaml') {
  return serveGraph(path.join(ws.graphs, graph), ws.out,
    ['--set', `recording=${path.join(cell, 'recording')}`, '--host', host, ...extra]);
}

// `cellmap serve GRAPH` (a cell folder's cell.yaml, as new-cell writes it) on 127.0.0.1.
export function serveGraph(graph, out, extra = []) {
  const args = ['-q', 'serve', graph, '--out', out, '--port', '0', '--max-map-points', '300000', ...web, ...extra];
  const proc = spawn(cellmap, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let text = '', err = '';
  proc.stderr.on('data', (d) => { err += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => { proc.kill(); reject(new Error('serve did not start in 180 s: ' + err)); }, 180000);
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error(`serve exited ${code}: ${err}`)); });
    proc.stdout.on('data', (d) => {
      text += d;
      const url = text.match(/cellmap serve: (http:\/\/\S+)/);
      if (url && text.includes('writes:')) {
        clearTimeout(timer);
        proc.removeAllListeners('exit');
        const token = (text.match(/token: (\w+)/) || [])[1];
        resolve({ proc, url: url[1], origin: new URL(url[1]).origin, token, stop: () => proc.kill('SIGINT') });
      }
    });
  });
}

// `cellmap replay` of a simulated cell on a free port at `rate` frames a second, and `cellmap live GRAPH` (a graph
// of ws.graphs, or a path) mapping it with the page served; resolves once the page's address is printed. stop()
// ends both.
export function live(ws, graph, { rate = 5, period = 1, extra = [] } = {}) {
  // Both in the workspace (what they write stays there), every port a free one.
  const replay = spawn(cellmap, ['replay', cell, '--port', '0', '--mesh-port', '0', '--rate', String(rate), '--linger', '1'],
    { stdio: ['ignore', 'ignore', 'pipe'], cwd: ws.dir });
  let rlog = '';
  replay.stderr.on('data', (d) => { rlog += d; });
  const started = (proc, pattern, what) => new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`${what} did not start in 180 s: ${text}`)), 180000);
    const take = (d) => {
      text += d;
      const m = text.match(pattern);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    };
    proc.stdout?.on('data', take);
    proc.stderr?.on('data', take);
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error(`${what} exited ${code}: ${text}`)); });
  });
  return started(replay, /long throw on 127\.0\.0\.1:(\d+)/, 'replay').then((port) => {
    const args = ['-q', 'live', path.isAbsolute(graph) ? graph : path.join(ws.graphs, graph), '--hl2ss', `127.0.0.1:${port}`,
      '--period', String(period), '--set', 'reconnect_for=1', '--out', ws.out, '--port', '0', '--max-map-points', '300000', ...web, ...extra];
    const proc = spawn(cellmap, args, { stdio: ['ignore', 'pipe', 'pipe'], cwd: ws.dir });
    return started(proc, /cellmap live: (http:\/\/\S+)/, 'live').then((url) => {
      proc.removeAllListeners('exit');
      replay.removeAllListeners('exit');
      // SIGINT ends the page; a live run that does not end in 10 s after it is killed, so a test cannot hang on it.
      const end = (p) => new Promise((resolve) => {
        if (p.exitCode !== null || p.signalCode !== null) return resolve();
        const timer = setTimeout(() => { p.kill('SIGKILL'); }, 10000);
        p.on('exit', () => { clearTimeout(timer); resolve(); });
        p.kill('SIGINT');
      });
      return { url, stop: () => Promise.all([end(proc), end(replay)]) };
    }, (e) => { replay.kill('SIGINT'); throw new Error(e.message + ' | replay: ' + rlog); });
  });
}

export async function browser(size = [1200, 760]) {
  return puppeteer.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', `--window-size=${size[0]},${size[1]}`] });
}

// A page on the editor, ready; `errors` collects console errors and uncaught exceptions. `before(page)` runs
// before the page loads (e.g. to give it browser APIs through evaluateOnNewDocument).
export async function open(b, url, before = null, size = [1200, 760]) {
  const page = await b.newPage();
  if (before) await before(page);
  await page.setViewport({ width: size[0], height: size[1] });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url, { timeout: 120000 });
  await page.waitForFunction('window.cellmap && window.cellmap.ready', { timeout: 120000 });
  return { page, errors };
}

// RGBA pixels of the WebGL canvas around a page point (the renderer keeps its drawing buffer).
export async function pixels(page, x, y, r = 4) {
  return (await pixelsAt(page, [{ x, y }], r))[0];
}

// The WebGL canvas's pixels, read in the page (window.cellmapTestRead). A canvas with no opaque pixel is no frame:
// a resize cleared it after the test's render (a page brought to the front lays out again; 1 run in 4 read
// 0 of 202 robot points, all RGBA 0, and a second read a moment later all 202), so it is drawn again and read in
// the same task, before anything can clear it.
async function installRead(page) {
  await page.evaluate(() => {
    if (window.cellmapTestRead) return;
    window.cellmapTestRead = () => {
      const gl = document.querySelector('#viewport canvas');
      const read = () => {
        const c = document.createElement('canvas');
        c.width = gl.width; c.height = gl.height;
        const ctx = c.getContext('2d');
        ctx.drawImage(gl, 0, 0);
        return { d: ctx.getImageData(0, 0, c.width, c.height).data, width: c.width, height: c.height };
      };
      let out = read();
      let opaque = false;
      for (let i = 3; i < out.d.length && !opaque; i += 4 * 97) opaque = out.d[i] > 0;
      if (!opaque) {
        window.cellmap.app.view.render();
        out = read();
      }
      return out;
    };
  });
}

// The pixels around many page points from one read of the canvas: [[RGBA...], ...] as pixels() gives each.
export async function pixelsAt(page, points, r = 0) {
  await installRead(page);
  return page.evaluate((points, r) => {
    const gl = document.querySelector('#viewport canvas');
    const rect = gl.getBoundingClientRect();
    const { d, width, height } = window.cellmapTestRead();
    const c = { width, height }, sx = gl.width / rect.width;
    return points.map(({ x, y }) => {
      const px = Math.round((x - rect.left) * sx), py = Math.round((y - rect.top) * sx), out = [];
      for (let v = py - r; v <= py + r; ++v)
        for (let u = px - r; u <= px + r; ++u) {
          const i = (Math.min(c.height - 1, Math.max(0, v)) * c.width + Math.min(c.width - 1, Math.max(0, u))) * 4;
          out.push(d[i], d[i + 1], d[i + 2], d[i + 3]);
        }
      return out;
    });
  }, points, r);
}

// Every pixel of the canvas, subsampled: the share that is not the background.
export async function coverage(page) {
  await installRead(page);
  return page.evaluate(() => {
    const { d } = window.cellmapTestRead();
    let other = 0, n = 0;
    for (let i = 0; i < d.length; i += 4 * 7) {
      ++n;
      if (Math.abs(d[i] - 0x1b) + Math.abs(d[i + 1] - 0x1e) + Math.abs(d[i + 2] - 0x23) > 30) ++other;
    }
    return other / n;
  });
}

// Occupied leaves of an OctoMap file, read by OctoMap's own bt2vrml: [{x, y, z, size}].
export async function occupiedLeaves(bt) {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'cellmap-bt-'));
  const copy = path.join(tmp, 'map.bt');
  fs.copyFileSync(bt, copy);
  await new Promise((resolve, reject) => {
    const p = spawn('bt2vrml', [copy], { stdio: 'ignore' });
    p.on('exit', (c) => (c === 0 ? resolve() : reject(new Error('bt2vrml failed'))));
  });
  const wrl = fs.readFileSync(copy + '.wrl', 'utf8');
  fs.rmSync(tmp, { recursive: true });
  const out = [];
  for (const m of wrl.matchAll(/translation (\S+) (\S+) (\S+)\s+children \[ Shape \{ geometry Box \{ size (\S+)/g))
    out.push({ x: +m[1], y: +m[2], z: +m[3], size: +m[4] });
  return out;
}

export const occupiedAt = (leaves, [x, y, z]) =>
  leaves.some((l) => Math.abs(l.x - x) <= l.size / 2 && Math.abs(l.y - y) <= l.size / 2 && Math.abs(l.z - z) <= l.size / 2);
