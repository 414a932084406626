// End to end in headless Chromium: a real `tether run` (six processes on loopback), a real
// `tether monitor`, the real page. Checks that every chart receives data and the page every
// frame the server sent, in order; that the measured round trip agrees with the one the relay
// imposed; that pause holds back redraws that would have happened and resume brings them
// back; that a slave killed with -9 shows as lost within 1 s on the server's clock, in the
// first frame that said so (or as its restart, when that comes first), and back after
// --restart; that what the page assembled equals /api/range once the run stopped; and that
// --replay of the finished run folder shows it. Screenshots go to ARTIFACTS. Every wait is
// bounded. Exit 0 pass, 1 fail, 77 skip (no Chromium, or a timing failure while the run says
// its machine did not keep 1 kHz).
'use strict';
const fs = require('fs');
const path = require('path');
const t = require('./support.cjs');

const BIN = process.env.TETHER_BIN;
const SRC = process.env.TETHER_SOURCE_DIR;
const ART = process.env.ARTIFACTS;
const DOMAIN = process.env.DOMAIN || '221';
const chromium = t.chromiumOrSkip();
const { check, checkTimed, until, pageUntil } = t;
const start = (args, name) => t.start(BIN, args, name);
const url = t.monitorUrl;
const runDir = path.join(ART, 'run');

