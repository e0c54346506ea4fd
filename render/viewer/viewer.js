// hexswarm's replay viewer: reads a run's trace (docs/trace.md), draws it as the PNG frames do, and
// shows what a chosen robot believes against the truth. No framework and no build step: served by
// `hexswarm view DIR`, or inlined with the trace by `hexswarm view DIR --html FILE`.
'use strict';

const KEYFRAME_EVERY = 64;  // frames between stored states, so that a seek replays at most 63 frames
const PARSED_KEPT = 256;     // parsed frames kept for drawing and stepping; the rest stay text until shown
const TRAIL = 100;           // frames of a selected robot's path drawn behind it
const SQRT3 = Math.sqrt(3);

// A trace is kept as its lines of text and parsed a frame at a time when first needed: parsing every
// frame up front is most of the time a large trace takes to open. The states at every 64th frame
// (keyframes) are built in the background after the first frame is drawn, and on demand by a seek.
const V = {
  header: null, lines: [], explored: null, count: 0, keyframes: [],
  index: 0, cells: null, robots: [], beliefs: new Map(), tables: new Map(),
  playing: false, selected: -1, drawn: 0,
  view: { scale: 10, ox: 0, oy: 0 },
};
window.viewer = V;  // for the browser tests and the curious

const $ = (id) => document.getElementById(id);
const css = (c) => `rgb(${c[0]},${c[1]},${c[2]})`;

// ---- loading ----

// The trace's gzip bytes as a stream and their size: the copy inlined in a self-contained file, or the
// run's file from the server (null: the directory's list of runs is shown instead).
async function traceBytes() {
  const embedded = document.getElementById('trace-data');
  if (embedded) {
    const bytes = Uint8Array.from(atob(embedded.textContent.trim()), (c) => c.charCodeAt(0));
    return { stream: new Blob([bytes]).stream(), size: bytes.length };
  }
  const params = new URLSearchParams(location.search);
  let run = params.get('run');
  if (!run) {
    const runs = await (await fetch('runs.json')).json();
    if (runs.length === 0) throw new Error('no trace.jsonl.gz in this directory: run with --trace');
    if (runs.length > 1) return listRuns(runs);
    run = runs[0];
  }
  const response = await fetch('data/' + run.split('/').map(encodeURIComponent).join('/'));
  if (!response.ok) throw new Error(`${run}: ${response.status}`);
  return { stream: response.body, size: Number(response.headers.get('Content-Length')) || 0 };
}

// A compare or sweep directory: a list of its runs to pick from.
function listRuns(runs) {
  const box = $('runs');
  box.hidden = false;
  box.innerHTML = '<b>Runs</b>';
  for (const run of runs) {
    const a = document.createElement('a');
    a.href = '?run=' + encodeURIComponent(run);
    a.textContent = run.replace(/\/?trace\.jsonl\.gz$/, '') || '.';
    box.appendChild(a);
  }
  return null;
}

// The decompressed trace's lines, read as a stream (a large trace is never one string), with the
// share of the bytes read so far reported as it goes.
async function readLines({ stream, size }, progress) {
  let read = 0;
  const counted = stream.pipeThrough(new TransformStream({
    transform(chunk, out) {
      read += chunk.length;
      out.enqueue(chunk);
    },
  }));
  const text = counted.pipeThrough(new DecompressionStream('gzip')).pipeThrough(new TextDecoderStream()).getReader();
  const lines = [];
  let pending = [];  // the pieces of a line that runs over chunks
  for (;;) {
    const { done, value } = await text.read();
    if (done) break;
    let from = 0;
    for (let at = value.indexOf('\n'); at >= 0; at = value.indexOf('\n', from)) {
      pending.push(value.slice(from, at));
      const line = pending.join('');
      if (line.length > 0) lines.push(line);
      pending = [];
      from = at + 1;
    }
    if (from < value.length) pending.push(value.slice(from));
    if (size > 0) progress(read / size);
  }
  const last = pending.join('');
  if (last.length > 0) lines.push(last);
  return lines;
}

