// `cellmap live` in a real browser: the demo cell replayed over hl2ss's protocol on loopback, mapped while it
// streams, and the page following the walk: the workspace grows on screen pass after pass, and when the walk
// ends the page holds the last pass's workspace, the one written to disk.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { browser, cell, live, occupiedLeaves, open, workspace } from './harness.mjs';

let ws, srv, b, ed;
const seen = [];  // what the page held at each revision it loaded: [revision, frames shown, voxels, voxels loaded, ended,
                  //  marked cells served, frames marked, marked cells drawn, voxels version]

before(async () => {
  ws = workspace();
  b = await browser();  // first: the page should see the walk's early passes
  // The demo walk (run.sh's 90 frames) at 3 frames a second, a pass every half second. Not the headset's 5: a pass
  // refits the whole walk so far, and on 2 busy cores (the page renders in software) passes came 4-5 s apart,
  // so a 5-a-second walk was over in as few as 3 passes after the page had opened.
  srv = await live(ws, 'cell_live.yaml', { rate: 3, period: 0.5, extra: ['-j', '2'] });
  ed = await open(b, srv.url);
  await ed.page.exposeFunction('recordState', (s) => seen.push(s));
  await ed.page.evaluate(() => {
    const app = window.cellmap.app;
    setInterval(() => {
      const s = app.state;
      const last = window.lastRecorded;
      if (s && s.revision !== last) {
        window.lastRecorded = s.revision;
        window.recordState([s.revision, s.live?.shown ?? -1, s.buffers?.voxels?.total ?? 0,
          app.versions?.voxels === s.buffers?.voxels?.version, !!s.live?.ended, s.buffers?.marks?.count ?? 0,
          s.live?.marked ?? 0, app.layers.marks ? app.layers.marks.geometry.attributes.position.count : 0,
          s.buffers?.voxels?.version ?? null]);
      }
    }, 100);
  });
});

after(async () => {
  await b?.close();
  await srv?.stop();
});

test('live 1: the page follows the walk: the workspace grows pass after pass, frames are marked between passes, and it ends as the last pass wrote it', async () => {
  const { page, errors } = ed;
  await page.waitForFunction(() => window.cellmap.app.state?.live?.ended &&
    window.cellmap.app.state.live.passes_ok === window.cellmap.app.state.live.passes &&
    window.cellmap.app.state.run?.ok, { timeout: 240000 });
  // The last pass's revision may land just after `ended`: wait for the page to have loaded the voxels it names.
  await page.waitForFunction(() => window.cellmap.app.versions?.voxels === window.cellmap.app.state.buffers.voxels.version,
    { timeout: 30000 });
  const end = await page.evaluate(() => ({ live: window.cellmap.app.state.live, voxels: window.cellmap.app.state.buffers.voxels.total }));
  assert.deepEqual(errors, []);
  const frames = fs.readdirSync(path.join(cell, 'recording', 'Depth Long Throw')).filter((f) => /^\d+\.pgm$/.test(f)).length;
  assert.equal(end.live.frames, frames);
  assert.equal(end.live.integrated, frames);
  // Passes the page followed: at least three revisions with more frames and a new workspace than the one before.
  // Not "more voxels" each time: a pass refits the whole walk, and a refit can shrink the count a little
  // (30895 voxels at 44 frames, 30840 at 52, in one CI run); the growth is over the walk, asserted after.
  let passes = 0;
  for (let i = 1; i < seen.length; ++i) if (seen[i][1] > seen[i - 1][1] && seen[i][8] !== seen[i - 1][8]) ++passes;
  assert.ok(passes >= 3, `the page followed ${passes} passes: ${JSON.stringify(seen)}`);
  const most = Math.max(...seen.map((r) => r[2]));
  assert.ok(most > seen[0][2], `the workspace never grew past the first the page saw: ${JSON.stringify(seen)}`);
  assert.ok(seen[0][1] < frames, `the first revision the page loaded already held the whole walk: ${JSON.stringify(seen)}`);
  // Between passes the frames are marked: the page drew marked cells while frames past the pass's were marked.
  const between = seen.filter((r) => r[6] > r[1] && r[7] > 0);
  assert.ok(between.length >= 3, `the page drew the frames' marks between passes ${between.length} times: ${JSON.stringify(seen)}`);
  // What the page shows at the end is the workspace the last pass wrote: as many voxels as its occupied leaves.
  const leaves = await occupiedLeaves(path.join(ws.out, 'workspace.bt'));
  assert.equal(end.voxels, leaves.length, `the page shows ${end.voxels} voxels, workspace.bt holds ${leaves.length}`);
});
