// The dashboard draws any graph, not only the paper's: examples/pd-baseline.yaml (the PD
// baseline of examples/ in place of the adaptive controller, and a CSV logger) run live with
// `tether run` beside `tether monitor`, then replayed from its folder, in headless Chromium.
// Each time: the curated charts this graph records (positions, forces) and none of those it
// does not (the delay model, θ̂, whose table is hidden); the PD controller, which no curated
// chart draws, in a chart of its own with its recorded signals; every shown chart receives
// data; and the replay spans the values of recording.csv. Every wait is bounded.
// Exit 0 pass, 1 fail, 77 skip (no Chromium).
'use strict';
const fs = require('fs');
const path = require('path');
const t = require('./support.cjs');

const BIN = process.env.TETHER_BIN;
const SRC = process.env.TETHER_SOURCE_DIR;
const ART = process.env.ARTIFACTS;
const DOMAIN = process.env.DOMAIN || '222';
const chromium = t.chromiumOrSkip();
const { check, pageUntil } = t;

const OWN = 'own-pd-0';  // the PD controller's chart: its signals in N
const SHOWN = ['positions', 'forces', OWN];
const HIDDEN = ['delay', 'rate', 'mq', 'qdot', 'model', 'theta'];
const RUN_DIR = path.join(ART, 'pd-run');  // the live run's folder, and its overload verdict

// The page's charts as it built them, and the points each holds now.
async function chartsOf(page) {
  return page.evaluate(() => ({
    charts: window.__tether.charts,
    points: window.__tether.points,
    thetaHidden: document.getElementById('theta').hidden,
  }));
}

function checkCharts(c, when) {
  const ids = c.charts.map((x) => x.id);
  check(SHOWN.every((id) => ids.includes(id)), `${when}: charts ${SHOWN.join(', ')} shown (${ids.join(', ')})`);
  check(HIDDEN.every((id) => !ids.includes(id)), `${when}: no chart for what this graph does not record`);
  const own = c.charts.find((x) => x.id === OWN);
  check(JSON.stringify(own.series) === JSON.stringify(['pd.f_cs', 'pd.f_cm']),
    `${when}: the PD controller's own chart draws its recorded signals (${own.series.join(', ')})`);
  check(c.thetaHidden, `${when}: the θ̂ table is hidden`);
}

async function waitForData(page, seconds, what) {
  await pageUntil(page, (ids) => ids.every((id) => (window.__tether.points[id] || 0) > 200),
    SHOWN, seconds, what);
}

async function main() {
  fs.mkdirSync(ART, { recursive: true });
  const runDir = RUN_DIR;
  fs.rmSync(runDir, { recursive: true, force: true });
  const deployment = path.join(SRC, 'examples/pd-baseline.yaml');
  const sets = ['--set', `dds.domain=${DOMAIN}`, '--set', 'dds.participant_profile=loopback_udp'];
  const log = ['--set', `components.log.path=${path.join(ART, 'pd-x_s.csv')}`];
  const mon = t.start(BIN, ['monitor', '--deployment', deployment, ...sets, ...log, '--port', '0'],
    'monitor');
  const address = await t.monitorUrl(mon);
  const browser = await t.launch(chromium);
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
    page.on('pageerror', (e) => console.log('page error: ' + e.message));
    await page.goto(address);
    await pageUntil(page, () => window.__tether && window.__tether.ready, null, 60);
    checkCharts(await chartsOf(page), 'live');
    const run = t.start(BIN, ['run', deployment, ...sets, ...log, '--set', 'duration_s=8',
      '--quiet', '--out', runDir], 'run');
    await waitForData(page, 40, 'every shown chart to receive data live');
    const ran = await Promise.race([run.exited, new Promise((r) => setTimeout(() => r(null), 60000))]);
    check(ran !== null && ran.code === 0, `the run ended by itself with exit 0 (${JSON.stringify(ran)})`);

    const rep = t.start(BIN, ['monitor', '--replay', runDir, '--port', '0'], 'replay');
    await page.goto(await t.monitorUrl(rep));
    await pageUntil(page, () => window.__tether && window.__tether.ready, null, 60);
    checkCharts(await chartsOf(page), 'replay');
    await waitForData(page, 30, 'every shown chart to receive data in replay');
    // The whole run is in the window: its extremes are those of recording.csv (stored as
    // 32-bit floats: a relative 1e-6 is far above their rounding, far below any real error).
    const [lo, hi] = t.recordingExtremes(runDir, 'f_cs');
    const page_ = await page.evaluate(() => {
      const h = window.__tether;
      const r = h.ring();
      let mn = Infinity, mx = -Infinity;
      for (let k = r.kEnd - r.n + 1; k <= r.kEnd; k++) {
        for (const v of h.bucket('pd.f_cs', k)) {
          if (!Number.isNaN(v)) { mn = Math.min(mn, v); mx = Math.max(mx, v); }
        }
      }
      return [mn, mx];
    });
    const near = (a, b) => Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(b));
    check(near(page_[0], lo) && near(page_[1], hi),
      `replay: pd.f_cs spans [${page_}] on the page, [${lo}, ${hi}] in recording.csv`);
    await page.screenshot({ path: path.join(ART, 'pd-replay.png'), fullPage: true, timeout: 90000 });
  } finally {
    await browser.close();
  }
}

t.runMain(main, RUN_DIR);
