// The cell editor in a real browser (Debian's chromium, headless, WebGL through SwiftShader) on the demo cell:
// what it shows, and that what it saves is what the graph reads and writes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { browser, cellmap, coverage, live, occupiedAt, occupiedLeaves, open, pixels, pixelsAt, serve, workspace } from './harness.mjs';

const until = async (page, fn, ms = 60000, ...args) => page.waitForFunction(fn, { timeout: ms }, ...args);
// The voxels' orange, lit or on a face turned from the light (130,89,47 on the demo cuboid's shaded side): red well
// above blue, green between. The map's points are grey-blue, the grid and the background grey.
const warm = (d) => {
  for (let i = 0; i < d.length; i += 4) if (d[i] > 100 && d[i] - d[i + 2] > 60 && d[i + 1] < d[i] && d[i + 1] > d[i + 2]) return true;
  return false;
};

// The registered robot's magenta, solid or faint over whatever is behind it; not the seed's cyan, the voxels'
// orange, the map's blue-grey or the zones.
const robotish = (d) => {
  for (let i = 0; i < d.length; i += 4) if (d[i] > 100 && d[i + 2] > d[i + 1] + 30 && d[i] > d[i + 1] + 40) return true;
  return false;
};

// Whether the cuboid on the table (x 0.5, y 0.25, z 0.75-1.05) shows voxel-coloured in a fresh frame.
async function cuboidInView(page, r = 3) {
  await page.evaluate(() => window.cellmap.app.view.render());
  const at = await page.evaluate(() => window.cellmap.project(0.5, 0.25, 0.9));
  return warm(await pixels(page, at.x, at.y, r));
}

let ws, srv, b, ed, initial;

before(async () => {
  ws = workspace();
  srv = await serve(ws);
  b = await browser();
  ed = await open(b, srv.url);
  initial = {
    edits: fs.readFileSync(ws.edits, 'utf8'),
    zonesText: fs.readFileSync(ws.zones, 'utf8'),
    scene: fs.readFileSync(path.join(ws.out, 'zones.scene'), 'utf8'),
    zones: await ed.page.evaluate(() => window.cellmap.app.state.files.zones.doc),
  };
});

after(async () => {
  await b?.close();
  srv?.stop();
});

// A page in a background tab gets no animation frames, which puppeteer's clicks and waits need. Every text the
// banner shows meanwhile is kept: a save of this page's own never says another page saved.
async function save(page, ms = 60000) {
  await page.bringToFront();
  await page.evaluate(() => {
    window.cellmap.app.lastSave = null;
    window.banners = [];
    const el = document.getElementById('banner');
    window.bannerWatch?.disconnect();
    window.bannerWatch = new MutationObserver(() => window.banners.push(el.textContent));
    window.bannerWatch.observe(el, { childList: true, characterData: true, subtree: true });
  });
  await page.click('#save');
  await until(page, () => window.cellmap.app.lastSave, ms);
  await page.evaluate(() => new Promise((ok) => setTimeout(ok, 300)));  // a pushed state arrives around the reply
  return page.evaluate(() => ({ ...window.cellmap.app.lastSave, banners: window.banners }));
}
const ownSave = (r) => assert.ok(!r.banners.some((t) => /another page/.test(t)), `the page's own save said: ${r.banners.join(' | ')}`);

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

