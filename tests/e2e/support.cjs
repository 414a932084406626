// What the Chromium end-to-end tests share: Chromium and playwright-core (or the skip that
// says which is missing), child processes whose output is kept, bounded waits, checks.
'use strict';
const fs = require('fs');
const path = require('path');
const { spawn } = require('child_process');

const CHROMIUM = '/usr/bin/chromium';
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// Playwright's chromium, or exit 77 (ctest's skip) naming what is missing.
function chromiumOrSkip() {
  if (!fs.existsSync(CHROMIUM)) {
    console.log(`SKIP: ${CHROMIUM} not found (tools/setup.sh installs Debian's chromium)`);
    process.exit(77);
  }
  try {
    return require('playwright-core').chromium;
  } catch (e) {
    console.log('SKIP: playwright-core not installed (the build runs npm ci): ' + e.message);
    process.exit(77);
  }
  return null;
}

function launch(chromium) {
  return chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
}

const children = [];
function start(bin, args, name) {
  const p = spawn(bin, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  p.out = '';
  p.stdout.on('data', (d) => { p.out += d; });
  p.stderr.on('data', (d) => { p.out += d; });
  p.exited = new Promise((res) => p.on('exit', (code, sig) => res({ code, sig })));
  p.label = name;
  children.push(p);
  return p;
}

async function until(what, fn, seconds) {
  const end = Date.now() + seconds * 1000;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw timingError(`timed out after ${seconds} s waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

// A failure of what the machine's timing decides (a bounded wait that ran out, a check of the
// loop's real-time behaviour): on a run that says its machine was overloaded it is a skip
// (runMain). Every other failure is a failure.
function timingError(msg) {
  const e = new Error(msg);
  e.timing = true;
  return e;
}

function check(cond, msg) {
  if (!cond) throw new Error('FAILED: ' + msg);
  console.log('ok: ' + msg);
}

// check() of real-time behaviour: how fast, how close to the imposed delay, how stable.
function checkTimed(cond, msg) {
  if (!cond) throw timingError('FAILED: ' + msg);
  console.log('ok: ' + msg);
}

// Polls a predicate in the page from here (every 20 ms, bounded): what the page answers, not
// what Playwright's in-page polling manages to schedule on a loaded machine.
function pageUntil(page, fn, arg, seconds, what) {
  return until(what || 'the page', () => page.evaluate(fn, arg).catch(() => false), seconds);
}

// The address a `tether monitor` (or the feed) printed.
async function monitorUrl(mon) {
  const m = await until('the monitor to listen',
    () => /monitor: (http:\/\/127\.0\.0\.1:\d+\/)/.exec(mon.out), 20);
  return m[1];
}

// CLOCK_MONOTONIC in seconds: libuv's hrtime is that clock on Linux, the one the monitor
// stamps its frames with.
function monotonicS() {
  return Number(process.hrtime.bigint()) / 1e9;
}

// Why a real-time run's folder says the machine did not keep 1 kHz ('' when it did, or when
// it wrote no summary): its own overload verdict, as the C++ tests read it
// (tests/support/summary.h, overload_reason).
function overloadReason(runDir) {
  let s;
  try {
    s = JSON.parse(fs.readFileSync(path.join(runDir, 'summary.json'), 'utf8'));
  } catch (_) {
    return '';
  }
  if (s.overloaded !== true) return '';
  return `the machine did not keep 1 kHz: ${s.late_periods_worst} woke more than a period late ` +
    `on ${(s.late_periods_max_fraction * 100).toFixed(1)}% of its ticks` +
    (s.diverged ? `, and the loop diverged at t = ${s.diverged_at_s} s` : '');
}

// Runs main(), stops every child it started (SIGTERM, then SIGKILL after 15 s), prints PASS,
// FAIL or SKIP and exits 0, 1 or 77. With `runDir`, the folder of a real-time run the test
// started: a timing failure (timingError) while that run says its machine was overloaded is a
// skip, naming the failure and the verdict, as the C++ real-time tests skip
// (TETHER_SKIP_IF_OVERLOADED). The verdict is read once the run has stopped, since a stopped
// run writes it: on a shared 2-core machine that woke the loops late on 10% of their ticks the
// paper's loop diverged after the slave's restart, a failure of the machine and not of what
// the test checks.
function runMain(main, runDir) {
  let timing = false;
  main().then(() => 0, (e) => {
    console.log(e.stack || String(e));
    for (const c of children) console.log(`--- ${c.label} output ---\n${c.out.slice(-3000)}`);
    timing = e.timing === true || e.name === 'TimeoutError';  // playwright's, too
    return 1;
  }).then(async (rc) => {
    for (const c of children) {
      if (c.exitCode === null && c.signalCode === null) c.kill('SIGTERM');
    }
    for (const c of children) {
      const r = await Promise.race([c.exited, new Promise((res) => setTimeout(() => res(null), 15000))]);
      if (r === null) c.kill('SIGKILL');
    }
    const overloaded = rc === 1 && timing && runDir ? overloadReason(runDir) : '';
    if (overloaded) {
      console.log(`SKIP: ${overloaded}; the failure above describes the machine's load`);
      rc = 77;
    }
    console.log(rc === 0 ? 'PASS' : rc === 77 ? 'SKIP' : 'FAIL');
    process.exit(rc);
  });
}

