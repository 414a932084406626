// A run of three axes on the dashboard: deployment/three-axis-box.yaml simulated for 3 s,
// replayed in headless Chromium. Its curated charts draw each quantity with a line per axis
// (positions x_m.0..2 and x_s.0..2, forces f_h, f_e, f_h* each per axis, a θ̂ chart per
// estimate with a line per axis), none of them falls back to a chart of its own, the θ̂
// table has a value column per axis, every chart receives data, and each axis' line spans
// that axis' values in recording.csv. Every wait is bounded.
// Exit 0 pass, 1 fail, 77 skip (no Chromium).
'use strict';
const fs = require('fs');
const path = require('path');
const t = require('./support.cjs');

const BIN = process.env.TETHER_BIN;
const SRC = process.env.TETHER_SOURCE_DIR;
const ART = process.env.ARTIFACTS;
const chromium = t.chromiumOrSkip();
const { check, pageUntil } = t;

const AXES = ['.0', '.1', '.2'];
const perAxis = (stream, names) => names.flatMap((n) => AXES.map((a) => `${stream}.${n}${a}`));
const THETAS = [1, 2, 3, 4, 5, 6, 7].map((i) => `theta-${i}`);
const EXPECTED = {
  positions: [...perAxis('master', ['x_m']), ...perAxis('slave', ['x_s'])],
  forces: [...perAxis('master', ['f_h']), ...perAxis('slave', ['f_e']), ...perAxis('operator', ['fh_star'])],
  'theta-3': perAxis('telemetry', ['theta3']),
  delay: ['telemetry.d', 'imposed.d_imposed'],
};

async function main() {
  fs.mkdirSync(ART, { recursive: true });
  const runDir = path.join(ART, 'three-axis-run');
  fs.rmSync(runDir, { recursive: true, force: true });
  const sim = t.start(BIN, ['sim', path.join(SRC, 'deployment/three-axis-box.yaml'), '--set',
    'duration_s=3', '--quiet', '--out', runDir], 'sim');
  const ran = await Promise.race([sim.exited, new Promise((r) => setTimeout(() => r(null), 60000))]);
  check(ran !== null && ran.code === 0, `the 3-axis sim ended with exit 0 (${JSON.stringify(ran)})`);

  const rep = t.start(BIN, ['monitor', '--replay', runDir, '--port', '0'], 'replay');
  const browser = await t.launch(chromium);
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
    page.on('pageerror', (e) => console.log('page error: ' + e.message));
    await page.goto(await t.monitorUrl(rep));
    await pageUntil(page, () => window.__tether && window.__tether.ready, null, 60);
    const c = await page.evaluate(() => ({
      charts: window.__tether.charts,
      thetaHidden: document.getElementById('theta').hidden,
      thetaHead: [...document.querySelectorAll('#theta thead th')].map((th) => th.textContent),
      thetaRow: [...document.querySelectorAll('#theta tbody tr:first-child td')].map((td) => td.textContent),
    }));
    const ids = c.charts.map((x) => x.id);
    for (const [id, series] of Object.entries(EXPECTED)) {
      const chart = c.charts.find((x) => x.id === id);
      check(chart && JSON.stringify(chart.series) === JSON.stringify(series),
        `chart ${id} draws ${series.join(', ')} (${chart ? chart.series.join(', ') : 'absent'})`);
    }
    check(THETAS.every((id) => ids.includes(id)) && !ids.includes('theta'),
      `a θ̂ chart per estimate, none with all of them (${ids.join(', ')})`);
    check(!ids.some((id) => id.startsWith('own-')), 'no instance falls back to a chart of its own');
    check(!c.thetaHidden && JSON.stringify(c.thetaHead) === JSON.stringify(['', 'min', 'θ̂.0', 'θ̂.1', 'θ̂.2', 'max']),
      `the θ̂ table has a column per axis (${c.thetaHead.join(' | ')})`);
    check(c.thetaRow.length === 6 && c.thetaRow.slice(2, 5).every((v) => v !== '–'),
      `the θ̂ table shows each axis' value (${c.thetaRow.join(' | ')})`);
    await pageUntil(page, (all) => all.every((id) => (window.__tether.points[id] || 0) > 200), ids, 30,
      'every chart to receive data');
    // The whole run is in the window: each axis' line spans that axis' recorded values
    // (32-bit floats on the page: a relative 1e-6 is above their rounding).
    for (const [key, column] of [['slave.x_s.0', 'x_s.0'], ['slave.x_s.2', 'x_s.2'], ['master.f_h.1', 'f_h.1'],
      ['telemetry.theta5.2', 'theta5.2']]) {
      const [lo, hi] = t.recordingExtremes(runDir, column);
      const seen = await page.evaluate((k) => {
        const h = window.__tether;
        const r = h.ring();
        let mn = Infinity, mx = -Infinity;
        for (let b = r.kEnd - r.n + 1; b <= r.kEnd; b++) {
          for (const v of h.bucket(k, b)) {
            if (!Number.isNaN(v)) { mn = Math.min(mn, v); mx = Math.max(mx, v); }
          }
        }
        return [mn, mx];
      }, key);
      const near = (a, b) => Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(b));
      check(near(seen[0], lo) && near(seen[1], hi) && lo < hi,
        `${key} spans [${seen}] on the page, [${lo}, ${hi}] in recording.csv`);
    }
    await page.screenshot({ path: path.join(ART, 'three-axis-replay.png'), fullPage: true, timeout: 90000 });
  } finally {
    await browser.close();
  }
}

t.runMain(main);