test('22: the picture in docs/editor.md: the robot over the voxels', async () => {
  // CELLMAP_EDITOR_PNG=docs/editor.png writes the repository's picture.
  const out = process.env.CELLMAP_EDITOR_PNG || path.join(os.tmpdir(), 'cellmap-editor.png');
  const { page } = ed;
  await page.bringToFront();
  await page.setViewport({ width: 1400, height: 820 });
  await page.click('.zone-item[data-zone=operator_station]');
  const camera = await page.evaluate(() => {
    const v = window.cellmap.app.view, was = { position: v.camera.position.toArray(), target: v.controls.target.toArray() };
    v.camera.position.set(2.6, -2.3, 2.1);
    v.controls.target.set(0.45, 0.05, 0.55);
    v.controls.update();
    v.render();
    return was;
  });
  await page.screenshot({ path: out });
  assert.ok(fs.statSync(out).size > 50000);
  await page.evaluate(({ position, target }) => {
    const app = window.cellmap.app;
    app.selectZone(null);
    app.view.camera.position.set(...position);
    app.view.controls.target.set(...target);
    app.view.controls.update();
  }, camera);
  await page.setViewport({ width: 1200, height: 760 });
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
  ownSave(r);
  // The file keeps the user's comments and lines: the new edit is one line after the last one.
  assert.equal(fs.readFileSync(ws.edits, 'utf8'), initial.edits + '  - {op: add, at: [0.325, -0.475, 0.925]}\n');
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
  ownSave(r);
  // Only the walkway's entry is rewritten (one line in place of its five); the rest of the file, comments too,
  // is as it was.
  const walkway = initial.zonesText.match(/  - name: walkway\n(    .*\n)*/)[0];
  assert.equal(fs.readFileSync(ws.zones, 'utf8'), initial.zonesText.replace(walkway,
    '  - {name: walkway, kind: keep_out, shape: box, position: [-1.1, -1.3, 1], size: [1.2, 0.6, 2]}\n'));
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

test('11: a save the server does not answer ends with a message, Save usable again and the change kept', async () => {
  const { page } = ed;
  await page.bringToFront();
  await page.setRequestInterception(true);
  const gone = (req) => (req.url().endsWith('/api/save') ? req.abort('connectionrefused') : req.continue());
  page.on('request', gone);
  try {
    await page.evaluate(() => window.cellmap.app.addEdit({ op: 'add', at: [0.475, -0.575, 0.925] }));
    const r = await save(page, 15000);
    assert.equal(r.status, 0);
    const after = await page.evaluate(() => ({ banner: document.getElementById('banner').textContent, disabled: document.getElementById('save').disabled,
      dirty: window.cellmap.app.dirty() }));
    assert.match(after.banner, /did not answer/);
    assert.deepEqual([after.disabled, after.dirty], [false, true]);
  } finally {
    page.off('request', gone);
    await page.setRequestInterception(false);
    await page.evaluate(() => { window.cellmap.app.undo(); document.getElementById('banner').hidden = true; });
  }
});

test('12: a zone renamed in the panel stays selected', async () => {
  const { page } = ed;
  await page.$eval('.zone-item[data-zone=walkway]', (el) => el.click());
  await page.$eval('#zone-name', (el) => { el.value = 'walkway_2'; el.dispatchEvent(new Event('change')); });
  try {
    assert.equal(await page.evaluate(() => window.cellmap.app.selected), 'walkway_2');
    assert.equal(await page.$eval('#zone-name', (el) => el.value), 'walkway_2');
  } finally {
    await page.evaluate(() => { window.cellmap.app.undo(); window.cellmap.app.selectZone(null); });
  }
});

test('23: a zone size of 0 or below is refused, not clamped', async () => {
  const { page } = ed;
  const size = await page.evaluate(() => window.cellmap.app.zone('walkway').size);
  await page.$eval('.zone-item[data-zone=walkway]', (el) => el.click());
  for (const bad of ['-0.3', '0']) {
    await page.$eval('#zone-sx', (el, v) => { el.value = v; el.dispatchEvent(new Event('change')); }, bad);
    assert.deepEqual(await page.evaluate(() => window.cellmap.app.zone('walkway').size), size);
    assert.equal(await page.$eval('#zone-sx', (el) => Number(el.value)), size[0]);
    assert.match(await page.$eval('#readout', (el) => el.textContent), /size x must be a number above 0/);
  }
  assert.equal(await page.evaluate(() => window.cellmap.app.dirty()), false);
  await page.evaluate(() => window.cellmap.app.selectZone(null));
});

test('13: keys still choose tools after a click on a layer checkbox', async () => {
  const { page } = ed;
  await page.click('#show-padding');
  await page.click('#show-padding');
  await page.keyboard.press('m');
  assert.equal(await page.evaluate(() => window.cellmap.app.tools.tool), 'measure');
  await page.keyboard.press('o');
  assert.equal(await page.evaluate(() => window.cellmap.app.tools.tool), 'orbit');
});

test('26: the toolbar and the keys are made from the one table of tools', async () => {
  const { page } = ed;
  await page.bringToFront();
  const { tools, buttons } = await page.evaluate(async () => {
    const { TOOLS } = await import('/js/tools.js');
    return { tools: TOOLS.map((t) => ({ name: t.name, label: t.label, key: t.key })),
      buttons: [...document.querySelectorAll('#tools button')].map((b) => ({ name: b.dataset.tool, label: b.textContent })) };
  });
  assert.deepEqual(buttons, tools.map(({ name, label }) => ({ name, label })));
  assert.equal(new Set(tools.map((t) => t.key)).size, tools.length, 'two tools share a key');
  try {
    for (const t of [...tools].reverse()) {
      await page.keyboard.press(t.key);
      assert.equal(await page.evaluate(() => window.cellmap.app.tools.tool), t.name, `key ${t.key}`);
      assert.equal(await page.$eval('#tools button.active', (b) => b.dataset.tool), t.name);
    }
  } finally {
    await page.click('[data-tool=orbit]');
  }
});

test('14: a number field shows the whole of a value like 0.009 or -0.125', async () => {
  const { page } = ed;
  const was = await page.$eval('#plane-z', (el) => el.value);
  for (const v of ['0.009', '-0.125', '1.275']) {
    const fits = await page.$eval('#plane-z', (el, v) => { el.value = v; return el.scrollWidth <= el.clientWidth; }, v);
    assert.ok(fits, `the z field cuts ${v} short`);
  }
  await page.$eval('#plane-z', (el, v) => { el.value = v; }, was);
});

test('15: "− Voxel" with the padding shown removes the voxel under it, through its padding', async () => {
  const { page } = ed;
  // A voxel of the map whose padding is what a click on it meets first.
  const hit = await page.evaluate(() => {
    const app = window.cellmap.app, rows = app.layers.voxelData, leaf = app.leaf();
    const r = document.querySelector('#viewport canvas').getBoundingClientRect();
    for (let i = 0; i < rows.length; i += 5) {
      if (rows[i + 3] < leaf * 0.99) continue;
      const p = window.cellmap.project(rows[i], rows[i + 1], rows[i + 2]);
      if (p.x < r.left + 5 || p.x > r.right - 5 || p.y < r.top + 5 || p.y > r.bottom - 5) continue;
      const hits = app.view.ray({ clientX: p.x, clientY: p.y }).intersectObject(app.layers.voxels, false);
      if (hits.length && app.layers.voxelSize(hits[0]) < leaf * 0.99 && hits.some((h) => app.layers.voxelSize(h) >= leaf * 0.99)) return { px: p };
    }
    return null;
  });
  assert.ok(hit, 'no padded voxel on screen');
  await page.click('[data-tool=remove]');
  const before = await page.evaluate(() => window.cellmap.app.model.edits.edits.length);
  await page.mouse.click(hit.px.x, hit.px.y);
  const edits = await page.evaluate(() => window.cellmap.app.model.edits.edits);
  assert.equal(edits.length, before + 1, 'no edit: ' + await page.$eval('#readout', (el) => el.textContent).catch(() => ''));
  assert.equal(edits[edits.length - 1].op, 'remove');
  await page.evaluate(() => window.cellmap.app.undo());
  await page.click('[data-tool=orbit]');
});

test('16: the legend lists what this map has, and the robot has a colour of its own', async () => {
  const { page } = ed;
  const legend = await page.$eval('#legend', (el) => el.textContent);
  assert.doesNotMatch(legend, /free space|unknown space/);
  assert.match(legend, /robot, registered/);
  const colours = await page.$$eval('#legend .swatch', (els) => els.map((e) => getComputedStyle(e).backgroundColor));
  assert.equal(new Set(colours).size, colours.length, `two legend rows share a colour: ${colours}`);
  const { robot, unknown } = await page.evaluate(async () => {
    const m = await import('/js/layers.js');
    return { robot: m.ROBOT_COLOR ?? 0xb98cff, unknown: m.SPACE_COLORS.unknown };
  });
  const rgb = (c) => [c >> 16, (c >> 8) & 255, c & 255];
  const dist = Math.hypot(...rgb(robot).map((v, k) => v - rgb(unknown)[k]));
  assert.ok(dist > 120, `the robot's colour is ${dist.toFixed(0)} from unknown space's`);
});

test('17: the registered robot shows over the voxels, told apart from the seed, with its doubt beside it', async () => {
  const { page } = ed;
  await page.bringToFront();
  const seen = await page.evaluate(async () => {
    const app = window.cellmap.app;
    app.view.render();
    const a = new Float32Array(await (await fetch(app.state.buffers.robot.url)).arrayBuffer());
    const r = document.querySelector('#viewport canvas').getBoundingClientRect(), pts = [];
    for (let i = 0; i < a.length; i += 3 * Math.max(1, Math.floor(a.length / 3 / 200))) {
      const p = window.cellmap.project(a[i], a[i + 1], a[i + 2]);
      if (p.x > r.left + 2 && p.x < r.right - 2 && p.y > r.top + 2 && p.y < r.bottom - 2) pts.push(p);
    }
    return pts;
  });
  assert.ok(seen.length > 100, `only ${seen.length} robot points in view`);
  const shown = (await pixelsAt(page, seen, 1)).filter(robotish).length;
  assert.ok(shown >= seen.length * 0.8, `the robot shows at ${shown} of ${seen.length} of its points`);
  const labels = await page.$$eval('#viewport .label', (ls) => ls.filter((l) => !l.hidden).map((l) => ({ text: l.textContent, ...l.getBoundingClientRect().toJSON() })));
  const robot = labels.find((l) => /robot, registered/.test(l.text)), seed = labels.find((l) => /^seed/.test(l.text));
  assert.ok(robot && seed, `labels: ${JSON.stringify(labels)}`);
  assert.match(robot.text, /σ \d+\.\d mm, \d+\.\d\d°/);
  assert.ok(Math.hypot(robot.x - seed.x, robot.y - seed.y) > 10, 'the robot and seed labels are in one place');
});

test('25: the robot is drawn as its surface: the model\'s triangles, robot-coloured close up where its points leave gaps', async () => {
  const { page } = ed;
  await page.bringToFront();
  const r = await page.evaluate(async () => {
    const app = window.cellmap.app, bufs = app.state.buffers;
    if (!bufs.robot_mesh) return { missing: Object.keys(bufs) };
    const get = async (b) => new Float32Array(await (await fetch(b.url)).arrayBuffer());
    const [tris, pts] = await Promise.all([get(bufs.robot_mesh), get(bufs.robot)]);
    const box = (a) => { const lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9]; for (let i = 0; i < a.length; ++i) { lo[i % 3] = Math.min(lo[i % 3], a[i]); hi[i % 3] = Math.max(hi[i % 3], a[i]); } return [lo, hi]; };
    // Close up (1 m from the robot's middle, from the first view's side): the sampled points, 3 px wide, cover
    // a small part of the surface there; the surface covers all of it.
    const v = app.view, [lo, hi] = box(pts), mid = lo.map((x, k) => (x + hi[k]) / 2);
    const was = { position: v.camera.position.toArray(), target: v.controls.target.toArray() };
    v.controls.target.set(...mid);
    v.camera.position.set(mid[0] + 0.62, mid[1] - 0.55, mid[2] + 0.55);
    v.controls.update();
    v.render();
    const rect = document.querySelector('#viewport canvas').getBoundingClientRect(), centres = [];
    const n = tris.length / 9, step = Math.max(1, Math.floor(n / 400));
    for (let t = 0; t < n; t += step) {
      const c = [0, 1, 2].map((k) => (tris[t * 9 + k] + tris[t * 9 + 3 + k] + tris[t * 9 + 6 + k]) / 3);
      const p = window.cellmap.project(...c);
      if (p.x > rect.left + 2 && p.x < rect.right - 2 && p.y > rect.top + 2 && p.y < rect.bottom - 2) centres.push(p);
    }
    return { stride: bufs.robot_mesh.stride, count: bufs.robot_mesh.count, floats: tris.length, finite: tris.every(Number.isFinite),
      meshBox: box(tris), pointBox: [lo, hi], centres, was, kind: app.layers.robot.type };
  });
  try {
    assert.ok(!r.missing, `no robot_mesh buffer, only ${r.missing}`);
    await robotSurface(page, r);
  } finally {
    await page.evaluate(({ position, target }) => {
      const v = window.cellmap.app.view;
      v.camera.position.set(...position);
      v.controls.target.set(...target);
      v.controls.update();
    }, r.was ?? { position: [2.9, -2.4, 2.3], target: [0.5, 0.1, 0.55] });
  }
});

async function robotSurface(page, r) {
  // The demo's cellbot is 9 cylinders and 2 boxes: 9 x 128 + 2 x 12 = 1 176 triangles.
  assert.equal(r.stride, 9);
  assert.equal(r.count, 1176);
  assert.equal(r.floats, r.count * 9);
  assert.ok(r.finite);
  // The surface where the sampled points are (the same model posed the same way): boxes alike within 1 cm.
  for (let e = 0; e < 2; ++e)
    for (let k = 0; k < 3; ++k)
      assert.ok(Math.abs(r.meshBox[e][k] - r.pointBox[e][k]) < 0.01, `mesh box ${JSON.stringify(r.meshBox)}, points' ${JSON.stringify(r.pointBox)}`);
  assert.ok(r.centres.length > 100, `only ${r.centres.length} triangle centres in view`);
  const surface = (await pixelsAt(page, r.centres, 0)).filter(robotish).length;
  // Measured: 562 of 569 (the rest under a zone's translucent orange or at a silhouette's edge); main's page, which
  // draws the points, 224 of 569.
  assert.ok(surface >= r.centres.length * 0.9, `robot colour at ${surface} of ${r.centres.length} triangle centres`);
  assert.equal(r.kind, 'Mesh');
  // With no model (a graph that wires none) the page falls back to the points.
  const points = await page.evaluate(() => {
    const l = window.cellmap.app.layers, tris = l.robotTriangles;
    l.setRobotMesh(null, window.cellmap.app.state.seed_in_base);
    const kind = l.robot.type;
    l.robotTriangles = tris;
    l.buildRobot(window.cellmap.app.state.seed_in_base);
    return kind;
  });
  assert.equal(points, 'Points');
}

test('18: measuring gives distance, angle and heights above the floor; another tool clears it', async () => {
  const { page } = ed;
  await page.click('[data-tool=measure]');
  await page.click('#show-voxels');  // the map's floor and the work plane, not the voxels
  const was = await page.$eval('#plane-z', (el) => { const v = el.value; el.value = '0'; return v; });
  for (const p of [[0.1, -0.9, 0], [0.6, -0.9, 0]]) {
    const at = await page.evaluate((p) => window.cellmap.project(...p), p);
    await page.mouse.click(at.x, at.y);
  }
  await page.click('#show-voxels');
  await page.$eval('#plane-z', (el, v) => { el.value = v; }, was);
  const text = await page.$eval('#readout', (el) => el.textContent);
  assert.match(text, /distance 0\.\d{3} m/);
  assert.match(text, /angle \d+\.\d° above the horizontal/);
  assert.match(text, /heights above the floor -?0\.0\d\d and -?0\.0\d\d m/);
  await page.click('[data-tool=orbit]');
  assert.equal(await page.$eval('#readout', (el) => (el.hidden ? '' : el.textContent)), '');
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

test('5: on a non-loopback host a write without the token is refused (403) and writes nothing; a triangle budget decimates the robot', async () => {
  // 127.0.0.2 is not one of 127.0.0.1, ::1, localhost, so it needs the token; the traffic stays on loopback.
  const ws2 = workspace();
  const s2 = await serve(ws2, '127.0.0.2', ['--max-robot-triangles', '400']);
  try {
    assert.match(s2.token ?? '', /^[0-9a-f]{32}$/);
    const before = fs.readFileSync(ws2.edits, 'utf8');
    const state = await (await fetch(s2.origin + '/api/state')).json();
    // This server's budget of 400 brings the demo robot's 1 176 triangles under it by vertex clustering, its
    // outline kept: measured 322 triangles, their box the whole surface's within 0.6 cm.
    const tri = state.buffers.robot_mesh;
    assert.ok(tri.count <= 400 && tri.count >= 100, `${tri.count} triangles`);
    const a = new Float32Array(await (await fetch(s2.origin + tri.url)).arrayBuffer());
    assert.equal(a.length, tri.count * 9);
    const lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9];
    a.forEach((v, i) => { lo[i % 3] = Math.min(lo[i % 3], v); hi[i % 3] = Math.max(hi[i % 3], v); });
    const whole = [[-0.653, -0.08, 0], [0.15, 0.27, 0.778]];  // the 1 176 triangles' box (test 25)
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(lo[k] - whole[0][k]) < 0.015 && Math.abs(hi[k] - whole[1][k]) < 0.015, `box ${lo} ${hi}`);
    const body = JSON.stringify({ revision: state.revision, edits: { frame: 'base_link', edits: [] } });
    const headers = { 'Content-Type': 'application/json' };
    for (const token of [undefined, 'f'.repeat(32)]) {
      const r = await fetch(s2.origin + '/api/save', { method: 'POST', headers: token ? { ...headers, 'X-Cellmap-Token': token } : headers, body });
      assert.equal(r.status, 403);
    }
    assert.equal(fs.readFileSync(ws2.edits, 'utf8'), before);
    const big = await fetch(s2.origin + '/api/save', { method: 'POST', headers: { ...headers, 'X-Cellmap-Token': s2.token }, body: 'x'.repeat(5 << 20) });
    assert.equal(big.status, 413);
    assert.match((await big.json()).error, /over 4 MiB/);  // the page can say why
    const ok = await fetch(s2.origin + '/api/save', { method: 'POST', headers: { ...headers, 'X-Cellmap-Token': s2.token }, body });
    assert.equal(ok.status, 200);
    const written = fs.readFileSync(ws2.edits, 'utf8');
    // The demo's edits file names no frame and keeps its comments: the save patches it, so the frame it names
    // is added as its own line and the list is emptied where it stands.
    assert.match(written, /^edits: \[\]$/m);
    assert.match(written, /^frame: base_link$/m);
    assert.match(written, /^# Voxel edits the user made/);
    assert.doesNotMatch(written, /op:/);
  } finally {
    s2.stop();
  }
});

test('19: a save with a key the server does not know is 400 naming it, and changes nothing', async () => {
  const state = await (await fetch(srv.origin + '/api/state')).json();
  const before = fs.readFileSync(ws.edits, 'utf8');
  const r = await fetch(srv.origin + '/api/save', { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ revision: state.revision, edit: { frame: 'base_link', edits: [] } }) });
  assert.equal(r.status, 400);
  assert.match((await r.json()).error, /unknown key 'edit'/);
  assert.equal(fs.readFileSync(ws.edits, 'utf8'), before);
  assert.equal((await (await fetch(srv.origin + '/api/state')).json()).revision, state.revision);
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
  // A null byte cuts a file name short: /index.html%00.js would be index.html labelled as script.
  assert.equal(await send('GET', '/index.html%00.js', { Host: u.host }), 400);
  assert.equal(await send('GET', '/js/main.js%00', { Host: u.host }), 400);
  assert.equal(await send('GET', '/index.html', { Host: u.host }), 200);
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
    assert.match(await page.$eval('#legend', (el) => el.textContent), /free space.*unknown space/);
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
      const look = async () => { await page.evaluate(() => window.cellmap.app.view.render()); return pixelsAt(page, cells.cells, 1); };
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

// The zones tint what is behind them (a selected one most): tests 20 and 21 look at the voxels and the map without.
async function withoutZones(page, fn) {
  await page.evaluate(() => { window.cellmap.app.selectZone(null); document.getElementById('show-zones').click(); });
  try {
    await fn();
  } finally {
    await page.click('#show-zones');
  }
}

test('21: a clip box limits the view to what is inside, and becomes a clear_box edit on request', async () => {
  const { page } = ed;
  await page.bringToFront();
  await withoutZones(page, () => clipBox(page));
});

async function clipBox(page) {
  // Voxels of the table away from the cuboid, warm on screen before the clip.
  const outside = await page.evaluate(() => {
    const app = window.cellmap.app, rows = app.layers.voxelData, out = [];
    for (let i = 0; i < rows.length && out.length < 200; i += 5 * 7) {
      const [x, y, z, size] = rows.slice(i, i + 4);
      if (size >= app.leaf() * 0.99 && (x < 0.2 || x > 0.8 || y < -0.05 || y > 0.55)) out.push({ at: [x, y, z], ...window.cellmap.project(x, y, z) });
    }
    return out;
  });
  const warmAt = async (pts) => {
    await page.evaluate(() => window.cellmap.app.view.render());
    return (await pixelsAt(page, pts)).map(warm);
  };
  const before = await warmAt(outside);
  const shown = outside.filter((_, i) => before[i]);
  assert.ok(shown.length >= 20, `only ${shown.length} table voxels on screen`);
  await page.click('[data-tool=clip]');
  try {
    await page.$eval('#plane-z', (el) => { el.value = '0.7'; });
    await page.$eval('#box-height', (el) => { el.value = '0.5'; });
    // Corners a little inside the grid lines they snap to.
    const a = await page.evaluate(() => window.cellmap.project(0.36, 0.11, 0.7)), c = await page.evaluate(() => window.cellmap.project(0.64, 0.39, 0.7));
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    await page.mouse.move((a.x + c.x) / 2, (a.y + c.y) / 2);
    await page.mouse.move(c.x, c.y);
    await page.mouse.up();
    const clip = await page.evaluate(() => window.cellmap.app.clip);
    assert.deepEqual(clip, { min: [0.35, 0.1, 0.7], max: [0.65, 0.4, 1.2] });
    const after = await warmAt(shown);
    assert.ok(after.filter(Boolean).length <= shown.length / 10, `${after.filter(Boolean).length} of ${shown.length} voxels outside the clip box still show`);
    assert.equal(await cuboidInView(page, 12), true, 'the cuboid inside the clip box is gone');  // clipped open: holes
    await page.click('#clip-clear');
    const edits = await page.evaluate(() => window.cellmap.app.model.edits.edits);
    assert.deepEqual(edits[edits.length - 1], { op: 'clear_box', min: [0.35, 0.1, 0.7], max: [0.65, 0.4, 1.2] });
    await page.evaluate(() => window.cellmap.app.undo());
  } finally {
    await page.evaluate(() => window.cellmap.app.setClip(null));
    await page.$eval('#plane-z', (el) => { el.value = '0.0'; });
    await page.$eval('#box-height', (el) => { el.value = '0.2'; });
    await page.click('[data-tool=orbit]');
  }
  assert.deepEqual(await warmAt(shown), shown.map(() => true), 'the voxels do not come back without the clip box');
}

// A file the page downloads into `dir` (a CDP download folder), once it is whole.
async function downloaded(dir, ext) {
  for (let i = 0; i < 100; ++i) {
    const f = fs.readdirSync(dir).find((n) => n.endsWith(ext));
    if (f) return path.join(dir, f);
    await new Promise((ok) => setTimeout(ok, 100));
  }
  return null;
}

test('27: the clip box is kept in the address across a reload, and what is inside it exports as a PLY that io.read_cloud reads', async () => {
  const { page } = ed;
  await page.bringToFront();
  const box = { min: [0.35, 0.1, 0.7], max: [0.65, 0.4, 1.2] };  // around the cuboid
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cellmap-ply-'));
  let again;
  try {
    await page.evaluate((b) => window.cellmap.app.setClip(b), box);
    const url = page.url();
    assert.match(url, /[?&]clip=0\.35%2C0\.1%2C0\.7%2C0\.65%2C0\.4%2C1\.2(&|$)/);
    again = await open(b, url);
    assert.deepEqual(await again.page.evaluate(() => window.cellmap.app.clip), box);
    assert.equal(await again.page.$eval('#clip', (el) => el.hidden), false);
    // The export, counted against the map buffer as the server sends it.
    const expected = await again.page.evaluate(async (b) => {
      const a = new Float32Array(await (await fetch(window.cellmap.app.state.buffers.map.url)).arrayBuffer());
      let n = 0;
      for (let i = 0; i < a.length; i += 3) if ([0, 1, 2].every((k) => a[i + k] >= b.min[k] && a[i + k] <= b.max[k])) ++n;
      return n;
    }, box);
    assert.ok(expected > 1000, `only ${expected} map points in the clip box`);  // measured 4 578 of 286 477 shown
    const cdp = await again.page.target().createCDPSession();
    await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: dir });
    await again.page.click('#clip-export');
    const file = await downloaded(dir, '.ply');
    assert.ok(file, 'no PLY downloaded');
    const bytes = fs.readFileSync(file), head = bytes.subarray(0, bytes.indexOf('end_header\n') + 11).toString();
    assert.match(head, /^ply\nformat binary_little_endian 1\.0\n/);
    assert.match(head, new RegExp(`element vertex ${expected}\n`));
    // Through cellmap's own reader: the points and their box.
    const graph = path.join(dir, 'read.yaml');
    fs.writeFileSync(graph, ['cellmap: 1', 'description: reads the editor\'s export', 'params: {path: x.ply}', 'nodes:',
      '  - {id: read, type: io.read_cloud, params: {path: "${path}"}}', '  - {id: stats, type: io.cloud_stats, inputs: {cloud: read.cloud}}', ''].join('\n'));
    execFileSync(cellmap, ['-q', 'run', graph, '--set', `path=${file}`, '--out', path.join(dir, 'out')]);
    const m = JSON.parse(fs.readFileSync(path.join(dir, 'out/run-report.json'), 'utf8')).metrics;
    assert.equal(m['read.points'], expected);
    for (let k = 0; k < 3; ++k) {
      assert.ok(m['stats.bbox_min'][k] >= box.min[k] - 1e-6 && m['stats.bbox_max'][k] <= box.max[k] + 1e-6, `box ${m['stats.bbox_min']} ${m['stats.bbox_max']}`);
      assert.ok(m['stats.bbox_max'][k] - m['stats.bbox_min'][k] > 0.1, 'the exported points span under 10 cm');
    }
    await again.page.click('#clip-off');
    assert.doesNotMatch(again.page.url(), /clip=/);
  } finally {
    await again?.page.close();
    await page.evaluate(() => window.cellmap.app.setClip(null));
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

test('20: point size, colour by distance to the robot, home, orthographic view and a PNG of the view', async () => {
  const { page } = ed;
  await page.bringToFront();
  await withoutZones(page, () => viewTools(page));
});

async function viewTools(page) {
  await page.$eval('#point-size', (el) => { el.value = '2'; el.dispatchEvent(new Event('input')); });
  assert.equal(await page.evaluate(() => window.cellmap.app.layers.map.material.size), 0.014);
  await page.$eval('#point-size', (el) => { el.value = '1'; el.dispatchEvent(new Event('input')); });
  // Map points within 5 cm of the robot turn red to orange, seen with the voxels and the robot hidden.
  await page.click('#show-voxels');
  await page.click('#show-robot');
  const near = await page.evaluate(async () => {
    const m = await import('/js/layers.js'), app = window.cellmap.app;
    const pos = app.layers.map.geometry.attributes.position.array, d = m.robotDistances(pos, app.layers.robotXyz), out = [];
    const r = document.querySelector('#viewport canvas').getBoundingClientRect();
    for (let i = 0; i < d.length && out.length < 80; i += 7) {
      if (d[i] > 0.05) continue;
      const p = window.cellmap.project(pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2]);
      if (p.x > r.left + 2 && p.x < r.right - 2 && p.y > r.top + 2 && p.y < r.bottom - 2) out.push(p);
    }
    return out;
  });
  assert.ok(near.length >= 20, `only ${near.length} map points near the robot in view`);
  const reddish = async () => {
    await page.evaluate(() => window.cellmap.app.view.render());
    return (await pixelsAt(page, near)).filter((d) => d[0] > 180 && d[0] > d[2] + 80).length;
  };
  const byHeight = await reddish();
  await page.select('#color-mode', 'distance');
  const byDistance = await reddish();
  assert.ok(byDistance >= near.length / 3 && byDistance > 3 * byHeight, `red near the robot: ${byHeight} by height, ${byDistance} by distance of ${near.length}`);
  await page.select('#color-mode', 'height');
  await page.click('#show-voxels');
  await page.click('#show-robot');
  // Home brings the cell back into view from far away.
  const cuboidWarm = () => cuboidInView(page);
  await page.evaluate(() => { const v = window.cellmap.app.view; v.camera.position.set(30, 30, 30); v.controls.target.set(20, 20, 0); v.controls.update(); });
  assert.equal(await cuboidWarm(), false);
  await page.click('#view-home');
  assert.equal(await cuboidWarm(), true, 'Home did not bring the cuboid into view');
  await page.click('#view-ortho');
  assert.equal(await page.evaluate(() => window.cellmap.app.view.camera.isOrthographicCamera), true);
  assert.equal(await cuboidWarm(), true, 'no cuboid in the orthographic view');
  await page.click('#view-ortho');
  assert.equal(await page.evaluate(() => window.cellmap.app.view.camera.isPerspectiveCamera), true);
  // The PNG button writes the canvas as a PNG file of its size.
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cellmap-png-'));
  const cdp = await page.target().createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: dir });
  await page.click('#screenshot');
  const file = await downloaded(dir, '.png');
  assert.ok(file, 'no PNG downloaded');
  const png = fs.readFileSync(file);
  const canvas = await page.$eval('#viewport canvas', (c) => [c.width, c.height]);
  assert.equal(png.subarray(1, 4).toString(), 'PNG');
  assert.deepEqual([png.readUInt32BE(16), png.readUInt32BE(20)], canvas);
  fs.rmSync(dir, { recursive: true });
}

