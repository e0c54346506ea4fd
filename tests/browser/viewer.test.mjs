// The replay viewer in a real browser: Debian's Chromium, headless, driven by puppeteer-core. It runs
// the paper's scenario with --trace, serves it with `hexswarm view`, and checks what the page shows
// against the trace itself (replayed here, independently of the viewer's code): the step, coverage and
// networks at a step, a robot's colour at its pixel, an explored cell's colour, the belief overlay of a
// clicked robot, playing and the keyboard, the server's refusals, a compare's directory as a list of
// runs, the self-contained file, and a buried civilian's hit points.
// Usage: node --test tests/browser/viewer.test.mjs   (HEXSWARM_BINARY names the binary)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gunzipSync } from 'node:zlib';
import http from 'node:http';
import puppeteer from 'puppeteer-core';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const binary = process.env.HEXSWARM_BINARY || join(root, 'build', 'hexswarm');
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const STEP = 300;  // the step the checks look at: mid-run on the paper's map
let ROBOT;  // a robot standing alone on its cell at STEP (robots may share a cell)

let work, server, url, browser, trace;

function replay(upTo) {
  // The truth and every traced belief after the frame whose step is upTo, from the trace's changes.
  const cells = new Uint8Array(trace.header.width * trace.header.height);
  for (const c of trace.header.blocked) cells[c] = 3;
  const beliefs = new Map(trace.header.beliefs.map((r) => [r, new Set()]));
  const robots = [];
  for (const f of trace.frames) {
    for (const [c, s] of f.cells) cells[c] = s;
    for (const m of f.robots) robots[m[0]] = m.slice(1);
    for (const [r, change] of Object.entries(f.beliefs || {}))
      for (const c of change.explored || []) beliefs.get(Number(r)).add(c);
    if (f.t === upTo) return { frame: f, cells, robots, beliefs };
  }
  throw new Error(`no frame at step ${upTo}`);
}

function get(path) {
  // A raw request, the path sent as written (no normalisation of .. by a client library).
  return new Promise((resolve, reject) => {
    const u = new URL(url);
    http.get({ host: u.hostname, port: u.port, path }, (res) => {
      res.resume();
      resolve(res.statusCode);
    }).on('error', reject);
  });
}

before(async () => {
  work = mkdtempSync(join(tmpdir(), 'hexswarm-viewer-'));
  execFileSync(binary, ['run', join(root, 'scenarios', 'paper_fig4.yaml'), '--trace', '--out', join(work, 'run')]);
  const lines = gunzipSync(readFileSync(join(work, 'run', 'trace.jsonl.gz'))).toString().split('\n').filter(Boolean);
  trace = { header: JSON.parse(lines[0]), frames: lines.slice(1).map((l) => JSON.parse(l)) };
  const { robots } = replay(STEP);
  ROBOT = robots.findIndex((m, r) => robots.every((o, k) => k === r || o[0] !== m[0]));
  server = spawn(binary, ['view', join(work, 'run')], { stdio: ['ignore', 'pipe', 'inherit'] });
  url = await new Promise((resolve) => server.stdout.once('data', (d) => resolve(d.toString().trim())));
  browser = await puppeteer.launch({ executablePath: chromium, headless: true, args: ['--no-sandbox'] });
});

after(async () => {
  await browser?.close();
  server?.kill('SIGINT');
  rmSync(work, { recursive: true, force: true });
});

async function open(address) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1200, height: 800 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(address);
  await page.waitForFunction(() => window.viewer && window.viewer.cells !== null);
  page.errors = errors;
  return page;
}

async function seekWithTimeline(page, index) {
  await page.$eval('#timeline', (el, i) => {
    el.value = String(i);
    el.dispatchEvent(new Event('input'));
  }, index);
}

const pixel = (page, x, y) =>
  page.evaluate((px, py) => Array.from(document.getElementById('map').getContext('2d').getImageData(px, py, 1, 1).data.slice(0, 3)), x, y);