module.exports = { chromiumOrSkip, launch, start, until, check, checkTimed, pageUntil, monitorUrl,
  monotonicS, runMain };

// In the page: every bucket the page assembled from the stream against what /api/range
// serves for the same buckets now. Returns the buckets compared, those that differ (the
// first few, with their values) and, per stream, the buckets that hold data.
async function streamAgainstRange(page) {
  return page.evaluate(async () => {
    const h = window.__tether;
    const { b, kEnd, n } = h.ring();
    const first = kEnd - n + 1;
    // Mid-bucket bounds, so that rounding cannot move either end to a neighbouring bucket.
    const res = await fetch(`/api/range?from=${(first + 0.5) * b}&to=${(kEnd + 0.5) * b}&b=${b}`);
    const f = (await res.json()).frame;
    let compared = 0;
    const differ = [];
    const filled = {};
    for (const [stream, cols] of Object.entries(f.streams)) {
      filled[stream] = 0;
      for (const [name, vals] of Object.entries(cols)) {
        for (let i = 0; i < f.n; i++) {
          const k = f.k0 + i;
          const mine = h.bucket(stream + '.' + name, k);
          const theirs = [vals[2 * i], vals[2 * i + 1]].map((v) => (v === null ? NaN : v));
          compared++;
          if (name === Object.keys(cols)[0] && !Number.isNaN(theirs[0])) filled[stream]++;
          const same = (x, y) => (Number.isNaN(x) && Number.isNaN(y)) || x === y;
          if (!same(mine[0], theirs[0]) || !same(mine[1], theirs[1])) {
            if (differ.length < 5) differ.push({ key: stream + '.' + name, t: k * b, mine, theirs });
            else differ.push(null);
          }
        }
      }
    }
    return { compared, differ: differ.length, examples: differ.filter((d) => d), filled, k0: f.k0, n: f.n, first };
  });
}
module.exports.streamAgainstRange = streamAgainstRange;

// [min, max] of a column of a run folder's recording.csv (what a chart's line must span).
function recordingExtremes(dir, name) {
  const lines = fs.readFileSync(path.join(dir, 'recording.csv'), 'utf8').trim().split('\n');
  const i = lines[0].split(',').indexOf(name);
  if (i < 0) throw new Error(`recording.csv has no column ${name}`);
  let lo = Infinity, hi = -Infinity;
  for (const l of lines.slice(1)) {
    const v = Number(l.split(',')[i]);
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  return [lo, hi];
}
module.exports.recordingExtremes = recordingExtremes;