test('24: a save that removes, changes and adds entries rewrites only those lines of each file', async () => {
  const state = await (await fetch(srv.origin + '/api/state')).json();
  const files = { edits: ws.edits, zones: ws.zones, seed: path.join(ws.graphs, 'cells/demo_seed.yaml') };
  const text = Object.fromEntries(Object.entries(files).map(([k, f]) => [k, fs.readFileSync(f, 'utf8')]));
  const { edits, zones, seed } = structuredClone(Object.fromEntries(Object.entries(state.files).map(([k, f]) => [k, f.doc])));
  edits.edits = edits.edits.filter((e) => e.op !== 'fill_box');  // the feeder's line, in the middle
  edits.edits.unshift({ op: 'add', at: [0.025, 0.025, 0.025] });
  zones.zones = zones.zones.filter((z) => z.name !== 'operator_station');  // a block item of six lines
  zones.zones.find((z) => z.name === 'place_spot').kind = 'monitoring';  // a block item changed
  zones.zones.push({ name: 'spare', kind: 'keep_out', shape: 'sphere', position: [0, 0, 1], radius: 0.2 });
  seed.position = [0.7, 1.54, -1.6];
  const r = await fetch(srv.origin + '/api/save', { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ revision: state.revision, edits, zones, seed }) });
  assert.equal(r.status, 200, (await r.json()).error);
  const block = (t, name) => t.match(new RegExp(`  - name: ${name}\\n(    .*\\n)*`))[0];
  const firstItem = text.edits.indexOf('  - ');
  assert.equal(fs.readFileSync(files.edits, 'utf8'), (text.edits.slice(0, firstItem) + '  - {op: add, at: [0.025, 0.025, 0.025]}\n' +
    text.edits.slice(firstItem)).replace(/  - \{op: fill_box, .*\n/, ''));
  assert.equal(fs.readFileSync(files.zones, 'utf8'), text.zones.replace(block(text.zones, 'operator_station'), '')
    .replace(block(text.zones, 'place_spot'), '  - {name: place_spot, kind: monitoring, shape: box, position: [0.7, -0.15, 0.77], size: [0.2, 0.2, 0.06]}\n') +
    '  - {name: spare, kind: keep_out, shape: sphere, position: [0, 0, 1], radius: 0.2}\n');
  assert.equal(fs.readFileSync(files.seed, 'utf8'), text.seed.replace('position: [0.69, 1.54, -1.6]', 'position: [0.7, 1.54, -1.6]'));
});