function ingest(lines) {
  V.header = JSON.parse(lines[0]);
  V.lines = lines.slice(1);
  V.count = V.lines.length;
  // Each frame's coverage, for the chart, read off the line's head without parsing the rest of it.
  V.explored = new Float64Array(V.count);
  V.lines.forEach((l, i) => (V.explored[i] = Number(/"explored":([^,}]+)/.exec(l.slice(0, 200))[1])));
  const h = V.header;
  const cells = new Uint8Array(h.width * h.height);
  for (const c of h.blocked) cells[c] = 3;
  builder.state = {
    cells,
    fire: new Uint8Array(cells.length),
    robots: new Array(h.robots),
    beliefs: new Map(h.beliefs.map((r) => [r, new Uint8Array(cells.length)])),
    tables: new Map(h.beliefs.map((r) => [r, new Map()])),
  };
  builder.next = 0;
  V.keyframes = [];
  buildKeyframes(0);
  $('timeline').max = V.count - 1;
  $('title').textContent = `${h.scenario} / ${h.strategy} (${h.level}, seed ${h.seed})`;
  legend();
}

// Frame i, parsed; the most recently used are kept.
const parsed = new Map();
function frame(i) {
  let f = parsed.get(i);
  if (f) {
    parsed.delete(i);  // to the back of the queue
  } else {
    f = JSON.parse(V.lines[i]);
    if (parsed.size >= PARSED_KEPT) parsed.delete(parsed.keys().next().value);
  }
  parsed.set(i, f);
  return f;
}

// A frame's changes applied to a state {cells, robots, beliefs, tables}; a robot is [cell, activity,
// period, failed, target(, x, y, heading)].
function apply(f, state) {
  for (const [c, s] of f.cells) state.cells[c] = s;
  for (const [c, m] of f.fire || []) state.fire[c] = m;
  for (const m of f.robots) state.robots[m[0]] = m.slice(1);
  if (!f.beliefs) return;
  for (const [r, change] of Object.entries(f.beliefs)) {
    const b = state.beliefs.get(Number(r));
    for (const c of change.explored || []) b[c] = 1;
    for (const c of change.forgotten || []) b[c] = 0;
    const t = state.tables.get(Number(r));
    for (const e of change.table || []) t.set(e[0], e);
  }
}

function snapshot(state) {
  return {
    cells: state.cells.slice(),
    fire: state.fire.slice(),
    robots: state.robots.slice(),
    beliefs: new Map([...state.beliefs].map(([r, b]) => [r, b.slice()])),
    tables: new Map([...state.tables].map(([r, t]) => [r, new Map(t)])),
  };
}

// Keyframes are built in order by replaying the frames once: up to keyframe k now (a seek needs it), or
// for a few milliseconds at a time in the background until all are built.
const builder = { state: null, next: 0 };
function buildKeyframes(k, until = Infinity) {
  while (V.keyframes.length <= k && builder.next < V.count && performance.now() < until) {
    apply(JSON.parse(V.lines[builder.next]), builder.state);  // not kept: it would push out what is drawn
    if (builder.next % KEYFRAME_EVERY === 0) V.keyframes.push(snapshot(builder.state));
    ++builder.next;
  }
}
function buildInBackground() {
  buildKeyframes(Infinity, performance.now() + 12);
  if (builder.next < V.count) setTimeout(buildInBackground, 0);
}
V.keyframesBuilt = () => builder.next >= V.count;

// The state after frame i: the keyframe at or before it, then the frames between.
function stateAt(i) {
  const k = Math.floor(i / KEYFRAME_EVERY);
  buildKeyframes(k);
  const s = snapshot(V.keyframes[k]);
  for (let j = k * KEYFRAME_EVERY + 1; j <= i; ++j) apply(frame(j), s);
  return s;
}

function seek(i) {
  i = Math.max(0, Math.min(V.count - 1, i));
  const s = stateAt(i);
  V.index = i;
  V.cells = s.cells;
  V.fire = s.fire;
  V.robots = s.robots;
  V.beliefs = s.beliefs;
  V.tables = s.tables;
  $('timeline').value = i;
  draw();
}
V.seek = seek;