test('at a step the page shows the trace: step, coverage, networks, a robot and a cell in their colours', async () => {
  const page = await open(url);
  await seekWithTimeline(page, STEP);
  const { frame, cells, robots } = replay(STEP);
  assert.equal(await page.$eval('#tick', (e) => e.textContent), String(STEP));
  assert.equal(Number(await page.$eval('#coverage', (e) => e.dataset.value)), frame.explored);
  assert.equal(await page.$eval('#networks', (e) => e.textContent), String(frame.networks));
  const palette = await page.evaluate(() => PALETTE);
  // A robot's centre is drawn in its activity's colour.
  const [rx, ry] = await page.evaluate((r) => window.viewer.robotPixel(r), ROBOT);
  assert.deepEqual(await pixel(page, Math.round(rx), Math.round(ry)), palette.activity[robots[ROBOT][1]]);
  // An explored cell nobody stands on is drawn in the explored colour.
  const occupied = new Set(robots.map((m) => m[0]));
  const cell = cells.findIndex((s, c) => s === 2 && !occupied.has(c));
  const [cx, cy] = await page.evaluate((c) => window.viewer.cellPixel(c), cell);
  assert.deepEqual(await pixel(page, Math.round(cx), Math.round(cy)), palette.cells[2]);
  // The state shown is the trace's, whether the seek found its keyframe built or built it, and after
  // the background has built every keyframe and a seek to the end.
  assert.deepEqual(await page.evaluate(() => Array.from(window.viewer.cells)), Array.from(cells));
  await page.waitForFunction(() => window.viewer.keyframesBuilt());
  await page.keyboard.press('End');
  await seekWithTimeline(page, STEP);
  assert.deepEqual(await page.evaluate(() => Array.from(window.viewer.cells)), Array.from(cells));
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('clicking a robot overlays exactly the cells its belief holds as explored', async () => {
  const page = await open(url);
  await seekWithTimeline(page, STEP);
  const [x, y] = await page.evaluate((r) => window.viewer.robotPixel(r), ROBOT);
  const box = await (await page.$('#map')).boundingBox();
  await page.mouse.click(box.x + x, box.y + y);
  assert.equal(await page.evaluate(() => window.viewer.selected), ROBOT);
  // Clicking where two robots stand takes one, then the other.
  const { robots } = replay(STEP);
  const shared = robots.findIndex((m, r) => robots.some((o, k) => k !== r && o[0] === m[0]));
  if (shared >= 0) {
    const [sx, sy] = await page.evaluate((r) => window.viewer.robotPixel(r), shared);
    await page.mouse.click(box.x + sx, box.y + sy);
    const first = await page.evaluate(() => window.viewer.selected);
    await page.mouse.click(box.x + sx, box.y + sy);
    const second = await page.evaluate(() => window.viewer.selected);
    assert.notEqual(first, second);
    assert.equal(robots[first][0], robots[second][0]);
  }
  await page.mouse.click(box.x + x, box.y + y);
  const shown = (await page.evaluate(() => window.viewer.beliefCells())).sort((a, b) => a - b);
  const expected = [...replay(STEP).beliefs.get(ROBOT)].sort((a, b) => a - b);
  assert.ok(expected.length > 0 && expected.length < 400, 'a mid-run belief');
  assert.deepEqual(shown, expected);
  assert.match(await page.$eval('#robot-info', (e) => e.textContent), new RegExp(`^robot ${ROBOT}, robot`));
  // Its path: the cells it stood on over the last 100 steps, from the trace.
  const path = [];
  for (let t = STEP - 100; t <= STEP; ++t) {
    const cell = replay(t).robots[ROBOT][0];
    if (path[path.length - 1] !== cell) path.push(cell);
  }
  assert.ok(path.length > 2, 'a robot that moved');
  assert.deepEqual(await page.evaluate((r) => window.viewer.trail(r, window.viewer.index).map((m) => m[0]), ROBOT), path);
  await page.close();
});

test('playing advances time and draws frames; the keyboard steps, jumps and shows the help', async () => {
  const page = await open(url);
  const drawn = await page.evaluate(() => window.viewer.drawn);
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.viewer.index >= 10);
  await page.keyboard.press('Space');
  assert.ok((await page.evaluate(() => window.viewer.drawn)) > drawn + 5);
  const at = await page.evaluate(() => window.viewer.index);
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.evaluate(() => window.viewer.index), at + 1);
  await page.keyboard.press('End');
  assert.equal(await page.evaluate(() => window.viewer.index), trace.frames.length - 1);
  await page.keyboard.press('Home');
  assert.equal(await page.$eval('#tick', (e) => e.textContent), '0');
  assert.equal(await page.$eval('#help', (e) => e.hidden), true);
  await page.keyboard.type('?');
  assert.equal(await page.$eval('#help', (e) => e.hidden), false);
  await page.close();
});

test('the server serves nothing outside the viewer and the directory', async () => {
  symlinkSync('/etc', join(work, 'run', 'outside'));
  assert.equal(await get('/data/trace.jsonl.gz'), 200);
  assert.equal(await get('/data/../../../etc/passwd'), 404);
  assert.equal(await get('/data/%2e%2e/%2e%2e/etc/passwd'), 404);
  assert.equal(await get('/data/..%2f..%2fetc%2fpasswd'), 404);
  assert.equal(await get('/data//etc/passwd'), 404);
  assert.equal(await get('/data/outside/passwd'), 403);
  assert.equal(await get('/etc/passwd'), 404);
  assert.equal(await get('/../../etc/passwd'), 404);
});