// The coverage panel and the unseen layer of a page, against the run report the graph wrote (ws.out) and the
// state the server sent: the panel's share, counts and verdict; the unseen cells and the standpoints drawn where
// the buffers put them, and gone when the layer is off.
async function checkCoverage(page, out) {
  const metrics = JSON.parse(fs.readFileSync(path.join(out, 'run-report.json'), 'utf8')).metrics;
  const report = { share: metrics['coverage/coverage.unseen_share'], unseen: metrics['coverage/coverage.unseen_cells'],
    reachable: metrics['coverage/coverage.reachable_cells'], standpoints: metrics['coverage/coverage.standpoints'] };
  // The coverage panel the load unhid resizes the view a frame later (its ResizeObserver): the points are projected
  // and the canvas read only after that, or the pixels come from another projection (1 run of 4 saw 7 of 234 red).
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const served = await page.evaluate(() => window.cellmap.app.state.coverage);
  assert.equal(served.share, report.share);
  assert.equal(served.unseen, report.unseen);
  assert.equal(served.reachable, report.reachable);
  const panel = await page.evaluate(() => ({
    hidden: document.getElementById('coverage').hidden,
    share: document.getElementById('coverage-share').textContent,
    counts: document.getElementById('coverage-counts').textContent,
    state: document.getElementById('coverage-state').textContent,
  }));
  assert.equal(panel.hidden, false);
  assert.equal(panel.share, (report.share * 100).toFixed(1) + '%');
  assert.equal(panel.counts, `${report.unseen} unseen of ${report.reachable}`);
  assert.equal(/^cell done/.test(panel.state), report.share < served.done_below, `the panel says "${panel.state}" at ${panel.share}`);
  // What the layer draws: every unseen cell and a point on each standpoint's arrow, those in view.
  const drawn = await page.evaluate(async () => {
    const bufs = window.cellmap.app.state.buffers;
    const get = async (b) => new Float32Array(await (await fetch(b.url)).arrayBuffer());
    const unseen = await get(bufs.unseen), stands = await get(bufs.standpoints);
    const r = document.querySelector('#viewport canvas').getBoundingClientRect();
    const inView = (p) => p.x > r.left + 8 && p.x < r.right - 8 && p.y > r.top + 8 && p.y < r.bottom - 8;
    const cells = [], arrows = [];
    for (let i = 0; i < unseen.length; i += 3) {
      const p = window.cellmap.project(unseen[i], unseen[i + 1], unseen[i + 2]);
      if (inView(p)) cells.push(p);
    }
    for (let i = 0; i < stands.length; i += 6) {
      const p = window.cellmap.project(stands[i] + 0.3 * stands[i + 3], stands[i + 1] + 0.3 * stands[i + 4], stands[i + 2] + 0.3 * stands[i + 5]);
      if (inView(p)) arrows.push(p);
    }
    return { unseen: unseen.length / 3, standpoints: stands.length / 6, cells, arrows };
  });
  assert.equal(drawn.unseen, report.unseen);
  assert.equal(drawn.standpoints, report.standpoints);
  const look = async (at) => { await page.evaluate(() => window.cellmap.app.view.render()); return pixelsAt(page, at, 1); };
  const red = (d) => { for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] < 90 && d[i + 2] < 90) return true; return false; };
  const yellow = (d) => { for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] > 170 && d[i + 2] < 130) return true; return false; };
  const cellsOn = await look(drawn.cells), arrowsOn = await look(drawn.arrows);
  assert.ok(drawn.cells.length > 0 && cellsOn.filter(red).length >= drawn.cells.length / 2,
    `unseen red at ${cellsOn.filter(red).length} of ${drawn.cells.length} cells in view`);
  assert.ok(arrowsOn.filter(yellow).length === drawn.arrows.length, `a standpoint's arrow is not drawn`);
  await page.click('#show-unseen');
  assert.equal((await look(drawn.cells)).filter(red).length, 0, 'unseen cells drawn with the layer off');
  assert.equal((await look(drawn.arrows)).filter(yellow).length, 0, 'an arrow drawn with the layer off');
  await page.click('#show-unseen');
  return report;
}

