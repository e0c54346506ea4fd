// The replay viewer's speed in headless Chromium (issue 21's targets): for each traced run given, the
// trace's size, the time from opening the page to the first frame drawn, and the frames drawn per second
// while playing at the fastest speed for 5 s. Prints CSV. Usage (from the source tree, after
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
console.log('run,trace_bytes,frames,robots,cells,open_seconds,play_fps');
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
  const info = await page.evaluate(() => [window.viewer.frames.length, window.viewer.header.robots,
    window.viewer.header.width * window.viewer.header.height]);
  await page.select('#speed', '240');
  const before = await page.evaluate(() => window.viewer.drawn);
  await page.keyboard.press('Space');
  await new Promise((r) => setTimeout(r, 5000));
  const fps = ((await page.evaluate(() => window.viewer.drawn)) - before) / 5;
  await page.keyboard.press('Space');
  console.log([name, statSync(join(dir, 'trace.jsonl.gz')).size, ...info, open.toFixed(2), fps.toFixed(1)].join(','));
  await page.close();
  server.kill('SIGINT');
}
await browser.close();
