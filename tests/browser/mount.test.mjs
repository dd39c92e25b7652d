// A robot hanging from a ceiling in the editor: its base z points down, and the cell must be shown as it hangs,
// the floor below the robot, not upside down. The cell is the corpus's KR 5 ceiling cell as `cellmap new-cell`
// writes it (plugins/robot/test/corpus/cell.sh, 12 frames), served as a user serves it.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { browser, cellmap, open, root, serveGraph } from './harness.mjs';

let dir, srv, b, ed;

before(async () => {
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cellmap-hanging-'));
  execFileSync('bash', [path.join(root, 'plugins/robot/test/corpus/cell.sh'), cellmap, 'kr5', 'ceiling', dir, '12'],
    { stdio: 'ignore' });
  srv = await serveGraph(path.join(dir, 'cell/cell.yaml'), path.join(dir, 'out'));
  b = await browser();
  ed = await open(b, srv.url);
});

after(async () => {
  await b?.close();
  srv?.stop();
  if (dir) fs.rmSync(dir, { recursive: true, force: true });
});

// On screen, pixel y grows downwards: the floor (2 m along the hanging base's z) must be lower than the base.
async function floorBelowBase(page) {
  return page.evaluate(() => {
    window.cellmap.app.view.render();
    const base = window.cellmap.project(0, 0, 0), floor = window.cellmap.project(0, 0, 1.9);
    return floor.y - base.y;
  });
}

test('mount 1: a robot hanging from a ceiling is shown as it hangs, at the start, from home and from the named views', async () => {
  const { page, errors } = ed;
  const up = await page.evaluate(() => window.cellmap.app.view.camera.up.toArray());
  // The registered turn's third column: the map's up, seen from a base whose z points down.
  assert.ok(up[2] < -0.999, `camera up ${up}`);
  assert.ok(await floorBelowBase(page) > 20, 'at the start the floor is not below the base on screen');
  await page.evaluate(() => window.cellmap.app.home());
  assert.ok(await floorBelowBase(page) > 20, 'after home the floor is not below the base on screen');
  // The named views look from the robot's own sides: the front from its -x, the side from its -y.
  for (const [v, axis] of [['front', 0], ['side', 1]]) {
    const off = await page.evaluate((name, k) => {
      const view = window.cellmap.app.view;
      view.setView(name);
      return view.camera.position.getComponent(k) - view.controls.target.getComponent(k);
    }, v, axis);
    assert.ok(off < -1, `the ${v} view looks from ${off.toFixed(2)} m along the base's ${'xy'[axis]}`);
    assert.ok(await floorBelowBase(page) > 20, `from the ${v} view the floor is not below the base on screen`);
  }
  assert.deepEqual(errors, []);
});
