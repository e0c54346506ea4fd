// hexswarm's replay viewer: reads a run's trace (docs/trace.md), draws it as the PNG frames do, and
// shows what a chosen robot believes against the truth. No framework and no build step: served by
// `hexswarm view DIR`, or inlined with the trace by `hexswarm view DIR --html FILE`.
'use strict';

const KEYFRAME_EVERY = 64;  // frames between stored states, so that a seek replays at most 63 frames
const SQRT3 = Math.sqrt(3);

const V = {
  header: null, frames: [], keyframes: [],
  index: 0, cells: null, robots: [], beliefs: new Map(), tables: new Map(),
  playing: false, selected: -1, drawn: 0,
  view: { scale: 10, ox: 0, oy: 0 },
};
window.viewer = V;  // for the browser tests and the curious

const $ = (id) => document.getElementById(id);
const css = (c) => `rgb(${c[0]},${c[1]},${c[2]})`;

// ---- loading ----

async function gunzipText(stream) {
  return new Response(stream.pipeThrough(new DecompressionStream('gzip'))).text();
}

async function traceText() {
  const embedded = document.getElementById('trace-data');
  if (embedded) {
    const bytes = Uint8Array.from(atob(embedded.textContent.trim()), (c) => c.charCodeAt(0));
    return gunzipText(new Blob([bytes]).stream());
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
  return gunzipText(response.body);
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

function ingest(text) {
  const lines = text.split('\n').filter((l) => l.length > 0);
  V.header = JSON.parse(lines[0]);
  V.frames = lines.slice(1).map((l) => JSON.parse(l));
  const h = V.header;
  const cells = new Uint8Array(h.width * h.height);
  for (const c of h.blocked) cells[c] = 3;
  const robots = new Array(h.robots);
  const beliefs = new Map(h.beliefs.map((r) => [r, new Uint8Array(cells.length)]));
  const tables = new Map(h.beliefs.map((r) => [r, new Map()]));
  const state = { cells, robots, beliefs, tables };
  V.keyframes = [];
  V.frames.forEach((f, i) => {
    apply(f, state);
    if (i % KEYFRAME_EVERY === 0) V.keyframes.push(snapshot(state));
  });
  $('timeline').max = V.frames.length - 1;
  $('title').textContent = `${h.scenario} / ${h.strategy} (${h.level}, seed ${h.seed})`;
  legend();
}

// A frame's changes applied to a state {cells, robots, beliefs, tables}; a robot is [cell, activity,
// period, failed, target(, x, y, heading)].
function apply(f, state) {
  for (const [c, s] of f.cells) state.cells[c] = s;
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
    robots: state.robots.slice(),
    beliefs: new Map([...state.beliefs].map(([r, b]) => [r, b.slice()])),
    tables: new Map([...state.tables].map(([r, t]) => [r, new Map(t)])),
  };
}

// The state after frame i: the keyframe at or before it, then the frames between.
function seek(i) {
  i = Math.max(0, Math.min(V.frames.length - 1, i));
  const k = Math.floor(i / KEYFRAME_EVERY);
  const s = snapshot(V.keyframes[k]);
  for (let j = k * KEYFRAME_EVERY + 1; j <= i; ++j) apply(V.frames[j], s);
  V.index = i;
  V.cells = s.cells;
  V.robots = s.robots;
  V.beliefs = s.beliefs;
  V.tables = s.tables;
  $('timeline').value = i;
  draw();
}
V.seek = seek;

// ---- geometry ----

function centre(c) {
  const w = V.header.width;
  const col = c % w, row = Math.floor(c / w);
  return [V.view.ox + V.view.scale * SQRT3 * (col + 0.5 * (row & 1)), V.view.oy + V.view.scale * 1.5 * row];
}

// A robot's point: its pose at the motion level (cell radii from cell 0's centre), else its cell's centre.
function robotPoint(r) {
  const m = V.robots[r];
  if (m.length > 5) return [V.view.ox + V.view.scale * m[5], V.view.oy + V.view.scale * m[6]];
  return centre(m[0]);
}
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

function hexagon(ctx, x, y, r) {
  ctx.beginPath();
  for (let i = 0; i < 6; ++i) {
    const a = Math.PI / 2 + (Math.PI / 3) * i;
    ctx.lineTo(x + r * Math.cos(a), y + r * Math.sin(a));
  }
  ctx.closePath();
}

// The cells are drawn on a layer of their own, kept between frames: a frame that follows the one drawn
// repaints only the cells it changed (a million cells cannot be redrawn 30 times a second).
const layer = { canvas: document.createElement('canvas'), key: '', index: -1 };

function paintCell(ctx, c) {
  const [x, y] = centre(c), R = V.view.scale;
  if (x < -R || y < -R || x > layer.canvas.width + R || y > layer.canvas.height + R) return;
  ctx.fillStyle = css(PALETTE.cells[V.cells[c]]);
  if (R < 2.5) {
    // Below a few pixels a hexagon is a dot: a square covers it (and is an order of magnitude faster).
    ctx.fillRect(x - R, y - R, 2 * R, 2 * R);
    return;
  }
  hexagon(ctx, x, y, R * 0.94);
  ctx.fill();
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
    for (const [c] of V.frames[V.index].cells) paintCell(ctx, c);
  } else if (key !== layer.key || layer.index !== V.index) {
    layer.canvas.width = canvas.width;
    layer.canvas.height = canvas.height;
    ctx.fillStyle = css(PALETTE.background);
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    for (let c = 0; c < V.cells.length; ++c) paintCell(ctx, c);
  }
  if (V.header.rubble && layer.index !== V.index) paintRubble(ctx);
  layer.key = key;
  layer.index = V.index;
}