test('a compare directory opens as a list of its runs, each of which opens', async () => {
  const dir = join(work, 'compare');
  execFileSync(binary, ['compare', join(root, 'scenarios', 'paper_fig4.yaml'), '--runs', '1', '--trace', '--out', dir]);
  const list = spawn(binary, ['view', dir], { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const address = await new Promise((resolve) => list.stdout.once('data', (d) => resolve(d.toString().trim())));
    const page = await browser.newPage();
    await page.goto(address);
    await page.waitForSelector('#runs a');
    const runs = await page.$$eval('#runs a', (as) => as.map((a) => a.textContent));
    assert.deepEqual(runs, ['traces/frontier-s1', 'traces/gebea-s1', 'traces/parallel_alignment-s1']);
    await Promise.all([page.waitForNavigation(), page.click('#runs a:nth-of-type(2)')]);
    await page.waitForFunction(() => window.viewer && window.viewer.drawn > 0);
    assert.match(await page.$eval('#title', (e) => e.textContent), /\/ gebea \(grid, seed 1\)/);
    await page.close();
  } finally {
    list.kill('SIGINT');
  }
});

test('the self-contained file opens from file:// and shows the same', async () => {
  const file = join(work, 'paper.html');
  execFileSync(binary, ['view', join(work, 'run'), '--html', file]);
  assert.ok(existsSync(file));
  const page = await open('file://' + file);
  await seekWithTimeline(page, STEP);
  const { frame } = replay(STEP);
  assert.equal(await page.$eval('#tick', (e) => e.textContent), String(STEP));
  assert.equal(Number(await page.$eval('#coverage', (e) => e.dataset.value)), frame.explored);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a buried civilian alive carries a bar of its hit points below its ring', async () => {
  const dir = join(work, 'civilians');
  execFileSync(binary, ['run', join(root, 'scenarios', 'rcrs', 'test_civilians.yaml'), '--trace', '--out', dir]);
  const file = join(work, 'civilians.html');
  execFileSync(binary, ['view', dir, '--html', file]);
  const lines = gunzipSync(readFileSync(join(dir, 'trace.jsonl.gz'))).toString().split('\n').filter(Boolean);
  const step = 50;
  const frame = lines.slice(1).map((l) => JSON.parse(l)).find((f) => f.t === step);
  const rescue = frame.tasks.find((t) => t.length > 4 && t[4] > 0);
  assert.ok(rescue, 'a civilian alive at step 50');
  const page = await open('file://' + file);
  await seekWithTimeline(page, step);
  const palette = await page.evaluate(() => PALETTE);
  const [cx, cy] = await page.evaluate((c) => window.viewer.cellPixel(c), rescue[0]);
  const [nx] = await page.evaluate((c) => window.viewer.cellPixel(c), rescue[0] + 1);  // its east neighbour
  const R = Math.abs(nx - cx) / Math.sqrt(3);
  // The bar's left end, inside it: the share of hit points left starts there.
  const [x, y] = [Math.round(cx - 0.7 * R + 2), Math.round(cy + 0.8 * R + Math.max(2, 0.2 * R) / 2)];
  assert.deepEqual(await pixel(page, x, y), palette.health);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a burning building carries a hexagon of its fire, drawn on its cell as the frames draw it', async () => {
  const dir = join(work, 'fire');
  execFileSync(binary, ['run', join(root, 'scenarios', 'rcrs', 'test_disaster.yaml'), '--trace', '--out', dir]);
  const file = join(work, 'fire.html');
  execFileSync(binary, ['view', dir, '--html', file]);
  const lines = gunzipSync(readFileSync(join(dir, 'trace.jsonl.gz'))).toString().split('\n').filter(Boolean);
  assert.equal(JSON.parse(lines[0]).fire, true);
  // Replay the fire's changes to step 20 and pick a building burning then.
  const step = 20, burning = new Map();
  for (const f of lines.slice(1).map((l) => JSON.parse(l))) {
    if (f.t > step) break;
    for (const [c, m] of f.fire) burning.set(c, m);
  }
  const alight = [...burning].find(([, m]) => m === 1);
  assert.ok(alight, 'a building burning at step 20');
  const page = await open('file://' + file);
  await seekWithTimeline(page, step);
  const palette = await page.evaluate(() => PALETTE);
  const [cx, cy] = await page.evaluate((c) => window.viewer.cellPixel(c), alight[0]);
  assert.deepEqual(await pixel(page, Math.round(cx), Math.round(cy)), palette.fire[1]);
  assert.deepEqual(page.errors, []);
  await page.close();
});