// Where robot r was over the last TRAIL frames up to frame i, oldest first: its marks ([cell, ...,
// pose]), one per change of cell or pose.
// The last one worked out is kept: a frame is redrawn many times over (every move of a drag).
const trailKept = { r: -1, i: -1, marks: null };
function trail(r, i) {
  if (trailKept.r === r && trailKept.i === i) return trailKept.marks;
  const from = Math.max(0, i - TRAIL), k = Math.floor(from / KEYFRAME_EVERY);
  buildKeyframes(k);
  let mark = V.keyframes[k].robots[r];
  const marks = [];
  for (let j = k * KEYFRAME_EVERY; j <= i; ++j) {
    if (j > k * KEYFRAME_EVERY) for (const m of frame(j).robots) if (m[0] === r) mark = m.slice(1);
    const last = marks[marks.length - 1];
    if (j >= from && !(last && last[0] === mark[0] && last[5] === mark[5] && last[6] === mark[6])) marks.push(mark);
  }
  Object.assign(trailKept, { r, i, marks });
  return marks;
}
V.trail = trail;

// ---- geometry ----

function centre(c) {
  const w = V.header.width;
  const col = c % w, row = Math.floor(c / w);
  return [V.view.ox + V.view.scale * SQRT3 * (col + 0.5 * (row & 1)), V.view.oy + V.view.scale * 1.5 * row];
}

// A robot's point: its pose at the motion level (cell radii from cell 0's centre), else its cell's centre.
function markPoint(m) {
  if (m.length > 5) return [V.view.ox + V.view.scale * m[5], V.view.oy + V.view.scale * m[6]];
  return centre(m[0]);
}
const robotPoint = (r) => markPoint(V.robots[r]);
V.cellPixel = centre;
V.robotPixel = robotPoint;

function fit() {
  const canvas = $('map');
  const h = V.header;
  const w = (h.width + 0.5) * SQRT3, ht = 1.5 * h.height + 0.5;
  V.view.scale = 0.97 * Math.min(canvas.width / w, canvas.height / ht);  // a margin round the map
  V.view.ox = (canvas.width - V.view.scale * (w - SQRT3)) / 2;
  V.view.oy = (canvas.height - V.view.scale * (ht - 2)) / 2;
}

// ---- drawing ----

// A hexagon added to the current path.
function hexagonPath(ctx, x, y, r) {
  ctx.moveTo(x, y + r);
  for (let i = 1; i < 6; ++i) {
    const a = Math.PI / 2 + (Math.PI / 3) * i;
    ctx.lineTo(x + r * Math.cos(a), y + r * Math.sin(a));
  }
  ctx.closePath();
}

function hexagon(ctx, x, y, r) {
  ctx.beginPath();
  hexagonPath(ctx, x, y, r);
}

// The cells are drawn on a layer of their own, kept between frames: a frame that follows the one drawn
// repaints only the cells it changed (a million cells cannot be redrawn 30 times a second).
const layer = { canvas: document.createElement('canvas'), key: '', index: -1 };

// Items drawn grouped by colour, one path (or one fillStyle) per colour: with thousands of robots and a
// million cells, a path or a colour change per shape costs more than the shapes. colourOf(item) gives a
// key into `colours` (or undefined to skip the item), shape(item) adds it to the path or draws it.
function byColour(ctx, items, colourOf, colours, shape, paint) {
  const groups = new Map();
  for (const item of items) {
    const key = colourOf(item);
    if (key === undefined) continue;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(item);
  }
  for (const [key, group] of groups) {
    ctx.fillStyle = ctx.strokeStyle = css(colours[key]);
    ctx.beginPath();
    for (const item of group) shape(item);
    paint();
  }
}

// The cells listed, in their states' colours; those outside the canvas are skipped.
function paintCellList(ctx, cells) {
  const R = V.view.scale, W = layer.canvas.width, H = layer.canvas.height;
  const visible = (c) => {
    const [x, y] = centre(c);
    return x >= -R && y >= -R && x <= W + R && y <= H + R ? V.cells[c] : undefined;
  };
  // Below a few pixels a hexagon is a dot: a square covers it (and is an order of magnitude faster).
  const small = R < 2.5;
  const listed = Array.from(cells);
  byColour(ctx, listed, visible, PALETTE.cells, (c) => {
    const [x, y] = centre(c);
    if (small) ctx.fillRect(x - R, y - R, 2 * R, 2 * R);
    else hexagonPath(ctx, x, y, R * 0.94);
  }, () => small || ctx.fill());
  // A building's fire, a hexagon inside its cell as the frames draw it.
  byColour(ctx, listed, (c) => (visible(c) !== undefined && V.fire[c] ? V.fire[c] : undefined), PALETTE.fire, (c) => {
    const [x, y] = centre(c);
    if (small) ctx.fillRect(x - 0.7 * R, y - 0.7 * R, 1.4 * R, 1.4 * R);
    else hexagonPath(ctx, x, y, R * 0.7);
  }, () => small || ctx.fill());
}

