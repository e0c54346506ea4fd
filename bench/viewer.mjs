// The replay viewer's speed in headless Chromium (docs/viewer.md's targets): for each traced run given, the
// trace's size, the time from opening the page to the first frame drawn, the time until every keyframe
// is built (from then on any seek replays at most 63 frames), a seek to the last frame and back to the
// middle after that, and the frames drawn per second while playing at the fastest speed for 5 s, and the
// page's JavaScript heap. Prints CSV. Usage (from the source tree, after
// scripts/bootstrap.sh; bench/viewer.sh makes the runs):
//   node bench/viewer.mjs HEXSWARM_BINARY NAME=RUN_DIR [NAME=RUN_DIR ...]
import { spawn } from 'node:child_process';
import { statSync } from 'node:fs';
import { join } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(new URL('../tests/browser/package.json', import.meta.url));
const puppeteer = require('puppeteer-core');
const [binary, ...runs] = process.argv.slice(2);
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true, args: ['--no-sandbox'] });
console.log('run,trace_bytes,frames,robots,cells,open_seconds,scrub_ready_seconds,seek_ms,play_fps,heap_mb');
for (const arg of runs) {
  const [name, dir] = arg.split('=');
  const server = spawn(binary, ['view', dir], { stdio: ['ignore', 'pipe', 'ignore'] });
  const url = await new Promise((resolve) => server.stdout.once('data', (d) => resolve(d.toString().trim())));
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const start = performance.now();
  await page.goto(url);
  await page.waitForFunction(() => window.viewer && window.viewer.drawn > 0, { timeout: 600000 });
  const open = (performance.now() - start) / 1000;
  await page.waitForFunction(() => window.viewer.keyframesBuilt(), { timeout: 600000, polling: 50 });
  const ready = (performance.now() - start) / 1000;
  const info = await page.evaluate(() => [window.viewer.count, window.viewer.header.robots,
    window.viewer.header.width * window.viewer.header.height]);
  const seek = await page.evaluate(() => {
    const t0 = performance.now();
    window.viewer.seek(window.viewer.count - 1);
    window.viewer.seek(Math.floor(window.viewer.count / 2) + 31);
    return (performance.now() - t0) / 2;
  });
  await page.evaluate(() => window.viewer.seek(0));
  await page.select('#speed', '240');
  const before = await page.evaluate(() => window.viewer.drawn);
  await page.keyboard.press('Space');
  await new Promise((r) => setTimeout(r, 5000));
  const fps = ((await page.evaluate(() => window.viewer.drawn)) - before) / 5;
  await page.keyboard.press('Space');
  const heap = await page.evaluate(() => performance.memory.usedJSHeapSize / 2 ** 20);
  console.log([name, statSync(join(dir, 'trace.jsonl.gz')).size, ...info, open.toFixed(2), ready.toFixed(2),
    seek.toFixed(0), fps.toFixed(1), heap.toFixed(0)].join(','));
  await page.close();
  server.kill('SIGINT');
}
await browser.close();
