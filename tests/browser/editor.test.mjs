// The cell editor in a real browser (Debian's chromium, headless, WebGL through SwiftShader) on the demo cell:
// what it shows, and that what it saves is what the graph reads and writes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browser, coverage, occupiedAt, occupiedLeaves, open, pixels, serve, workspace } from './harness.mjs';

const until = async (page, fn, ms = 60000, ...args) => page.waitForFunction(fn, { timeout: ms }, ...args);
// The voxels' orange, lit or on a face turned from the light (130,89,47 on the demo cuboid's shaded side): red well
// above blue, green between. The map's points are grey-blue, the grid and the background grey.
const warm = (d) => {
  for (let i = 0; i < d.length; i += 4) if (d[i] > 100 && d[i] - d[i + 2] > 60 && d[i + 1] < d[i] && d[i + 1] > d[i + 2]) return true;
  return false;
};

let ws, srv, b, ed, initial;

before(async () => {
  ws = workspace();
  srv = await serve(ws);
  b = await browser();
  ed = await open(b, srv.url);
  initial = {
    scene: fs.readFileSync(path.join(ws.out, 'zones.scene'), 'utf8'),
    zones: await ed.page.evaluate(() => window.cellmap.app.state.files.zones.doc),
  };
});

after(async () => {
  await b?.close();
  srv?.stop();
});

// A page in a background tab gets no animation frames, which puppeteer's clicks and waits need.
async function save(page) {
  await page.bringToFront();
  await page.evaluate(() => { window.cellmap.app.lastSave = null; });
  await page.click('#save');
  await until(page, () => window.cellmap.app.lastSave);
  return page.evaluate(() => window.cellmap.app.lastSave);
}

test('1: the page loads without a console error and shows the voxels where the cuboid is', async () => {
  const { page, errors } = ed;
  await page.click('#show-zones');  // the translucent zones tint what is behind them
  await page.evaluate(() => window.cellmap.app.view.render());
  assert.deepEqual(errors, []);
  const drawn = await coverage(page);
  assert.ok(drawn > 0.3, `only ${(drawn * 100).toFixed(0)}% of the canvas is drawn`);
  // The cuboid (20x20x30 cm) stands on the table at x 0.5, y 0.25, z 0.75-1.05 in the robot base frame.
  const at = await page.evaluate(() => window.cellmap.project(0.5, 0.25, 0.9));
  assert.ok(warm(await pixels(page, at.x, at.y)), 'no voxel-coloured pixel where the cuboid is');
  const above = await page.evaluate(() => window.cellmap.project(0.5, 0.25, 1.5));
  assert.ok(!warm(await pixels(page, above.x, above.y, 2)), 'voxel colour in the free space above the cuboid');
  await page.click('#show-zones');
  // Every tool is on screen without scrolling the toolbar (at this 1200 px window the layer switches once
  // pushed it wider than the window; they are in the side panel now).
  const bar = await page.$eval('#toolbar', (t) => ({ scroll: t.scrollWidth, width: t.clientWidth }));
  assert.ok(bar.scroll <= bar.width, `the toolbar is ${bar.scroll} px wide in ${bar.width} px`);
});

const cellCentre = [0.325, -0.475, 0.925];  // a free 5 cm cell beside the table, at table height

test('2: a voxel added by clicking a free cell is in the saved edits file and occupied in the new workspace.bt', async () => {
  const { page } = ed;
  assert.ok(!occupiedAt(await occupiedLeaves(path.join(ws.out, 'workspace.bt')), cellCentre), 'the cell is not free to start with');
  await page.click('[data-tool=add]');
  await page.$eval('#plane-z', (el) => { el.value = '0.9'; });
  const at = await page.evaluate(() => window.cellmap.project(0.325, -0.475, 0.9));
  await page.mouse.click(at.x, at.y);
  const edits = await page.evaluate(() => window.cellmap.app.model.edits.edits);
  assert.deepEqual(edits[edits.length - 1], { op: 'add', at: cellCentre });
  const r = await save(page);
  assert.equal(r.status, 200, r.error);
  assert.match(fs.readFileSync(ws.edits, 'utf8'), /\{op: add, at: \[0\.325, -0\.475, 0\.925\]\}/);
  assert.ok(occupiedAt(await occupiedLeaves(path.join(ws.out, 'workspace.bt')), cellCentre), 'not occupied after the re-run');
  // The frame after the save redrew only the screen around the voxels it changed, and it is what a whole frame
  // of the new state shows.
  const frame = await page.evaluate(async () => {
    const v = window.cellmap.app.view;
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    const grab = () => {
      const gl = v.renderer.domElement, c = document.createElement('canvas');
      c.width = gl.width; c.height = gl.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(gl, 0, 0);
      return ctx.getImageData(0, 0, c.width, c.height).data;
    };
    const rect = v.lastRect, partial = grab();
    v.render();
    const whole = grab();
    let differ = 0;
    for (let i = 0; i < whole.length; i += 4) if ([0, 1, 2].some((k) => Math.abs(whole[i + k] - partial[i + k]) > 2)) ++differ;
    return { rect, differ, pixels: whole.length / 4 };
  });
  assert.ok(frame.rect && frame.rect[2] * frame.rect[3] < frame.pixels / 10, `the save redrew ${JSON.stringify(frame.rect)}`);
  assert.equal(frame.differ, 0, 'the partly redrawn frame differs from a whole one');
  await page.click('[data-tool=orbit]');
});