function paintRubble(ctx) {
  ctx.fillStyle = css(PALETTE.rubble);
  for (const piece of V.header.rubble || []) {
    ctx.beginPath();
    for (let k = 0; k + 1 < piece.length; k += 2)
      ctx.lineTo(V.view.ox + V.view.scale * piece[k], V.view.oy + V.view.scale * piece[k + 1]);
    ctx.closePath();
    ctx.fill();
  }
}

// Each robot's network this frame (connected components of the radio links), for colouring the links.
function networks(f) {
  const parent = V.robots.map((_, r) => r);
  const find = (r) => (parent[r] === r ? r : (parent[r] = find(parent[r])));
  for (let k = 0; k + 1 < f.links.length; k += 2) parent[find(f.links[k])] = find(f.links[k + 1]);
  const id = new Map();
  return V.robots.map((_, r) => {
    const root = find(r);
    if (!id.has(root)) id.set(root, id.size);
    return id.get(root);
  });
}

function paintCells(canvas) {
  const key = [canvas.width, canvas.height, V.view.scale, V.view.ox, V.view.oy].join();
  const ctx = layer.canvas.getContext('2d');
  if (key === layer.key && layer.index === V.index - 1) {
    const f = frame(V.index);
    paintCellList(ctx, [...f.cells, ...(f.fire || [])].map(([c]) => c));
  } else if (key !== layer.key || layer.index !== V.index) {
    layer.canvas.width = canvas.width;
    layer.canvas.height = canvas.height;
    ctx.fillStyle = css(PALETTE.background);
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    paintCellList(ctx, V.cells.keys());
  }
  if (V.header.rubble && layer.index !== V.index) paintRubble(ctx);
  layer.key = key;
  layer.index = V.index;
}

function draw() {
  const canvas = $('map'), ctx = canvas.getContext('2d');
  const f = frame(V.index), h = V.header, R = V.view.scale;
  paintCells(canvas);
  ctx.drawImage(layer.canvas, 0, 0);
  // Radio links, each network in a colour of its own (robot 0's in the frames' link colour).
  const network = networks(f);
  const colours = [PALETTE.link, ...PALETTE.group];
  ctx.lineWidth = Math.max(1, R * 0.12);
  const links = Array.from({ length: f.links.length / 2 }, (_, k) => 2 * k);
  byColour(ctx, links, (k) => network[f.links[k]] % colours.length, colours, (k) => {
    ctx.moveTo(...robotPoint(f.links[k]));
    ctx.lineTo(...robotPoint(f.links[k + 1]));
  }, () => ctx.stroke());
  for (const t of f.tasks || []) {
    const [x, y] = centre(t[0]);
    hexagon(ctx, x, y, R * 0.8);
    ctx.strokeStyle = css(PALETTE.task[t[1]]);
    ctx.lineWidth = Math.max(1.5, R * 0.15);
    ctx.stroke();
    if (t.length > 4) {  // a buried civilian: a bar of its hit points left below the ring, as the frames draw it
      const half = 0.7 * R, top = y + 0.8 * R, height = Math.max(2, 0.2 * R);
      ctx.fillStyle = css(PALETTE.health_lost);
      ctx.fillRect(x - half, top, 2 * half, height);
      ctx.fillStyle = css(PALETTE.health);
      ctx.fillRect(x - half, top, 2 * half * Math.min(1, Math.max(0, t[4] / 10000)), height);
    }
  }
  if (V.selected >= 0) {
    drawBelief(ctx);
    drawPath(ctx);
  }
  // Robots: a disc in its activity's colour, a square in the failed colour once failed; ringed in its
  // group's colour when there are several groups, in white when selected.
  const size = Math.max(3, R * 0.45), ring = Math.max(1.5, R * 0.12);
  const disc = (r) => {
    const [x, y] = robotPoint(r);
    ctx.moveTo(x + size, y);
    ctx.arc(x, y, size, 0, 2 * Math.PI);
  };
  byColour(ctx, V.robots.keys(), (r) => (V.robots[r][3] ? undefined : V.robots[r][1]), PALETTE.activity, disc,
    () => ctx.fill());
  byColour(ctx, V.robots.keys(), (r) => (V.robots[r][3] ? 0 : undefined), [PALETTE.failed], (r) => {
    const [x, y] = robotPoint(r);
    ctx.rect(x - size, y - size, 2 * size, 2 * size);
  }, () => ctx.fill());
  const several = h.groups.length > 1;
  const ringColours = [[255, 255, 255], ...PALETTE.group];
  ctx.lineWidth = ring;
  byColour(ctx, V.robots.keys(), (r) => {
    if (V.robots[r][3]) return undefined;
    if (r === V.selected) return 0;
    return several ? 1 + (h.robot_groups[r] % PALETTE.group.length) : undefined;
  }, ringColours, (r) => {
    const [x, y] = robotPoint(r);
    ctx.moveTo(x + size + ring, y);
    ctx.arc(x, y, size + ring, 0, 2 * Math.PI);
  }, () => ctx.stroke());
  hud(f);
  chart();
  ++V.drawn;
}

