// Opens a replay.html in headless Chromium (Debian's, driven by playwright-core from
// web/node_modules) from the file system, as a user would, and reports what the C++ test checks:
//   node drive_page.mjs PAGE OUT_DIR PROBES_JSON
// PROBES_JSON: [{"name": "...", "time": s, "arm": "true"|"ghost", "links": ["part1", ...]}].
// Writes OUT_DIR/t0.png and OUT_DIR/mid.png (the page as it opens, and at mid-trial), one
// OUT_DIR/probe_NAME.png per probe (those links alone, white on black), and prints JSON: the
// console errors, page errors and network requests the page made, the camera's matrices, the
// frame count, and whether play moved the cursor.
import { createRequire } from 'node:module';
import path from 'node:path';
import fs from 'node:fs';
import os from 'node:os';

const require = createRequire(import.meta.url);
const [, , page, outDir, probesJson] = process.argv;
const webModules = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../../web/node_modules');
const { chromium } = require(path.join(webModules, 'playwright-core'));

const width = 960, height = 640;
const userData = fs.mkdtempSync(path.join(os.tmpdir(), 'panelsim-chromium-'));
const context = await chromium.launchPersistentContext(userData, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: { width, height },
  deviceScaleFactor: 1,
  args: ['--no-sandbox', '--use-gl=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run'],
});
const report = { errors: [], requests: [] };
try {
  const tab = context.pages()[0] || await context.newPage();
  tab.on('console', (m) => { if (m.type() === 'error') report.errors.push('console: ' + m.text()); });
  tab.on('pageerror', (e) => report.errors.push('page error: ' + e.message));
  tab.on('request', (r) => { if (!/^(file|blob|data):/.test(r.url())) report.requests.push(r.url()); });
  await tab.goto('file://' + path.resolve(page));
  await tab.waitForFunction(() => window.panelsimReplay && window.panelsimReplay.ready, null, { timeout: 0 });
  report.title = await tab.title();
  report.frames = await tab.evaluate(() => window.panelsimReplay.frames);
  report.duration = await tab.evaluate(() => window.panelsimReplay.duration);
  report.camera = await tab.evaluate(() => window.panelsimReplay.cameraMatrices());
  await tab.screenshot({ path: path.join(outDir, 't0.png') });
  await tab.evaluate(() => window.panelsimReplay.setTime(window.panelsimReplay.duration / 2));
  await tab.screenshot({ path: path.join(outDir, 'mid.png') });
  // Play from the start: the cursor moves on by itself (waited for, not timed).
  await tab.evaluate(() => window.panelsimReplay.setFrame(0));
  await tab.click('#play');
  await tab.waitForFunction(() => window.panelsimReplay.frame() > 10, null, { timeout: 0 });
  await tab.click('#play');
  report.played = true;
  for (const p of JSON.parse(probesJson)) {
    const frame = await tab.evaluate((t) => window.panelsimReplay.setTime(t), p.time);
    await tab.evaluate((request) => window.panelsimReplay.probe(request), { arm: p.arm, links: p.links });
    await tab.screenshot({ path: path.join(outDir, `probe_${p.name}.png`) });
    await tab.evaluate(() => window.panelsimReplay.probe(null));
    report[`frame_${p.name}`] = frame;
  }
} catch (e) {
  report.errors.push('driver: ' + e.message);
} finally {
  await context.close();
  fs.rmSync(userData, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify(report) + '\n');
