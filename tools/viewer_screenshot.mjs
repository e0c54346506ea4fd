// docs/viewer.png: the viewer on the lossy-radio run at step 300 with a robot's belief open (crosses: cells
// explored that it has not heard of).
// Usage: node tools/viewer_screenshot.mjs HEXSWARM_BINARY   (after scripts/bootstrap.sh)
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(new URL('../tests/browser/package.json', import.meta.url));
const puppeteer = require('puppeteer-core');
const root = new URL('..', import.meta.url).pathname;
const binary = process.argv[2];
const work = mkdtempSync(join(tmpdir(), 'hexswarm-shot-'));
execFileSync(binary, ['run', join(root, 'scenarios', 'lossy_radio.yaml'), '--trace', '--out', join(work, 'run')]);
const server = spawn(binary, ['view', join(work, 'run')], { stdio: ['ignore', 'pipe', 'ignore'] });
const url = await new Promise((resolve) => server.stdout.once('data', (d) => resolve(d.toString().trim())));
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true, args: ['--no-sandbox'] });
const page = await browser.newPage();
await page.setViewport({ width: 1200, height: 760 });
await page.goto(url);
await page.waitForFunction(() => window.viewer && window.viewer.drawn > 0);
await page.evaluate(() => window.viewer.seek(300));
const [x, y] = await page.evaluate(() => window.viewer.robotPixel(2));
const box = await (await page.$('#map')).boundingBox();
await page.mouse.click(box.x + x, box.y + y);
await page.screenshot({ path: join(root, 'docs', 'viewer.png') });
await browser.close();
server.kill('SIGINT');
rmSync(work, { recursive: true, force: true });
console.log('wrote docs/viewer.png');