test('3: a zone moved in the panel is saved to the zone file, and the re-run writes it to zones.yaml and zones.scene', async () => {
  const { page } = ed;
  await page.click('.zone-item[data-zone=walkway]');
  await page.$eval('#zone-px', (el) => { el.value = '-1.1'; el.dispatchEvent(new Event('change')); });
  const r = await save(page);
  assert.equal(r.status, 200, r.error);
  assert.match(fs.readFileSync(ws.zones, 'utf8'), /name: walkway, kind: keep_out, shape: box, position: \[-1\.1, -1\.3, 1(\.0)?\]/);
  assert.match(fs.readFileSync(path.join(ws.out, 'zones.yaml'), 'utf8'), /"walkway"[\s\S]*?position: \[-1\.1, -1\.3, 1\]/);
  assert.match(fs.readFileSync(path.join(ws.out, 'zones.scene'), 'utf8'), /\* walkway\n-1\.1 -1\.3 1\n/);
});

test('4: undo, then a second save, restores the zone file and zones.scene', async () => {
  const { page } = ed;
  await page.click('#viewport canvas', { offset: { x: 5, y: 5 } });  // keys go to the page, not an input
  await page.keyboard.down('Control');
  await page.keyboard.press('z');
  await page.keyboard.up('Control');
  assert.equal(await page.evaluate(() => window.cellmap.app.zone('walkway').position[0]), -0.9);
  const r = await save(page);
  assert.equal(r.status, 200, r.error);
  assert.deepEqual(await page.evaluate(() => window.cellmap.app.state.files.zones.doc), initial.zones);
  assert.equal(fs.readFileSync(path.join(ws.out, 'zones.scene'), 'utf8'), initial.scene);
  // The voxel added in test 2 is still in the edits file: undo went back one step only.
  assert.match(fs.readFileSync(ws.edits, 'utf8'), /0\.325, -0\.475, 0\.925/);
});

test('6: a save from a stale page is refused (409), loses no edit, and the stale page reloads', async () => {
  const stale = await open(b, srv.url + '?padding=0');  // at the current revision; light to render
  // An unsaved edit on it (a clean page would just follow the other's save, pushed to it).
  await stale.page.evaluate(() => window.cellmap.app.addEdit({ op: 'add', at: [0.425, -0.475, 0.925] }));
  const { page } = ed;
  await page.bringToFront();
  await page.click('[data-tool=add]');
  const at = await page.evaluate(() => window.cellmap.project(0.375, -0.475, 0.9));
  await page.mouse.click(at.x, at.y);
  assert.equal((await save(page)).status, 200);
  const saved = fs.readFileSync(ws.edits, 'utf8');
  assert.match(saved, /0\.375, -0\.475, 0\.925/);
  // The stale page saves its voxel on top of a revision that is gone.
  const nav = stale.page.waitForNavigation({ timeout: 20000 });
  const r = await save(stale.page);
  assert.equal(r.status, 409);
  assert.equal(fs.readFileSync(ws.edits, 'utf8'), saved);
  await nav;
  await stale.page.bringToFront();
  await until(stale.page, () => window.cellmap && window.cellmap.ready);
  assert.equal(await stale.page.evaluate(() => window.cellmap.app.state.revision), await page.evaluate(() => window.cellmap.app.state.revision));
  // Two saves sent at once from the same revision: one is written, the other refused.
  const rev = await page.evaluate(() => window.cellmap.app.state.revision);
  const doc = await page.evaluate(() => window.cellmap.app.state.files.edits.doc);
  const post = (x) => fetch(srv.origin + '/api/save', { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ revision: rev, edits: { ...doc, edits: [...doc.edits, { op: 'add', at: [x, -0.475, 0.925] }] } }) });
  const codes = (await Promise.all([post(0.475), post(0.525)])).map((x) => x.status).sort();
  assert.deepEqual(codes, [200, 409]);
  const text = fs.readFileSync(ws.edits, 'utf8');
  assert.ok(text.includes('0.475, -0.475') !== text.includes('0.525, -0.475'), 'exactly one of the two edits is written');
  // The browser logs the refused request itself; nothing else may go wrong.
  assert.deepEqual(stale.errors.filter((e) => !/status of 409/.test(e)), []);
  await stale.page.close();
});