function draw() {
  const canvas = $('map'), ctx = canvas.getContext('2d');
  const f = V.frames[V.index], h = V.header, R = V.view.scale;
  paintCells(canvas);
  ctx.drawImage(layer.canvas, 0, 0);
  // Radio links, each network in a colour of its own (robot 0's in the frames' link colour).
  const network = networks(f);
  const colours = [PALETTE.link, ...PALETTE.group];
  ctx.lineWidth = Math.max(1, R * 0.12);
  for (let k = 0; k + 1 < f.links.length; k += 2) {
    const [ax, ay] = robotPoint(f.links[k]), [bx, by] = robotPoint(f.links[k + 1]);
    ctx.strokeStyle = css(colours[network[f.links[k]] % colours.length]);
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(bx, by);
    ctx.stroke();
  }
  for (const t of f.tasks || []) {
    const [x, y] = centre(t[0]);
    hexagon(ctx, x, y, R * 0.8);
    ctx.strokeStyle = css(PALETTE.task[t[1]]);
    ctx.lineWidth = Math.max(1.5, R * 0.15);
    ctx.stroke();
  }
  if (V.selected >= 0) drawBelief(ctx);
  const several = h.groups.length > 1;
  V.robots.forEach((m, r) => {
    const [x, y] = robotPoint(r);
    const size = Math.max(3, R * 0.45);
    if (m[3]) {
      ctx.fillStyle = css(PALETTE.failed);
      ctx.fillRect(x - size, y - size, 2 * size, 2 * size);
      return;
    }
    ctx.beginPath();
    ctx.arc(x, y, size, 0, 2 * Math.PI);
    ctx.fillStyle = css(PALETTE.activity[m[1]]);
    ctx.fill();
    if (several || r === V.selected) {
      ctx.lineWidth = Math.max(1.5, R * 0.12);
      ctx.strokeStyle = r === V.selected ? '#ffffff' : css(PALETTE.group[h.robot_groups[r] % PALETTE.group.length]);
      ctx.beginPath();
      ctx.arc(x, y, size + ctx.lineWidth, 0, 2 * Math.PI);
      ctx.stroke();
    }
  });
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
  const R = V.view.scale, f = V.frames[V.index];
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
    `${m[3] ? 'failed' : ACTIVITY[m[1]]}, period ${PERIOD[m[2]]}\ncell ${cell(m[0])}, target ${cell(m[4])}\n`;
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
  const n = V.frames.length, W = canvas.width, H = canvas.height;
  ctx.fillStyle = '#1c1f27';
  ctx.fillRect(0, 0, W, H);
  ctx.strokeStyle = css(PALETTE.cells[2]);
  ctx.lineWidth = 2;
  ctx.beginPath();
  const step = Math.max(1, Math.floor(n / W));
  for (let i = 0; i < n; i += step) ctx.lineTo((i / Math.max(1, n - 1)) * W, H - 4 - V.frames[i].explored * (H - 8));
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
    if (V.index >= V.frames.length - 1) return play(false);
    seekForward(1);
  }, 1000 / Number($('speed').value));
}

// One frame on without going back to a keyframe.
function seekForward(n) {
  const target = Math.min(V.frames.length - 1, V.index + n);
  if (n !== 1 || target % KEYFRAME_EVERY === 0) return seek(target);
  apply(V.frames[target], V);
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
      End: () => seek(V.frames.length - 1),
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
    const text = await traceText();
    if (text === null) return;
    ingest(text);
    controls();
    resize();
    seek(0);
  } catch (error) {
    $('robot-info').textContent = 'Cannot open the trace: ' + error.message;
    throw error;
  }
})();
