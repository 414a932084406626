// Live-stream fidelity in headless Chromium: what the page assembles from streamed frames is
// what /api/range serves for the same buckets once the data stops, bucket for bucket and
// value for value, including the rows of a stream that arrive 300 ms late (a stalled
// producer that then delivers its backlog at once).
// The data comes from tether-monitor-feed: the real store, server and page, with synthetic
// rows, because a real run cannot be made to stall a stream on cue. Every wait is bounded.
// Exit 0 pass, 1 fail, 77 skip (no Chromium).
'use strict';
const t = require('./support.cjs');

const FEED = process.env.TETHER_FEED_BIN;
const chromium = t.chromiumOrSkip();

// The slave stream holds its rows back for 0.3 s every 2 s; the data stops at 7 s, inside
// the page's 10 s window, so every bucket of the run is on the page.
const LATE_EVERY = 2, LATE_BY = 0.3, STOP = 7;

async function main() {
  const feed = t.start(FEED, ['--port', '0', '--late-stream', 'slave',
    '--late-every', String(LATE_EVERY), '--late-by', String(LATE_BY),
    '--stop-after', String(STOP)], 'feed');
  const address = await t.monitorUrl(feed);
  const browser = await t.launch(chromium);
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
    page.on('pageerror', (e) => console.log('page error: ' + e.message));
    await page.goto(address);
    await t.pageUntil(page, () => window.__tether && window.__tether.ready, null, 60);
    // The last row is at STOP s; three frames after the page saw it, nothing can change.
    const seen = await t.pageUntil(page, (end) => window.__tether.now >= end && window.__tether.frames,
      STOP, 60, 'the page to receive the last row');
    await t.pageUntil(page, (n) => window.__tether.frames >= n + 3, seen, 20, 'three more frames');
    const errors = await page.evaluate(() => window.__tether.errors);
    t.check(errors === 0, `the page parsed every frame (${errors} errors)`);

    const r = await t.streamAgainstRange(page);
    t.check(r.k0 === r.first, `/api/range starts at the page's first bucket (${r.k0} vs ${r.first})`);
    t.check(r.filled.slave > 0.6 * r.n && r.filled.master > 0.6 * r.n,
      `the window holds data: slave ${r.filled.slave}, master ${r.filled.master} of ${r.n} buckets`);
    t.check(r.differ === 0, `page and /api/range agree on all ${r.compared} bucket values ` +
      `(${r.differ} differ${r.examples.length ? ': ' + JSON.stringify(r.examples) : ''})`);

    // The late spells themselves: every bucket inside them holds the slave's rows.
    const late = await page.evaluate(([every, by, stop]) => {
      const h = window.__tether;
      const { b } = h.ring();
      let buckets = 0, empty = 0;
      for (let s = every; s < stop; s += every) {
        for (let k = Math.ceil(s / b); (k + 1) * b <= s + by; k++) {
          buckets++;
          if (Number.isNaN(h.bucket('slave.x_s', k)[0])) empty++;
        }
      }
      return { buckets, empty };
    }, [LATE_EVERY, LATE_BY, STOP]);
    t.check(late.buckets > 0 && late.empty === 0,
      `the slave's rows that arrived ${LATE_BY * 1000} ms late are on the page: ` +
      `${late.buckets - late.empty} of ${late.buckets} buckets`);
  } finally {
    await browser.close();
  }
}

t.runMain(main);