test('5: on a non-loopback host a write without the token is refused (403) and writes nothing', async () => {
  // 127.0.0.2 is not one of 127.0.0.1, ::1, localhost, so it needs the token; the traffic stays on loopback.
  const ws2 = workspace();
  const s2 = await serve(ws2, '127.0.0.2');
  try {
    assert.match(s2.token ?? '', /^[0-9a-f]{32}$/);
    const before = fs.readFileSync(ws2.edits, 'utf8');
    const state = await (await fetch(s2.origin + '/api/state')).json();
    const body = JSON.stringify({ revision: state.revision, edits: { frame: 'base_link', edits: [] } });
    const headers = { 'Content-Type': 'application/json' };
    for (const token of [undefined, 'f'.repeat(32)]) {
      const r = await fetch(s2.origin + '/api/save', { method: 'POST', headers: token ? { ...headers, 'X-Cellmap-Token': token } : headers, body });
      assert.equal(r.status, 403);
    }
    assert.equal(fs.readFileSync(ws2.edits, 'utf8'), before);
    const big = await fetch(s2.origin + '/api/save', { method: 'POST', headers: { ...headers, 'X-Cellmap-Token': s2.token }, body: 'x'.repeat(5 << 20) });
    assert.equal(big.status, 413);
    const ok = await fetch(s2.origin + '/api/save', { method: 'POST', headers: { ...headers, 'X-Cellmap-Token': s2.token }, body });
    assert.equal(ok.status, 200);
    const written = fs.readFileSync(ws2.edits, 'utf8');
    assert.match(written, /^frame: base_link\nedits: \[\]$/m);
    assert.doesNotMatch(written, /op:/);
  } finally {
    s2.stop();
  }
});

test('7: on loopback, a request naming another host (DNS rebinding) is 403, and a write that is not JSON is 415', async () => {
  const { request } = await import('node:http');
  const u = new URL(srv.origin);
  const send = (method, path, headers, body) => new Promise((resolve, reject) => {
    const q = request({ host: u.hostname, port: u.port, method, path, headers }, (r) => { r.resume(); resolve(r.statusCode); });
    q.on('error', reject);
    q.end(body);
  });
  const before = fs.readFileSync(ws.edits, 'utf8');
  assert.equal(await send('GET', '/api/state', { Host: `attacker.example:${u.port}` }), 403);
  assert.equal(await send('POST', '/api/save', { Host: `attacker.example:${u.port}`, 'Content-Type': 'application/json' }, '{"revision": 1}'), 403);
  assert.equal(await send('POST', '/api/save', { Host: u.host, 'Content-Type': 'text/plain' }, '{"revision": 1}'), 415);
  assert.equal(await send('GET', '/api/state', { Host: u.host }), 200);
  assert.equal(fs.readFileSync(ws.edits, 'utf8'), before);
});

test('8: "Enter AR" appears only where navigator.xr offers immersive-ar', async () => {
  // The browser's WebXR API as a headset's browser (HoloLens 2 Edge) answers it, and as a desktop one does.
  const xr = (modes) => (page) => page.evaluateOnNewDocument((modes) => {
    Object.defineProperty(navigator, 'xr', { configurable: true,
      value: { isSessionSupported: async (mode) => modes.includes(mode), requestSession: async () => { throw new Error('no device'); } } });
  }, modes);
  const shown = async (before) => {
    const p = await open(b, srv.url + '?padding=0', before);
    await p.page.waitForFunction(() => window.cellmap.arChecked, { timeout: 20000 });
    const visible = await p.page.$eval('#enter-ar', (el) => !el.hidden && el.offsetWidth > 0);
    assert.deepEqual(p.errors, []);
    await p.page.close();
    return visible;
  };
  assert.equal(await shown(xr(['immersive-ar', 'inline'])), true);
  assert.equal(await shown(xr(['immersive-vr', 'inline'])), false);
  assert.equal(await shown(null), false);  // headless chromium's own navigator.xr has no AR device
});

