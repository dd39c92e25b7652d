// Frame to screen (a benchmark, not a test; docs/live.md): the demo walk replayed at the headset's 5 Hz into
// `cellmap live`, the page in headless chromium. For each state whose marks hold a newer frame, the time from that
// frame's arrival at the server (state.live.marked_arrival_unix_ms, the wall clock the page shares on this machine)
// to the page's next drawn frame after it loaded the marks. Usage: node bench_live.mjs CELL (a simulated cell).
import path from 'node:path';
import { spawn } from 'node:child_process';
import { browser, cellmap, open, workspace } from './harness.mjs';

const cell = path.resolve(process.argv[2] || process.env.CELLMAP_TEST_CELL);
function started(args, re) {
  const proc = spawn(cellmap, args, { stdio: ['ignore', 'pipe', 'pipe'], cwd: ws.dir });
  let text = '';
  return new Promise((resolve, reject) => {
    const seen = (d) => { text += d; const m = text.match(re); if (m) resolve({ proc, match: m }); };
    proc.stdout.on('data', seen);
    proc.stderr.on('data', seen);
    proc.on('exit', (code) => reject(new Error(`${args[0]} exited ${code}: ${text}`)));
  });
}
const ws = workspace();
const b = await browser();
const replay = await started(['replay', cell, '--port', '0', '--mesh-port', '0', '--rate', '5', '--linger', '1'], /long throw on 127\.0\.0\.1:(\d+)/);
const live = await started(['live', path.join(ws.graphs, 'cell_live.yaml'), '--hl2ss', `127.0.0.1:${replay.match[1]}`,
  '--set', 'reconnect_for=1', '--port', '0', '--out', ws.out, '-j', '2'], /cellmap live: (http:\/\/\S+)/);
const ed = await open(b, live.match[1]);
const samples = await ed.page.evaluate(() => new Promise((done) => {
  const app = window.cellmap.app, out = [], arrival = {};
  let shown = null;
  const tick = () => {
    const s = app.state, l = s?.live, v = s?.buffers?.marks?.version;
    if (v !== undefined && !(v in arrival)) arrival[v] = l.marked_arrival_unix_ms;
    const drawn = app.versions?.marks;
    if (drawn !== undefined && drawn !== shown) {
      shown = drawn;
      const t = arrival[drawn];
      if (t) requestAnimationFrame(() => out.push(Date.now() - t));
    }
    if (l?.ended && l.passes_ok === l.passes) return done(out);
    setTimeout(tick, 5);
  };
  tick();
}));
const q = (v, f) => { v = [...v].sort((x, y) => x - y); return v[Math.min(v.length - 1, Math.round(f * (v.length - 1)))]; };
const st = await ed.page.evaluate(() => window.cellmap.app.state.live);
console.log(`frame to screen over ${samples.length} mark updates drawn: median ${q(samples, 0.5).toFixed(0)} ms, p95 ${q(samples, 0.95).toFixed(0)} ms; ` +
  `frame to marks (server) median ${st.mark_ms_median.toFixed(0)} ms, p95 ${st.mark_ms_p95.toFixed(0)} ms; frame to pass median ` +
  `${st.latency_ms_median.toFixed(0)} ms, p95 ${st.latency_ms_p95.toFixed(0)} ms; ${st.passes} passes`);
await b.close();
live.proc.kill('SIGINT');
replay.proc.kill();
process.exit(0);