// A screenshot of the page, paused while it is taken: on a loaded 2-core machine a page
// redrawing eight software-rendered charts 20 times a second can starve the capture past
// playwright's 30 s default (seen in CI). The artifact is wanted, not the redraws.
async function snap(page, name) {
  const paused = await page.evaluate(() => {
    const b = document.getElementById('pause');
    if (!b || b.hidden || window.__tether.paused) return false;
    b.click();
    return true;
  });
  try {
    await page.screenshot({ path: path.join(ART, name), fullPage: true, timeout: 90000 });
  } finally {
    if (paused) await page.evaluate(() => document.getElementById('pause').click());
  }
}
// Children of `parent` whose command line contains `needle` (from /proc).
function childrenMatching(parent, needle) {
  const out = [];
  for (const e of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(e)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${e}/stat`, 'utf8');
      const ppid = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      if (ppid !== parent) continue;
      const cmd = fs.readFileSync(`/proc/${e}/cmdline`, 'utf8').split('\0').join(' ');
      if (cmd.includes(needle)) out.push(Number(e));
    } catch (_) { /* gone */ }
  }
  return out;
}

async function main() {
  fs.mkdirSync(ART, { recursive: true });
  fs.rmSync(runDir, { recursive: true, force: true });
  for (const f of ['live.png', 'slave-lost.png', 'live-1min.png', 'replay.png', 'failure.png']) {
    fs.rmSync(path.join(ART, f), { force: true });  // no stale artifact from an earlier run
  }
  const deployment = path.join(SRC, 'deployment/paper.yaml');
  // UDP on loopback only (loopback_udp, the default, named here so the run and the monitor
  // agree): each best-effort sample is sent once, and a restarted process is discovered at
  // once. SHM only failed that: the slave this test restarts (now within 0.1-1 s of its kill)
  // matched nothing for 10 s in 1 of 3 runs, its predecessor's SHM ports not yet found dead.
  const profile = 'dds.participant_profile=loopback_udp';
  const mon = start(['monitor', '--deployment', deployment, '--set', `dds.domain=${DOMAIN}`,
    '--set', profile, '--port', '0'], 'monitor');
  const address = await url(mon);

  let run = null;
  let runStarted = 0;
  const browser = await t.launch(chromium);
  let page = null;
  try {
    page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
    page.on('pageerror', (e) => console.log('page error: ' + e.message));
    await page.goto(address);
    await pageUntil(page, () => window.__tether && window.__tether.ready, null, 60);
    await pageUntil(page, () => window.__tether.health.length === 6, null, 20);
    const waiting = await page.evaluate(() => window.__tether.health.map((r) => r.status));
    check(waiting.length === 6 && waiting.every((s) => s === 'waiting'), 'before the run: all waiting');
    // The run starts once the page is up: a loaded machine can take seconds to start Chromium.
    // Long enough for a slow machine to get through every check (it is stopped at the end);
    // past the paper's 40 s the operator holds 1.5 N against the wall.
    runStarted = Date.now();
    run = start(['run', deployment, '--set', `dds.domain=${DOMAIN}`, '--set', 'duration_s=180',
      // The monitor is under test, not the loop: the robust profile rides out the stalls of a
      // loaded machine that can make Table I's gains diverge, and the run must go on.
      '--set', 'controller.profile=robust', '--set', profile,
      '--restart', '--quiet', '--out', runDir], 'run');

    // Every chart receives data and every component is running (safe mode is a state a
    // loaded machine may show for a few ms; lost, waiting or stopped is not).
    await pageUntil(page, () => {
      const h = window.__tether;
      return Object.keys(h.points).length === 8 && Object.values(h.points).every((n) => n > 200) &&
        h.health.length === 6 && h.health.every((r) => r.status === 'ok' || r.status === 'safe');
    }, null, 40);
    console.log(`data and health ok ${Date.now() - runStarted} ms after the run started`);
    const pts = await page.evaluate(() => window.__tether.points);
    check(Object.values(pts).every((n) => n > 200), 'all 8 charts have data: ' + JSON.stringify(pts));
    const dom = await page.evaluate(() => [...document.querySelectorAll('.chart')].map((c) => Number(c.dataset.points)));
    check(dom.length === 8 && dom.every((n) => n > 200), 'the DOM says so too: ' + dom.join(' '));

    // Kill the slave: the health panel shows it lost within 1 s. Both times are on
    // CLOCK_MONOTONIC: the kill's, taken here right after kill() returned (so a preemption of
    // this process before it cannot count against the bound), and the server's stamp on the
    // frame whose health first said so; the page's lag (frames queue when the browser is
    // starved) is not part of it (the dashboard benchmark reports it).
    const slaves = childrenMatching(run.pid, 'component slave');
    check(slaves.length === 1, `found the slave process (pid ${slaves[0]})`);
    const before = t.monotonicS();
    process.kill(slaves[0], 'SIGKILL');
    const killedAt = t.monotonicS();
    // A restart quicker than the health topic's liveliness lease (a restarted process joins
    // within 0.1-1 s) replaces the slave's health writer before the old one is lost: the panel
    // then goes straight to the new incarnation's state, which must be as prompt and must be
    // the restart the run reports. It may also come back in the state it had, with no
    // transition to show: then the run's report of the restart is what tells, and the row
    // must show it running.
    const died = `slave (pid ${slaves[0]}) died`;
    const seen = await until('the page to show the kill, or the run to report the restart', async () => {
      const e = await page.evaluate((t0) => window.__tether.transitions.find(
        (y) => y[2] === 'slave' && y[1] !== null && y[1] >= t0 && y[3] !== 'ok'), before).catch(() => false);
      if (e) return e;
      return run.out.includes(died) && t.monotonicS() - killedAt > 1.5 ? 'unchanged' : false;
    }, 20);
    const row = await page.evaluate(() => document.querySelector('tr[data-component="slave"]').dataset.status);
    if (seen === 'unchanged') {
      check(run.out.includes(died) && (row === 'ok' || row === 'safe'),
        `slave restarted before it could be lost: the run reported it, the row says ${row}`);
    } else {
      const [seq, sentAt, , status, shown] = seen;
      const after = sentAt - killedAt;
      check(shown === status, `the page showed "${status}" in the first frame that carried it (frame ${seq}; the row said "${shown}")`);
      if (status === 'lost') {
        checkTimed(after <= 1.0, `slave lost ${(after * 1e3).toFixed(0)} ms after kill -9 on the server's clock (<= 1000)`);
      } else {
        checkTimed(after <= 1.0 && run.out.includes(died),
          `slave shown ${status} (its restart, before the old one's lease lapsed) ${(after * 1e3).toFixed(0)} ms after kill -9 (<= 1000)`);
      }
    }
    await snap(page, 'slave-lost.png');

    // --restart brings it back, and the panel says so. The restarted slave resumes from its
    // last state (integration.Kill), so the loop goes on: a run that ended here is a failure.
    const back = await until('the slave back, or the run ended', async () => (await page.evaluate(() => {
      const r = document.querySelector('tr[data-component="slave"]');
      return r && (r.dataset.status === 'ok' || r.dataset.status === 'safe');
    }).catch(() => false)) || (run.exitCode !== null ? 'ended' : false), 30);
    checkTimed(back === true && run.out.includes(died),
      back === 'ended' ? `the run ended (exit ${run.exitCode}) before the slave came back: ` +
        run.out.split('\n').filter((l) => l.includes('diverged')).join(' ')
        : `slave back (restarted, as the run reported) ${((t.monotonicS() - killedAt) * 1e3).toFixed(0)} ms after the kill`);

    // The live stream over 3 s of the page's clock: every frame the server sent reaches the
    // page, in order (a reconnect starts again at 0, a lost or unparsed frame leaves a gap),
    // and the page receives them at >= 20 frames/s. The server sends one every 30 ms
    // (33 /s), so 20 /s leaves room for frames bunched at either end of the window by a
    // starved browser; a page that cannot keep up falls below it.
    const f0 = await page.evaluate(() => [window.__tether.frames, performance.now(), window.__tether.seq, window.__tether.sent, window.__tether.errors]);
    await pageUntil(page, (t0) => performance.now() - t0 >= 3000, f0[1], 20);
    const f1 = await page.evaluate(() => [window.__tether.frames, performance.now(), window.__tether.seq, window.__tether.sent, window.__tether.errors]);
    const fps = ((f1[0] - f0[0]) * 1000) / (f1[1] - f0[1]);
    const sent = (f1[2] - f0[2]) / (f1[3] - f0[3]);
    check(f1[2] - f0[2] === f1[0] - f0[0] && f1[4] === f0[4],
      `every frame sent reached the page: ${f1[0] - f0[0]} received, sequence ${f0[2]} to ${f1[2]}, no errors`);
    checkTimed(fps >= 20, `the page received ${fps.toFixed(1)} frames/s (>= 20); the server sent ${sent.toFixed(1)} /s`);
    const render = await page.evaluate(() => [...window.__tether.renderMs].sort((a, b) => a - b));
    console.log(`render time per frame: median ${render[render.length >> 1].toFixed(1)} ms, ` +
      `max ${render[render.length - 1].toFixed(1)} ms over ${render.length} frames`);
    // Measured and imposed round trip agree over the window (median of the bucket-wise
    // difference: a stall of the loaded machine makes single samples late).
    const dd = await page.evaluate(() => {
      const a = window.__tether.column('telemetry.d'), b = window.__tether.column('imposed.d_imposed');
      const diff = [];
      for (let i = 0; i < a.length; i++) {
        if (Number.isFinite(a[i]) && Number.isFinite(b[i])) diff.push(Math.abs(a[i] - b[i]));
      }
      diff.sort((x, y) => x - y);
      return [diff.length, diff[diff.length >> 1]];
    });
    checkTimed(dd[0] > 100 && dd[1] < 0.003,
      `measured vs imposed round trip: median |difference| ${(dd[1] * 1e3).toFixed(2)} ms over ${dd[0]} buckets`);
    // The positions stay within 0.1 m of the wall at 0 (the devices start at -0.05 m): the
    // restarted slave resumed where it was rather than somewhere its plant integrated to.
    const v = await page.evaluate(() => window.__tether.last);
    checkTimed(['master.x_m', 'slave.x_s', 'slave.x_t'].every((k) => Number.isFinite(v[k]) && Math.abs(v[k]) < 0.1),
      `positions and the tool are live and within 0.1 m: ${JSON.stringify(v)}`);
    await snap(page, 'live.png');

    // Pause freezes the charts while frames keep coming: it holds back three redraws the
    // page would have drawn (however slow its redraws have become on a loaded machine), and
    // neither the chart nor the count of redraws changes. Resume redraws with new data.
    await page.evaluate(() => document.getElementById('pause').click());
    const chart = () => [window.__tether.frames, window.__tether.renders,
      document.querySelector('#chart-delay canvas').toDataURL(), window.__tether.heldByPause];
    const p0 = await page.evaluate(chart);
    await pageUntil(page, (n) => window.__tether.heldByPause >= n + 3, p0[3], 30, 'three redraws held back');
    const p1 = await page.evaluate(chart);
    check(p1[2] === p0[2] && p1[1] === p0[1],
      `paused: no redraw and the chart unchanged over ${p1[0] - p0[0]} frames and ${p1[3] - p0[3]} redraws held back`);
    await page.evaluate(() => document.getElementById('pause').click());
    await pageUntil(page, (n) => window.__tether.renders > n, p1[1], 20, 'a redraw after resume');
    const p2 = await page.evaluate(chart);
    check(p2[2] !== p1[2], `resumed: the chart redrew with the ${p2[0] - p1[0]} frames since`);

    // A longer window: a new grid, and the charts fill again.
    await page.evaluate(() => {
      const sel = document.getElementById('window');
      sel.value = '60';
      sel.dispatchEvent(new Event('change'));
    });
    await pageUntil(page, () => window.__tether.span >= 60 && window.__tether.points.delay > 200, null, 20);
    const span = await page.evaluate(() => [window.__tether.span, window.__tether.points.delay]);
    check(span[0] >= 60 && span[0] < 61 && span[1] > 200,
      `window of 1 min: the page holds ${span[0].toFixed(2)} s, ${span[1]} points on the delay chart`);
    await snap(page, 'live-1min.png');

    // Stop the run (cleanly: it writes its folder) and replay it.
    run.kill('SIGTERM');
    await until('the run to stop', async () => (await Promise.race([run.exited, new Promise((r) => setTimeout(() => r(null), 100))])), 30);
    check(fs.existsSync(path.join(runDir, 'recording.csv')), 'the run wrote its folder');
    // Nothing arrives any more: three frames later the page's minute of buckets, assembled from
    // the stream, must be what the monitor serves for them by range.
    const nowFrames = await page.evaluate(() => window.__tether.frames);
    await pageUntil(page, (n) => window.__tether.frames >= n + 3, nowFrames, 20, 'three frames after the run');
    const fid = await t.streamAgainstRange(page);
    check(fid.k0 === fid.first && fid.filled.slave > 0 && fid.differ === 0,
      `the live page equals /api/range on all ${fid.compared} bucket values of its window ` +
      `(${fid.differ} differ${fid.examples.length ? ': ' + JSON.stringify(fid.examples) : ''})`);
    const rep = start(['monitor', '--replay', runDir, '--port', '0'], 'replay');
    await page.goto(await url(rep));
    await pageUntil(page, () => window.__tether && window.__tether.ready &&
      Object.values(window.__tether.points).every((n) => n > 200), null, 20);
    const mode = await page.evaluate(() => window.__tether.mode);
    check(mode === 'replay', 'replay shows the run folder in every chart');
    // It opens on the whole run, not on the next window up (a 40 s run on a 1 min window).
    const win = await page.evaluate(() => {
      const s = document.getElementById('window');
      return [Number(s.value), s.options[s.selectedIndex].textContent, window.__tether.end_s];
    });
    check(Math.abs(win[0] - Math.max(win[2], 1)) < 1e-9 && win[1].startsWith('whole run'),
      `replay opens on the whole run: window ${win[0]} s ("${win[1]}") for ${win[2]} s recorded`);
    await snap(page, 'replay.png');
  } catch (e) {
    if (page) {
      await page.screenshot({ path: path.join(ART, 'failure.png'), fullPage: true }).catch(() => {});
      const h = await page.evaluate(() => JSON.stringify({ points: window.__tether.points,
        health: window.__tether.health, frames: window.__tether.frames,
        transitions: window.__tether.transitions })).catch(() => '');
      console.log('page state at failure: ' + h);
    }
    throw e;
  } finally {
    await browser.close();
  }
}

t.runMain(main, runDir);
