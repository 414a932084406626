// The dashboard of `tether monitor`. The server decimates: every frame carries, per bucket
// of width b (a pixel's worth of time) and per column, the min and the max in time order.
// Here each bucket becomes two points, so a spike of one sample is drawn at any window.
// Live frames arrive by server-sent events; a replay is fetched by range.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './style.css';

const MS = 1e3;
const MM = 1e3;

// Each chart: its series as [stream, column, label, scale, colour].
const CHARTS = [
  { id: 'delay', title: 'Round trip d(t): measured vs imposed by the relay [ms]', series: [
    ['telemetry', 'd', 'd measured', MS, '#1565c0'],
    ['imposed', 'd_imposed', 'd imposed (relay)', MS, '#ef6c00']] },
  { id: 'rate', title: 'dd/dt and the margin 1 − dd/dt (the paper needs > 0)', series: [
    ['telemetry', 'dd_dt', 'dd/dt', 1, '#6a1b9a'],
    ['telemetry', 'delay_margin', 'margin 1 − dd/dt', 1, '#2e7d32']] },
  { id: 'mq', title: 'm(t) and q(t) [s]', series: [
    ['telemetry', 'm', 'm', 1, '#1565c0'],
    ['telemetry', 'q', 'q', 1, '#c62828']] },
  { id: 'qdot', title: 'dq/dt', series: [['telemetry', 'dq_dt', 'dq/dt', 1, '#00838f']] },
  { id: 'model', title: "Delay model's prediction error: measured m − predicted m [ms]", series: [
    ['telemetry', 'delay_model_error', 'error', MS, '#ad1457']] },
  { id: 'positions', title: 'Positions [mm]', series: [
    ['master', 'x_m', 'x_m', MM, '#1565c0'],
    ['slave', 'x_s', 'x_s', MM, '#ef6c00'],
    ['slave', 'x_t', 'x_t (tool)', MM, '#2e7d32']] },
  { id: 'forces', title: 'Forces [N]', series: [
    ['master', 'f_h', 'f_h', 1, '#1565c0'],
    ['slave', 'f_e', 'f_e', 1, '#ef6c00'],
    ['operator', 'fh_star', 'f_h*', 1, '#9e9e9e']] },
  { id: 'theta', title: 'θ̂ within its bounds: (θ̂ − min)/(max − min), 0 and 1 are the bounds', perQuantity: true, series: [
    ['telemetry', 'theta1', 'K1/M1', 'theta0', '#1565c0'],
    ['telemetry', 'theta2', 'D1/M1', 'theta1', '#ef6c00'],
    ['telemetry', 'theta3', '1/M1', 'theta2', '#2e7d32'],
    ['telemetry', 'theta4', 'fh*/M1', 'theta3', '#c62828'],
    ['telemetry', 'theta5', 'K2/M2', 'theta4', '#6a1b9a'],
    ['telemetry', 'theta6', 'D2/M2', 'theta5', '#00838f'],
    ['telemetry', 'theta7', '1/M2', 'theta6', '#5d4037']] },
];
const THETA_NAMES = ['K1/M1', 'D1/M1', '1/M1', 'fh*/M1', 'K2/M2', 'D2/M2', '1/M2'];
const PALETTE = ['#1565c0', '#ef6c00', '#2e7d32', '#c62828', '#6a1b9a', '#00838f', '#5d4037',
  '#9e9e9e'];
// On more axes than one: a colour per axis, and a dash per quantity of a chart.
const DASHES = [undefined, [8, 4], [2, 3]];

// The θ̂ table's columns: '' for one axis, '.0', '.1', ... on more; none without θ̂.
let thetaAxes = [''];

// The suffixes of the columns a quantity has in this run: [''] for its own column, ['.0',
// '.1', ...] when it is recorded per axis, [] when it is not drawn.
function axesOf(drawn, stream, column) {
  if (drawn.has(stream + '.' + column)) return [''];
  const out = [];
  for (let i = 0; drawn.has(`${stream}.${column}.${i}`); i++) out.push('.' + i);
  return out;
}

