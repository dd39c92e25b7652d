// Frame to screen (a benchmark, not a test; docs/live.md): the demo walk replayed at the headset's 5 Hz into
// `cellmap live`, the page in headless chromium. For each state whose marks hold a newer frame, the time from that
// frame's arrival at the server (state.live.marked_arrival_unix_ms, the wall clock the page shares on this machine)
// to the page's next drawn frame after it loaded the marks. Usage: CELLMAP_TEST_CELL=CELL node bench_live.mjs.
import { browser, live, open, workspace } from './harness.mjs';

const ws = workspace();
const b = await browser();
const srv = await live(ws, 'cell_live.yaml', { rate: 5, extra: ['-j', '2'] });
const ed = await open(b, srv.url);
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
await srv.stop();
process.exit(0);