// The selected robot's belief against the truth: a dot where it knows a cell explored, a cross where a
// cell is explored but it has not heard so; and the robots it lists, a ring where it believes each is
// with a line to where it is, labelled with how many steps old that entry is.
function drawBelief(ctx) {
  const belief = V.beliefs.get(V.selected);
  if (!belief) return;
  const R = V.view.scale, f = frame(V.index);
  ctx.lineWidth = Math.max(1, R * 0.1);
  for (let c = 0; c < V.cells.length; ++c) {
    const truth = V.cells[c] === 2 || V.cells[c] === 4;
    if (!belief[c] && !truth) continue;
    const [x, y] = centre(c);
    if (belief[c]) {
      ctx.fillStyle = truth ? 'rgba(255,255,255,0.85)' : 'rgba(255,60,60,0.95)';
      ctx.beginPath();
      ctx.arc(x, y, R * 0.18, 0, 2 * Math.PI);
      ctx.fill();
    } else {
      ctx.strokeStyle = 'rgba(255,230,80,0.9)';
      ctx.beginPath();
      ctx.moveTo(x - R * 0.25, y - R * 0.25);
      ctx.lineTo(x + R * 0.25, y + R * 0.25);
      ctx.moveTo(x + R * 0.25, y - R * 0.25);
      ctx.lineTo(x - R * 0.25, y + R * 0.25);
      ctx.stroke();
    }
  }
  ctx.font = `${Math.max(9, R * 0.6)}px sans-serif`;
  for (const e of V.tables.get(V.selected).values()) {
    const [r, cell, , heard, , , listed] = e;
    if (r === V.selected || !listed || cell < 0) continue;
    const [bx, by] = centre(cell), [tx, ty] = robotPoint(r);
    ctx.strokeStyle = 'rgba(255,255,255,0.7)';
    ctx.beginPath();
    ctx.arc(bx, by, R * 0.6, 0, 2 * Math.PI);
    ctx.moveTo(bx, by);
    ctx.lineTo(tx, ty);
    ctx.stroke();
    ctx.fillStyle = '#ffffff';
    ctx.fillText(String(f.t - heard), bx + R * 0.6, by - R * 0.6);
  }
}

// The selected robot's path: where it was over the last TRAIL frames, and a dashed line on to
// its target.
function drawPath(ctx) {
  const r = V.selected, R = V.view.scale;
  ctx.lineWidth = Math.max(1.5, R * 0.15);
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.beginPath();
  for (const m of trail(r, V.index)) ctx.lineTo(...markPoint(m));
  ctx.lineTo(...robotPoint(r));
  ctx.stroke();
  const target = V.robots[r][4];
  if (target < 0) return;
  ctx.setLineDash([R * 0.3, R * 0.3]);
  ctx.beginPath();
  ctx.moveTo(...robotPoint(r));
  ctx.lineTo(...centre(target));
  ctx.stroke();
  ctx.setLineDash([]);
}