// A curated chart of a run with a column per axis: each series becomes a line per axis, in
// the axis' colour and the series' dash; a chart `perQuantity` (θ̂: seven estimates on each
// axis) becomes a chart per series instead, with a line per axis.
function perAxisCharts(c, axes) {
  // Labelled by the quantity's label, or for a chart of one quantity by its column's name.
  const lines = (s, j, suffixes) => suffixes.map((a, i) => {
    const label = (c.perQuantity ? s[1] : s[2]) + a;
    const line = [s[0], s[1] + a, label, s[3], PALETTE[i % PALETTE.length]];
    return DASHES[j % DASHES.length] ? [...line, DASHES[j % DASHES.length]] : line;
  });
  if (!c.perQuantity) {
    return [{ ...c, series: c.series.flatMap((s, j) => lines(s, j, axes[j])) }];
  }
  return c.series.map((s, j) => ({
    id: `${c.id}-${j + 1}`,
    title: `θ̂${j + 1} = ${s[2]} as (θ̂ − min)/(max − min), a line per axis`,
    series: lines(s, 0, axes[j]),
  })).filter((x) => x.series.length);
}

// The charts of this run, from the server's plan of it (meta.streams): each curated chart
// with the series this graph records (none: no chart), then, for every stream of its own (an
// instance the curated charts do not draw), one chart per unit, so no axis mixes units.
function chartSpecs() {
  if (!meta.streams) return CHARTS;
  const drawn = new Set();
  for (const s of meta.streams) {
    for (const c of s.columns) if (c.drawn) drawn.add(s.name + '.' + c.name);
  }
  const specs = [];
  thetaAxes = [];
  for (const c of CHARTS) {
    const axes = c.series.map((s) => axesOf(drawn, s[0], s[1]));
    const perAxis = axes.some((a) => a.length && a[0] !== '');
    const shown = perAxis ? perAxisCharts(c, axes)
      : [{ ...c, series: c.series.filter((s, j) => axes[j].length) }];
    for (const x of shown) if (x.series.length) specs.push(x);
    if (c.id === 'theta' && shown.some((x) => x.series.length)) thetaAxes = perAxis ? axes[0] : [''];
  }
  for (const s of meta.streams.filter((x) => !x.curated)) {
    const units = [...new Set(s.columns.map((c) => c.unit))];
    units.forEach((u, i) => {
      const cols = s.columns.filter((c) => c.unit === u);
      specs.push({
        id: `own-${s.name}-${i}`,
        title: `${s.name}: ${cols.map((c) => c.name).join(', ')}${u ? ' [' + u + ']' : ''}`,
        series: cols.map((c, j) => [s.name, c.name, c.name, 1, PALETTE[j % PALETTE.length]]),
      });
    });
  }
  return specs;
}

// What tests and benchmarks read (the page's state, not a copy of the DOM).
const hook = {
  frames: 0, fps: 0, points: {}, last: {}, health: [], bytes: 0, renderMs: [], errors: 0,
  mode: '', paused: false, transitions: [], lagS: [], heldByPause: 0, span: 0, charts: [],
};
window.__tether = hook;
hook.renderNow = () => render();
// The bucket values of one series ("stream.column"), in slot order: pairwise comparable.
hook.column = (key) => (ring && ring.cols.get(key) ? Array.from(ring.cols.get(key)) : []);
// The ring's geometry (bucket width, newest bucket, buckets) and one bucket's two values.
hook.ring = () => (ring ? { b: ring.b, kEnd: ring.kEnd, n: ring.n } : null);
hook.bucket = (key, k) => {
  const a = ring && ring.cols.get(key);
  if (!a || k > ring.kEnd || k <= ring.kEnd - ring.n) return [NaN, NaN];
  const s = 2 * slot(k);
  return [a[s], a[s + 1]];
};

let meta = null;
let windowS = 10;
let paused = false;
let source = null;
// The bucket ring: bucket k lives at slot k mod n; two values per bucket.
let ring = null;
const charts = {};