test('9: a prism zone\'s polygon and height edited in the panel reach the zone file and zones.yaml; a concave one is refused', async () => {
  const { page } = ed;
  await page.bringToFront();
  const setPrism = async (poly, zmax) => {
    // The list is rebuilt when a save's re-run comes back: find and click the item in one step in the page, so
    // puppeteer never holds an element the rebuild has detached.
    await page.waitForSelector('.zone-item[data-zone=cell_area]');
    await page.$eval('.zone-item[data-zone=cell_area]', (el) => el.click());
    await page.$eval('#zone-polygon', (el, v) => { el.value = v; el.dispatchEvent(new Event('change')); }, poly);
    if (zmax !== undefined) await page.$eval('#zone-zmax', (el, v) => { el.value = v; el.dispatchEvent(new Event('change')); }, zmax);
  };
  await setPrism('-0.6 -1; 1.8 -1; 1.8 1; -0.6 1', '2.2');
  assert.deepEqual(await page.evaluate(() => window.cellmap.app.zone('cell_area').polygon), [[-0.6, -1], [1.8, -1], [1.8, 1], [-0.6, 1]]);
  const r = await save(page);
  assert.equal(r.status, 200, r.error);
  assert.match(fs.readFileSync(ws.zones, 'utf8'), /name: cell_area, kind: monitoring, shape: prism, polygon: \[\[-0\.6, -1\], \[1\.8, -1\], \[1\.8, 1\], \[-0\.6, 1\]\], z_min: 0(\.0)?, z_max: 2\.2/);
  assert.match(fs.readFileSync(path.join(ws.out, 'zones.yaml'), 'utf8'), /"cell_area"[\s\S]*?1\.8[\s\S]*?2\.2/);
  const saved = fs.readFileSync(ws.zones, 'utf8');
  await setPrism('-0.6 -1; 1.8 -1; 0.5 0; 1.8 1; -0.6 1');  // a notch: not convex
  const bad = await save(page);
  assert.equal(bad.status, 422);
  assert.match(bad.error, /cell_area|convex/);
  assert.equal(fs.readFileSync(ws.zones, 'utf8'), saved);
});

test('10: on a ray-cast cell, free and unknown space are layers, off by default, that show where the map says', async () => {
  // The marked demo cell knows no free space: no such layers.
  assert.deepEqual(await ed.page.$$eval('#toggles label.space', (ls) => ls.map((l) => l.hidden)), [true, true]);
  const ws3 = workspace();
  const s3 = await serve(ws3, '127.0.0.1', [], 'cell_raw_depth_raycast.yaml');
  try {
    const { page, errors } = await open(b, s3.url + '?zones=0');
    assert.deepEqual(await page.$$eval('#toggles label.space', (ls) => ls.map((l) => l.hidden)), [false, false]);
    assert.deepEqual(await page.$$eval('#toggles label.space input', (ls) => ls.map((l) => l.checked)), [false, false]);
    const occupied = await occupiedLeaves(path.join(ws3.out, 'workspace.bt'));
    for (const name of ['free', 'unknown']) {
      // Cells of the layer's buffer that are in view; none of them may be occupied in the written workspace.bt.
      const cells = await page.evaluate(async (name) => {
        const b = window.cellmap.app.state.buffers[name];
        const a = new Float32Array(await (await fetch(b.url)).arrayBuffer());
        const r = document.querySelector('#viewport canvas').getBoundingClientRect(), out = [];
        for (let i = 0; i < a.length && out.length < 60; i += 3 * 97) {
          const p = window.cellmap.project(a[i], a[i + 1], a[i + 2]);
          if (p.x > r.left + 8 && p.x < r.right - 8 && p.y > r.top + 8 && p.y < r.bottom - 8) out.push({ at: [a[i], a[i + 1], a[i + 2]], ...p });
        }
        return { total: b.total, cells: out };
      }, name);
      assert.ok(cells.total > 1000, `${name}: only ${cells.total} cells`);
      assert.ok(cells.cells.length >= 20, `${name}: only ${cells.cells.length} sampled cells in view`);
      assert.ok(!cells.cells.some((c) => occupiedAt(occupied, c.at)), `${name}: a cell is occupied in workspace.bt`);
      const look = async () => { await page.evaluate(() => window.cellmap.app.view.render()); return Promise.all(cells.cells.map((c) => pixels(page, c.x, c.y, 1))); };
      const off = await look();
      await page.click('#show-' + name);
      await until(page, (name) => window.cellmap.app.layers.space[name]?.visible, 60000, name);
      const on = await look();
      const changed = on.filter((px, i) => px.some((v, k) => Math.abs(v - off[i][k]) > 12)).length;
      assert.ok(changed >= cells.cells.length / 4, `${name}: pixels changed at ${changed} of ${cells.cells.length} cells`);
      await page.click('#show-' + name);
      assert.deepEqual(await look(), off, `${name}: hiding the layer does not restore the picture`);
    }
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    s3.stop();
  }
});
