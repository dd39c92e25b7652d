// Takes the README's picture of the editor: node screenshot.mjs URL OUT.png (a `cellmap serve` on the demo cell).
import { browser, open } from './harness.mjs';

const [url, out] = process.argv.slice(2);
const b = await browser();
const { page } = await open(b, url);
await page.setViewport({ width: 1400, height: 820 });
await page.click('.zone-item[data-zone=operator_station]');
await page.evaluate(() => {
  const v = window.cellmap.app.view;
  v.camera.position.set(2.6, -2.3, 2.1);
  v.controls.target.set(0.45, 0.05, 0.55);
  v.controls.update();
  v.render();
});
await page.screenshot({ path: out });
await b.close();