function el(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function chartWidth() {
  const box = document.getElementById('charts');
  return Math.max(300, Math.floor(box.clientWidth / 2) - 20);
}

function makeCharts() {
  const box = document.getElementById('charts');
  box.innerHTML = '';
  const w = chartWidth();
  hook.charts = [];
  for (const c of chartSpecs()) {
    hook.charts.push({ id: c.id, title: c.title, series: c.series.map((x) => x[0] + '.' + x[1]) });
    const div = el('div', { class: 'chart', id: 'chart-' + c.id, 'data-points': '0' });
    div.appendChild(el('h3', {}, c.title));
    box.appendChild(div);
    const opts = {
      width: w, height: 190,
      scales: { x: { time: false } },
      legend: { live: false },
      cursor: { drag: { x: false, y: false } },
      series: [{ label: 't [s]' }, ...c.series.map((s) => ({
        label: s[2], stroke: s[4], width: 1, spanGaps: false, points: { show: false },
        ...(s[5] ? { dash: s[5] } : {}),
      }))],
      axes: [{ label: 't [s]' }, { size: 60 }],
    };
    const data = [[], ...c.series.map(() => [])];
    charts[c.id] = { spec: c, plot: new uPlot(opts, data, div), div };
  }
}

function newRing(b, n) {
  hook.span = b * n;  // seconds of data the ring holds
  return { b, n, kEnd: null, cols: new Map() };
}

function column(key) {
  let a = ring.cols.get(key);
  if (!a) {
    a = new Float64Array(2 * ring.n).fill(NaN);
    ring.cols.set(key, a);
  }
  return a;
}

function slot(k) {
  return ((k % ring.n) + ring.n) % ring.n;
}

function applyFrame(f, reset) {
  if (reset || ring.kEnd === null) {
    for (const a of ring.cols.values()) a.fill(NaN);
    ring.kEnd = f.k0 + f.n - 1;
  }
  const end = Math.max(ring.kEnd, f.k0 + f.n - 1);
  // Buckets entering the window start empty: a silent stream shows a gap, not old data.
  for (let k = Math.max(ring.kEnd + 1, end - ring.n + 1); k <= end; k++) {
    const s = 2 * slot(k);
    for (const a of ring.cols.values()) { a[s] = NaN; a[s + 1] = NaN; }
  }
  ring.kEnd = end;
  const first = end - ring.n + 1;
  for (const [stream, cols] of Object.entries(f.streams)) {
    for (const [name, vals] of Object.entries(cols)) {
      const a = column(stream + '.' + name);
      for (let i = 0; i < f.n; i++) {
        const k = f.k0 + i;
        if (k < first) continue;
        const s = 2 * slot(k);
        const v0 = vals[2 * i], v1 = vals[2 * i + 1];
        a[s] = v0 === null ? NaN : v0;
        a[s + 1] = v1 === null ? NaN : v1;
      }
    }
  }
}

function scaleOf(s) {
  if (typeof s[3] === 'number') return (v) => v * s[3];
  const i = Number(s[3].slice(5));
  const lo = meta.theta_min[i], hi = meta.theta_max[i];
  return (v) => (v - lo) / (hi - lo);
}

function render() {
  if (!ring || ring.kEnd === null) return;
  const t0 = performance.now();
  const n = ring.n, b = ring.b, first = ring.kEnd - n + 1;
  const x = new Array(2 * n);
  for (let i = 0; i < n; i++) {
    x[2 * i] = (first + i) * b;
    x[2 * i + 1] = (first + i + 0.5) * b;
  }
  for (const c of Object.values(charts)) {
    let points = 0;
    const ys = c.spec.series.map((s) => {
      const a = ring.cols.get(s[0] + '.' + s[1]);
      const f = scaleOf(s);
      const y = new Array(2 * n);
      let lastV = null;
      for (let i = 0; i < n; i++) {
        const sl = 2 * slot(first + i);
        for (let j = 0; j < 2; j++) {
          const v = a ? a[sl + j] : NaN;
          if (Number.isNaN(v)) {
            y[2 * i + j] = null;
          } else {
            y[2 * i + j] = f(v);
            lastV = v;
            points++;
          }
        }
      }
      hook.last[s[0] + '.' + s[1]] = lastV;
      return y;
    });
    c.plot.setData([x, ...ys]);
    hook.points[c.spec.id] = points;
    c.div.setAttribute('data-points', String(points));
  }
  hook.renderMs.push(performance.now() - t0);
  if (hook.renderMs.length > 600) hook.renderMs.shift();
  renderTheta();
}

function fmt(v, digits = 3) {
  return v === null || v === undefined || Number.isNaN(v) ? '–' : Number(v).toPrecision(digits);
}

// The health table's rows, built once per set of components; cells change only when their
// text does, so a frame that changes nothing touches nothing in the DOM.
const healthRows = new Map();

function healthCells(r) {
  return [r.name, r.status, r.state || '–',
    r.liveliness + (r.liveliness_lost ? ` (${r.liveliness_lost} lost)` : ''),
    String(r.deadline_misses), fmt(r.max_input_age_ms), fmt(r.last_heard_ms, 2)];
}

function healthRow(name) {
  let row = healthRows.get(name);
  if (!row) {
    const tr = el('tr', { 'data-component': name });
    const tds = [];
    for (let i = 0; i < 7; i++) {
      const td = el('td', i === 1 ? { class: 'status' } : {});
      tr.appendChild(td);
      tds.push(td);
    }
    document.querySelector('#health tbody').appendChild(tr);
    row = { tr, tds, status: null };
    healthRows.set(name, row);
  }
  return row;
}

// `seq` and `sent`: the frame's sequence and the server's CLOCK_MONOTONIC time [s] when it
// composed the health (null for a replay's fetch). A status change is stamped with them, so a
// test compares it with the time it acted on the same clock, whatever the page's lag.
function renderHealth(rows, seq = null, sent = null) {
  hook.health = rows;
  for (const r of rows) {
    const row = healthRow(r.name);
    const cells = healthCells(r);
    cells.forEach((text, i) => {
      if (row.tds[i].textContent !== text) row.tds[i].textContent = text;
    });
    if (row.status !== r.status) {
      row.tr.setAttribute('data-status', r.status);
      row.status = r.status;
      // What the row shows after this frame: the DOM, read back.
      hook.transitions.push([seq, sent, r.name, r.status, row.tr.dataset.status]);
      if (hook.transitions.length > 200) hook.transitions.shift();
    }
  }
}

function renderTheta() {
  const body = document.querySelector('#theta tbody');
  body.innerHTML = '';
  if (!thetaAxes.length) return;  // this graph has no adaptive controller's estimates
  for (let i = 0; i < 7; i++) {
    const tr = el('tr');
    tr.appendChild(el('td', {}, THETA_NAMES[i]));
    tr.appendChild(el('td', {}, fmt(meta.theta_min[i])));
    for (const a of thetaAxes) {  // a value per axis
      const v = hook.last['telemetry.theta' + (i + 1) + a];
      const out = v !== null && v !== undefined && (v < meta.theta_min[i] || v > meta.theta_max[i]);
      tr.appendChild(el('td', out ? { class: 'out' } : {}, fmt(v, 4)));
    }
    tr.appendChild(el('td', {}, fmt(meta.theta_max[i])));
    body.appendChild(tr);
  }
}

// The θ̂ table's header: one θ̂ column, or one per axis (θ̂.0, θ̂.1, ...).
function thetaHeader() {
  if (thetaAxes.length === 1 && thetaAxes[0] === '') return;
  const head = document.querySelector('#theta thead tr');
  head.innerHTML = '';
  for (const h of ['', 'min', ...thetaAxes.map((a) => 'θ̂' + a), 'max']) head.appendChild(el('th', {}, h));
}

function bucketWidth() {
  return windowS / chartWidth();
}

// Charts redraw from requestAnimationFrame, at most every `minInterval` ms: 50 ms (20 Hz)
// normally, longer when drawing and painting take more than half of the main thread (software
// rendering on a loaded machine), so the page always stays responsive. Frames still arrive
// and are applied at the server's rate; only the drawing is coalesced.
let dirty = false;
let minInterval = 50;
let lastRender = 0;
let renderStart = -1;

function drawLoop(now) {
  if (renderStart >= 0) {
    // The previous render's whole cost, script and paint, is known at the next animation frame.
    const cost = now - renderStart;
    minInterval = Math.min(1000, Math.max(50, 2 * cost));
    hook.paintMs = cost;
    renderStart = -1;
  }
  hook.minInterval = minInterval;
  if (dirty && paused && now - lastRender >= minInterval) {
    // A redraw that would have happened now: what a test of pause waits for.
    hook.heldByPause = (hook.heldByPause || 0) + 1;
    lastRender = now;
  }
  if (dirty && !paused && now - lastRender >= minInterval) {
    dirty = false;
    lastRender = now;
    renderStart = performance.now();
    render();
    hook.renders = (hook.renders || 0) + 1;
  }
  requestAnimationFrame(drawLoop);
}
requestAnimationFrame(drawLoop);

let fpsCount = 0;
let fpsSince = performance.now();

function onFrame(msg) {
  hook.frames++;
  hook.seq = msg.seq;
  hook.sent = msg.sent;  // the server's clock when it sent the frame [s]
  fpsCount++;
  const now = performance.now();
  if (now - fpsSince >= 1000) {
    hook.fps = (fpsCount * 1000) / (now - fpsSince);
    fpsCount = 0;
    fpsSince = now;
  }
  // Arrival on the page's clock minus sending on the server's: an unknown offset plus the
  // page's lag, which the dashboard benchmark reports above its minimum.
  hook.lagS.push(now / 1000 - msg.sent);
  if (hook.lagS.length > 600) hook.lagS.shift();
  applyFrame(msg.frame, msg.reset);
  renderHealth(msg.health, msg.seq, msg.sent);
  hook.now = msg.frame.now;
  dirty = true;
  document.getElementById('status').textContent =
    `${meta.mode} · t = ${fmt(msg.frame.now, 5)} s · ${hook.fps.toFixed(1)} frames/s` + (paused ? ' · paused' : '');
}

function connect() {
  if (source) source.close();
  const b = bucketWidth();
  ring = newRing(b, Math.ceil(windowS / b) + 1);
  source = new EventSource(`/api/stream?b=${b}&window=${windowS}`);
  source.onmessage = (e) => {
    hook.bytes += e.data.length;
    try {
      onFrame(JSON.parse(e.data));
    } catch (err) {
      hook.errors++;
      console.error(err);
    }
  };
  source.onerror = () => { hook.errors++; };
}

async function fetchReplay() {
  const b = bucketWidth();
  const scrub = document.getElementById('scrub');
  const end = Math.max(windowS, meta.end_s * Number(scrub.value));
  document.getElementById('scrub-t').textContent = fmt(end, 4) + ' s';
  const from = end - windowS;
  ring = newRing(b, Math.ceil(windowS / b) + 1);
  const res = await fetch(`/api/range?from=${from}&to=${end}&b=${b}`);
  const msg = await res.json();
  hook.bytes += JSON.stringify(msg).length;
  hook.frames++;
  msg.frame.n = Math.min(msg.frame.n, ring.n);
  applyFrame(msg.frame, true);
  renderHealth(msg.health);
  render();
  document.getElementById('status').textContent = `replay · ${meta.deployment} · ${fmt(meta.end_s, 4)} s recorded`;
}

async function main() {
  meta = await (await fetch('/api/meta')).json();
  hook.mode = meta.mode;
  hook.end_s = meta.end_s;
  document.getElementById('run').textContent =
    `${meta.deployment} (${meta.mode}${meta.mode === 'live' ? ', domain ' + meta.domain : ''})`;
  makeCharts();
  if (!thetaAxes.length) {
    document.getElementById('theta').hidden = true;
    document.getElementById('theta-title').hidden = true;
  }
  thetaHeader();
  const sel = document.getElementById('window');
  if (meta.mode === 'replay') {
    // A replay opens on the whole run: a window of exactly its length, first in the list.
    const whole = document.createElement('option');
    whole.value = String(Math.max(meta.end_s, 1));
    whole.textContent = `whole run (${fmt(meta.end_s, 3)} s)`;
    sel.prepend(whole);
    sel.value = whole.value;
    document.getElementById('scrub-label').hidden = false;
    document.getElementById('pause').hidden = true;
  }
  windowS = Number(sel.value);
  sel.addEventListener('change', () => {
    windowS = Number(sel.value);
    if (meta.mode === 'replay') fetchReplay(); else connect();
  });
  document.getElementById('pause').addEventListener('click', (e) => {
    paused = !paused;
    hook.paused = paused;
    e.target.textContent = paused ? 'Resume' : 'Pause';
    if (!paused) dirty = true;
  });
  document.getElementById('scrub').addEventListener('input', () => fetchReplay());
  window.addEventListener('resize', () => {
    for (const c of Object.values(charts)) c.plot.setSize({ width: chartWidth(), height: 190 });
  });
  if (meta.mode === 'replay') await fetchReplay(); else connect();
  hook.ready = true;
}

main().catch((e) => {
  hook.errors++;
  document.getElementById('status').textContent = 'error: ' + e;
});