test('28: coverage: the panel shows the share and counts the graph measured, the layer the unseen cells and where to stand; the cut walk is not done, the whole walk is', async () => {
  // The demo cell without coverage (cell_raw_depth.yaml, the page every other test uses): no panel, no layer.
  assert.deepEqual(await ed.page.evaluate(() => [document.getElementById('coverage').hidden,
    document.getElementById('show-unseen').parentElement.hidden, window.cellmap.app.state.coverage]), [true, true, null]);
  // cell_raw_depth_coverage.yaml on the first 22 of the demo walk's 90 frames (much unseen, places to stand), then
  // on all of them (the count fell, under 5% of the reachable surface).
  const shown = async (frames, fn) => {
    const w = workspace();
    const s = await serve(w, '127.0.0.1', ['--set', `frames=${frames}`], 'cell_raw_depth_coverage.yaml');
    try {
      const { page, errors } = await open(b, s.url + '?zones=0');
      assert.equal(await page.$eval('#live', (el) => el.hidden), true, 'cellmap serve sends no live state: the line is hidden');
      await page.evaluate(() => {
        const v = window.cellmap.app.view;
        v.camera.position.set(2.6, -2.3, 2.1); v.controls.target.set(0.45, 0.05, 0.55); v.controls.update();
      });
      const figures = await checkCoverage(page, w.out);
      await fn(page, figures);
      assert.deepEqual(errors, []);
      await page.close();
      return figures;
    } finally {
      s.stop();
    }
  };
  const part = await shown(22, async (page, f) => {
    assert.ok(f.share > 0.05 && f.standpoints > 0, `the cut walk: ${f.share} unseen, ${f.standpoints} standpoints`);
    assert.match(await page.$eval('#coverage-state', (el) => el.textContent), /not done/);
    assert.match(await page.$eval('#legend', (el) => el.textContent), /unseen surface.*where to stand/);
  });
  await shown(0, async (page, f) => {
    assert.ok(f.unseen < part.unseen, `unseen ${part.unseen} cells after 22 frames, ${f.unseen} after 90`);
    assert.ok(f.share < 0.05, `the whole walk leaves ${(f.share * 100).toFixed(1)}% unseen`);
    assert.match(await page.$eval('#coverage-state', (el) => el.textContent), /^cell done/);
  });
});

