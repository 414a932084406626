// The dashboard under 1 kHz data: tether-monitor-feed (the real server, synthetic data on
// every stream) and the page in headless Chromium with the 10 min window, for MINUTES.
// Every 5 s it samples the page's JS heap (CDP Performance.getMetrics), the server's and
// the browser's CPU (/proc), the frame and redraw rates, and how long the page takes to
// answer a trivial evaluate (its main thread's responsiveness), and the page's lag: how much
// later than the quickest frame of the run a frame reached the page (arrival on the page's
// clock minus sending on the server's, less the smallest such difference, which is the
// clocks' offset plus the least transit). Prints medians.
//   NODE_PATH=build/web/node_modules node bench/monitor/dashboard_bench.cjs \
//     build/bin/tether-monitor-feed [MINUTES=10] [WINDOW_S=600]
'use strict';
const fs = require('fs');
const { spawn } = require('child_process');
const { chromium } = require('playwright-core');

const [feedBin, minutesArg = '10', windowArg = '600'] = process.argv.slice(2);
const minutes = Number(minutesArg);
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const HZ = 100;  // clock ticks per second (getconf CLK_TCK)

function cpuTicks(pid) {
  const s = fs.readFileSync(`/proc/${pid}/stat`, 'utf8');
  const f = s.slice(s.lastIndexOf(')') + 2).split(' ');
  return Number(f[11]) + Number(f[12]);  // utime + stime
}
function descendants(pid) {
  const kids = [];
  for (const e of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(e)) continue;
    try {
      const s = fs.readFileSync(`/proc/${e}/stat`, 'utf8');
      if (Number(s.slice(s.lastIndexOf(')') + 2).split(' ')[1]) === pid) kids.push(Number(e));
    } catch (_) { /* gone */ }
  }
  return kids.concat(...kids.map(descendants));
}
function treeTicks(pid) {
  let t = 0;
  for (const p of [pid, ...descendants(pid)]) {
    try { t += cpuTicks(p); } catch (_) { /* gone */ }
  }
  return t;
}
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[s.length >> 1]; };

(async () => {
  const feed = spawn(feedBin, ['--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  let out = '';
  feed.stdout.on('data', (d) => { out += d; });
  const t0 = Date.now();
  while (!/http:\/\/127\.0\.0\.1:\d+\//.test(out)) {
    if (Date.now() - t0 > 20000) throw new Error('feed did not start');
    await new Promise((r) => setTimeout(r, 50));
  }
  const url = /http:\/\/127\.0\.0\.1:\d+\//.exec(out)[0];
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS });
  const page = await browser.newPage({ viewport: { width: 1600, height: 1100 } });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.goto(url);
  await page.waitForFunction(() => window.__tether && window.__tether.ready, null, { timeout: 60000 });
  await page.selectOption('#window', windowArg);
  // Chromium's processes are descendants of this one: the oldest is the browser.
  const chromePids = descendants(process.pid).filter((p) => {
    try { return fs.readFileSync(`/proc/${p}/cmdline`, 'utf8').includes('chromium'); } catch (_) { return false; }
  });
  const rootChrome = Math.min(...chromePids);
  const samples = [];
  let lastFeed = cpuTicks(feed.pid), lastChrome = treeTicks(rootChrome), lastT = Date.now();
  let lastHook = await page.evaluate(() => [window.__tether.frames, window.__tether.renders || 0]);
  const end = Date.now() + minutes * 60000;
  let lagMin = Infinity;
  while (Date.now() < end) {
    await new Promise((r) => setTimeout(r, 5000));
    const e0 = Date.now();
    const hook = await page.evaluate(() => [window.__tether.frames, window.__tether.renders || 0,
      window.__tether.points.delay, window.__tether.paintMs || 0, window.__tether.lagS.slice()]);
    const evalMs = Date.now() - e0;
    const m = await cdp.send('Performance.getMetrics');
    const heap = m.metrics.find((x) => x.name === 'JSHeapUsedSize').value / 1048576;
    const now = Date.now(), dt = (now - lastT) / 1000;
    const fc = cpuTicks(feed.pid), cc = treeTicks(rootChrome);
    for (const l of hook[4]) lagMin = Math.min(lagMin, l);
    const lags = hook[4].map((l) => 1000 * (l - lagMin));
    const s = {
      t: Math.round((now - t0) / 1000), heap_mb: heap,
      server_cpu: (100 * (fc - lastFeed)) / HZ / dt, browser_cpu: (100 * (cc - lastChrome)) / HZ / dt,
      frames_s: (hook[0] - lastHook[0]) / dt, redraws_s: (hook[1] - lastHook[1]) / dt,
      eval_ms: evalMs, points: hook[2], paint_ms: hook[3],
      lag_ms: lags.length ? median(lags) : NaN, lag_max_ms: lags.length ? Math.max(...lags) : NaN,
      server_rss_mb: Number(fs.readFileSync(`/proc/${feed.pid}/status`, 'utf8').match(/VmRSS:\s+(\d+)/)[1]) / 1024,
    };
    samples.push(s);
    console.log(JSON.stringify(s));
    lastFeed = fc; lastChrome = cc; lastT = now; lastHook = hook;
  }
  const keys = ['heap_mb', 'server_cpu', 'browser_cpu', 'frames_s', 'redraws_s', 'eval_ms', 'paint_ms', 'server_rss_mb', 'points', 'lag_ms', 'lag_max_ms'];
  const res = {};
  for (const k of keys) res[k] = Number(median(samples.map((s) => s[k])).toFixed(2));
  res.heap_first_mb = Number(samples[0].heap_mb.toFixed(2));
  res.heap_last_mb = Number(samples[samples.length - 1].heap_mb.toFixed(2));
  res.samples = samples.length;
  console.log('medians: ' + JSON.stringify(res));
  await browser.close();
  feed.kill('SIGTERM');
})().catch((e) => { console.error(e); process.exit(1); });