// The cells the selected robot believes explored (for the tests, and the panel's count).
V.beliefCells = () => {
  const b = V.beliefs.get(V.selected);
  return b ? [...b.keys()].filter((c) => b[c]) : [];
};

const ACTIVITY = ['idle', 'exploring', 'moving', 'waiting'];
const PERIOD = ['exploring', 'arriving', 'planning', 'approaching', 'solving'];

function hud(f) {
  $('tick').textContent = f.t;
  $('coverage').textContent = (100 * f.explored).toFixed(1) + '%';
  $('coverage').dataset.value = f.explored;
  $('networks').textContent = f.networks;
  $('seconds').textContent = f.seconds !== undefined ? `${f.seconds.toFixed(1)} s` : '';
  const info = $('robot-info');
  if (V.selected < 0) {
    info.textContent = 'Click a robot to see what it believes.';
    return;
  }
  const r = V.selected, m = V.robots[r], h = V.header, w = h.width;
  const cell = (c) => (c < 0 ? 'none' : `(${c % w}, ${Math.floor(c / w)})`);
  let text = `robot ${r}, ${h.groups[h.robot_groups[r]]}\n` +
    `${m[3] ? 'failed' : ACTIVITY[m[1]]}, period ${PERIOD[m[2]]}\ncell ${cell(m[0])}, target ${cell(m[4])}\n` +
    `path: its last ${TRAIL} frames (line), on to its target (dashes)\n`;
  const belief = V.beliefs.get(r);
  if (!belief) {
    text += '\nThe trace holds no belief of this robot (--trace-beliefs).';
  } else {
    let known = 0, unheard = 0;
    for (let c = 0; c < V.cells.length; ++c) {
      const truth = V.cells[c] === 2 || V.cells[c] === 4;
      known += belief[c] && truth;
      unheard += !belief[c] && truth;
    }
    const listed = [...V.tables.get(r).values()].filter((e) => e[6] && e[0] !== r).length;
    text += `\nbelieves explored: ${known} cells (dot)\nexplored, not heard of: ${unheard} (cross)\n` +
      `lists ${listed} robots (ring: where it believes; line: where it is; number: steps old)`;
  }
  info.textContent = text;
}

function chart() {
  const canvas = $('chart'), ctx = canvas.getContext('2d');
  const n = V.count, W = canvas.width, H = canvas.height;
  ctx.fillStyle = '#1c1f27';
  ctx.fillRect(0, 0, W, H);
  ctx.strokeStyle = css(PALETTE.cells[2]);
  ctx.lineWidth = 2;
  ctx.beginPath();
  const step = Math.max(1, Math.floor(n / W));
  for (let i = 0; i < n; i += step) ctx.lineTo((i / Math.max(1, n - 1)) * W, H - 4 - V.explored[i] * (H - 8));
  ctx.stroke();
  const x = (V.index / Math.max(1, n - 1)) * W;
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(x, 0);
  ctx.lineTo(x, H);
  ctx.stroke();
  ctx.fillStyle = '#ebebeb';
  ctx.fillText('coverage', 6, 12);
}

function legend() {
  const rows = [['unknown', PALETTE.cells[0]], ['being explored', PALETTE.cells[1]], ['explored', PALETTE.cells[2]],
    ['blocked', PALETTE.cells[3]], ['explored again', PALETTE.cells[4]],
    ...ACTIVITY.map((a, i) => ['robot ' + a, PALETTE.activity[i]])];
  if (V.header.fire)
    rows.push(['burning', PALETTE.fire[1]], ['put out', PALETTE.fire[2]], ['burnt out', PALETTE.fire[3]]);
  $('legend').innerHTML = rows.map(([t, c]) => `<div><i style="background:${css(c)}"></i>${t}</div>`).join('');
}

// ---- controls ----