test('29: the live line shows what cellmap live sends, and hides without it', async () => {
  const { page } = ed;
  await page.bringToFront();
  const shown = await page.evaluate(async () => {
    const panel = await import('/js/panel.js');
    panel.showLive({ frames: 42, integrated: 40, passes: 3, ended: false, range_calibration: 'stored', period_s: 1 });
    const live = document.getElementById('live').textContent;
    panel.showLive({ frames: 90, integrated: 90, passes: 9, ended: true, range_calibration: 'floor', period_s: 1 });
    const ended = document.getElementById('live').textContent;
    panel.showLive(undefined);
    return { live, ended, hidden: document.getElementById('live').hidden };
  });
  assert.equal(shown.live, 'live · 42 frames · 40 integrated · 3 passes · range calibration: stored · every 1.0 s');
  assert.equal(shown.ended, 'walk ended · 90 frames · 90 integrated · 9 passes · range calibration: floor · every 1.0 s');
  assert.equal(shown.hidden, true);
});

test('30: cellmap live: the unseen count the page shows falls while the demo walk streams in, to under 5% of the reachable surface at its end', async (t) => {
  // graphs/cell_live.yaml, whose passes measure the coverage.
  const wsLive = workspace();
  const graph = path.join(wsLive.graphs, 'cell_live.yaml');
  const srv2 = await live(wsLive, graph, { rate: 1.5 });  // 60 s of walk: the page is up well before its end
  try {
    const { page, errors } = await open(b, srv2.url + '?zones=0');
    // Every state the page showed (recorded once its load is done: the panel drawn): its live frames and the
    // coverage panel's counts, until the walk's last pass.
    const seen = await page.evaluate(() => new Promise((resolve, reject) => {
      const app = window.cellmap.app, rows = [], t0 = Date.now(), load = app.load.bind(app);
      const record = () => {
        const s = app.state;
        if (!s.live || !s.coverage || rows.some((r) => r.revision === s.revision)) return;
        rows.push({ revision: s.revision, frames: s.live.integrated, ended: s.live.ended, unseen: s.coverage.unseen,
          reachable: s.coverage.reachable, share: s.coverage.share, counts: document.getElementById('coverage-counts').textContent,
          live: document.getElementById('live').textContent, state: document.getElementById('coverage-state').textContent });
      };
      // Only a load that is still the page's state drew its panels (a newer one supersedes it). Not recorded
      // here and now: a load may be under way, its state already the page's and its panel not yet drawn (a
      // fresh-clone CI run read '572 unseen of 1396' beside the state's 563 of 1390).
      app.load = async (st, ...a) => { await load(st, ...a); if (app.state === st) record(); };
      const done = () => {
        const last = rows[rows.length - 1];
        if (last?.ended) return resolve(rows);
        if (Date.now() - t0 > 240000) return reject(new Error('the walk did not end in 240 s: ' + JSON.stringify(rows)));
        setTimeout(done, 200);
      };
      done();
    }));
    t.diagnostic('frames: unseen of reachable: ' + seen.map((r) => `${r.frames}: ${r.unseen} of ${r.reachable} (${(r.share * 100).toFixed(1)}%)`).join(', '));
    assert.ok(seen.length >= 3, `the page showed ${seen.length} live states: ${JSON.stringify(seen)}`);
    for (const r of seen) assert.equal(r.counts, `${r.unseen} unseen of ${r.reachable}`);
    const first = seen[0], end = seen[seen.length - 1];
    assert.ok(first.frames < 90 && first.share > 0.05, `the first state: ${first.frames} frames, ${first.share} unseen`);
    assert.ok(end.unseen < first.unseen, `unseen ${first.unseen} at ${first.frames} frames, ${end.unseen} at the end`);
    assert.ok(end.share < 0.05, `the walk ends with ${(end.share * 100).toFixed(1)}% unseen`);
    assert.match(end.state, /^cell done/);
    assert.match(end.live, /^walk ended · 90 frames · 90 integrated/);
    // The page's last figures are the last pass's run report.
    const metrics = JSON.parse(fs.readFileSync(path.join(wsLive.out, 'run-report.json'), 'utf8')).metrics;
    assert.equal(end.unseen, metrics['cell/coverage/coverage.unseen_cells']);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    await srv2.stop();
  }
});