let timer = null;
function play(on) {
  V.playing = on;
  $('play').textContent = on ? 'pause' : 'play';
  clearInterval(timer);
  if (!on) return;
  timer = setInterval(() => {
    if (V.index >= V.count - 1) return play(false);
    seekForward(1);
  }, 1000 / Number($('speed').value));
}

// One frame on without going back to a keyframe.
function seekForward(n) {
  const target = Math.min(V.count - 1, V.index + n);
  if (n !== 1 || target % KEYFRAME_EVERY === 0) return seek(target);
  apply(frame(target), V);
  V.index = target;
  $('timeline').value = target;
  draw();
}

function resize() {
  const canvas = $('map');
  canvas.width = canvas.clientWidth;
  canvas.height = canvas.clientHeight;
  fit();
  if (V.cells) draw();
}

// The robot under the pointer; robots can share a cell, so clicking the same place again takes the next.
function pick(event) {
  const rect = $('map').getBoundingClientRect();
  const x = event.clientX - rect.left, y = event.clientY - rect.top;
  const reach = Math.max(8, V.view.scale * 0.6);
  const near = V.robots.map((m, r) => [Math.hypot(...robotPoint(r).map((v, k) => v - [x, y][k])), r])
    .filter(([d]) => d <= reach)
    .sort((a, b) => a[0] - b[0] || a[1] - b[1])
    .map(([, r]) => r);
  const at = near.indexOf(V.selected);
  V.selected = near.length === 0 ? -1 : near[(at + 1) % near.length];
  draw();
}

function zoom(factor, x, y) {
  V.view.ox = x - (x - V.view.ox) * factor;
  V.view.oy = y - (y - V.view.oy) * factor;
  V.view.scale *= factor;
  draw();
}

function controls() {
  $('timeline').addEventListener('input', (e) => seek(Number(e.target.value)));
  $('play').addEventListener('click', () => play(!V.playing));
  $('step').addEventListener('click', () => seekForward(1));
  $('speed').addEventListener('change', () => play(V.playing));
  $('help-button').addEventListener('click', () => ($('help').hidden = !$('help').hidden));
  const canvas = $('map');
  let drag = null;
  canvas.addEventListener('mousedown', (e) => (drag = { x: e.clientX, y: e.clientY, moved: false }));
  canvas.addEventListener('mousemove', (e) => {
    if (!drag) return;
    V.view.ox += e.clientX - drag.x;
    V.view.oy += e.clientY - drag.y;
    drag.moved = drag.moved || Math.abs(e.clientX - drag.x) + Math.abs(e.clientY - drag.y) > 0;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (drag.moved) draw();
  });
  canvas.addEventListener('mouseup', (e) => {
    if (drag && !drag.moved) pick(e);
    drag = null;
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const rect = canvas.getBoundingClientRect();
    zoom(e.deltaY < 0 ? 1.2 : 1 / 1.2, e.clientX - rect.left, e.clientY - rect.top);
  });
  document.addEventListener('keydown', (e) => {
    const c = $('map');
    const keys = {
      ' ': () => play(!V.playing),
      ArrowRight: () => (e.shiftKey ? seek(V.index + 50) : seekForward(1)),
      ArrowLeft: () => seek(V.index - (e.shiftKey ? 50 : 1)),
      Home: () => seek(0),
      End: () => seek(V.count - 1),
      '+': () => zoom(1.25, c.width / 2, c.height / 2),
      '=': () => zoom(1.25, c.width / 2, c.height / 2),
      '-': () => zoom(0.8, c.width / 2, c.height / 2),
      0: () => (fit(), draw()),
      Escape: () => ((V.selected = -1), draw()),
      '?': () => ($('help').hidden = !$('help').hidden),
    };
    if (keys[e.key]) {
      e.preventDefault();
      keys[e.key]();
    }
  });
  window.addEventListener('resize', resize);
}

V.ready = (async () => {
  try {
    const bytes = await traceBytes();
    if (bytes === null) return;
    const info = $('robot-info');
    ingest(await readLines(bytes, (share) => (info.textContent = `Reading the trace: ${Math.round(100 * share)}%`)));
    info.textContent = '';
    controls();
    resize();
    seek(0);
    buildInBackground();
  } catch (error) {
    $('robot-info').textContent = 'Cannot open the trace: ' + error.message;
    throw error;
  }
})();
