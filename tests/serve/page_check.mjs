// Loads a page of `ponder serve` in headless Chromium, driven through the
// DevTools protocol over a pipe (--remote-debugging-pipe: no port, no
// WebSocket library), and checks what the page drew and that no JavaScript
// error was thrown or logged. Prints one JSON line; exits 0 if every check
// held, 1 otherwise.
//
//   node page_check.mjs --url=http://127.0.0.1:PORT/ [--episodes=CSV]
//     [--live] [--expect-tradeoff=N] [--expect-curves=N] [--expect-points=N]
//     [--expect-best=N] [--expect-links=N] [--screenshot=PNG]
//     [--chromium=/usr/bin/chromium] [--timeout=60]
//
// --episodes: the return chart draws one point per row of this episodes.csv
// once the page settles (its run finished). --live: while the run is live
// the points are never more than the rows written and grow at least twice,
// and where the time went is shown for the learner and an actor at least.
// --expect-tradeoff / --expect-curves / --expect-points / --expect-best /
// --expect-links: a sweep's trade-off chart draws N n_mcts values, N curves,
// N points in all and N best marks, and its runs table links N runs.
import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const args = Object.fromEntries(process.argv.slice(2).map((arg) => {
  const [key, ...value] = arg.replace(/^--/, '').split('=');
  return [key, value.length ? value.join('=') : 'true'];
}));
const timeoutMs = 1000 * Number(args.timeout || 60);
const failures = [];
const errors = [];

function rowsOf(csv) {
  let text;
  try { text = readFileSync(csv, 'utf8'); } catch { return 0; }
  // Complete lines only: the learner may be writing the last one.
  const complete = text.slice(0, text.lastIndexOf('\n') + 1).split('\n').length - 1;
  return Math.max(0, complete - 1);
}

const profile = mkdtempSync(join(tmpdir(), 'ponder-chromium-'));
const browser = spawn(args.chromium || '/usr/bin/chromium', [
  '--headless', '--no-sandbox', '--disable-gpu', '--remote-debugging-pipe',
  '--user-data-dir=' + profile, '--no-first-run', '--no-default-browser-check',
  '--disable-extensions', '--disable-background-networking',
  '--disable-dev-shm-usage', '--window-size=1100,1700', 'about:blank',
], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });

let nextId = 1;
const waiting = new Map();
const toBrowser = browser.stdio[3];
let buffered = '';
browser.stdio[4].on('data', (chunk) => {
  buffered += chunk.toString('utf8');
  let end;
  while ((end = buffered.indexOf('\0')) >= 0) {
    const message = JSON.parse(buffered.slice(0, end));
    buffered = buffered.slice(end + 1);
    if (message.id && waiting.has(message.id)) {
      const { resolve, reject } = waiting.get(message.id);
      waiting.delete(message.id);
      if (message.error) reject(new Error(JSON.stringify(message.error)));
      else resolve(message.result);
    } else if (message.method === 'Runtime.exceptionThrown') {
      const details = message.params.exceptionDetails;
      errors.push('exception: ' + (details.exception && details.exception.description || details.text));
    } else if (message.method === 'Runtime.consoleAPICalled' && message.params.type === 'error') {
      errors.push('console.error: ' + message.params.args.map((a) => a.value || a.description).join(' '));
    } else if (message.method === 'Log.entryAdded' && message.params.entry.level === 'error') {
      errors.push('log: ' + message.params.entry.text + ' ' + (message.params.entry.url || ''));
    }
  }
});

function send(method, params, sessionId) {
  const id = nextId++;
  toBrowser.write(JSON.stringify({ id, method, params: params || {}, sessionId }) + '\0');
  return new Promise((resolve, reject) => waiting.set(id, { resolve, reject }));
}

const sleep = (ms) => new Promise((done) => setTimeout(done, ms));

async function main() {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  const page = (method, params) => send(method, params, sessionId);
  await page('Runtime.enable');
  await page('Log.enable');
  await page('Page.enable');
  await page('Page.navigate', { url: args.url });
  const state = async () => {
    const { result } = await page('Runtime.evaluate', { returnByValue: true, expression: `(() => ({
      counts: window.ponderPage ? window.ponderPage.counts : null,
      refreshes: window.ponderPage ? window.ponderPage.refreshes : 0,
      errors: window.ponderErrors || [],
      settled: document.body && document.body.dataset.settled === 'true',
      liveness: document.body ? document.body.dataset.liveness || null : null,
      links: [...document.querySelectorAll('#runs a')].map((a) => a.getAttribute('href')),
    }))()` });
    return result.value;
  };
  const started = Date.now();
  const liveCounts = [];
  // The most processes whose time split the page showed while the run was
  // live.
  let splitWhileLive = 0;
  let last = null;
  while (Date.now() - started < timeoutMs) {
    last = await state();
    const drawn = last.counts && last.counts.returns !== undefined ? last.counts.returns : 0;
    if (args.live && args.episodes) {
      // Read after the page: the file only grows.
      const rows = rowsOf(args.episodes);
      if (drawn > rows) failures.push(`drew ${drawn} points with ${rows} rows written`);
      if (last.liveness === 'live' && liveCounts[liveCounts.length - 1] !== drawn) {
        if (drawn < (liveCounts[liveCounts.length - 1] || 0)) failures.push('the points went down');
        liveCounts.push(drawn);
      }
      if (last.liveness === 'live' && last.counts) {
        splitWhileLive = Math.max(splitWhileLive, last.counts.split || 0);
      }
    }
    if (last.settled) break;
    await sleep(args.live ? 200 : 100);
  }
  if (!last || !last.settled) failures.push(`the page did not settle in ${args.timeout || 60} s`);
  const result = { url: args.url, counts: last && last.counts, refreshes: last && last.refreshes,
                   live_counts: liveCounts, split_while_live: splitWhileLive,
                   links: last ? last.links.length : 0 };
  if (args.episodes) {
    result.rows = rowsOf(args.episodes);
    const drawn = last && last.counts ? last.counts.returns : undefined;
    if (drawn !== result.rows) failures.push(`drew ${drawn} points, episodes.csv has ${result.rows} rows`);
  }
  if (args.live) {
    const growing = liveCounts.filter((c) => c > 0);
    if (growing.length < 2) failures.push(`the points grew only ${growing.length} time(s) while the run was live: ${liveCounts}`);
    if (splitWhileLive < 2) failures.push(`while the run was live the time split showed ${splitWhileLive} process(es), not the learner and its actor`);
  }
  // --expect-FLAG: page.counts[COUNT], what it counts.
  const expectations = [['tradeoff', 'tradeoff', 'n_mcts values'], ['curves', 'curves', 'curves'],
                        ['points', 'tradeoff_points', 'points'], ['best', 'best', 'best marks']];
  for (const [flag, count, what] of expectations) {
    const expected = args['expect-' + flag];
    const drawn = last && last.counts ? last.counts[count] : undefined;
    if (expected !== undefined && drawn !== Number(expected)) {
      failures.push(`the trade-off drew ${drawn} ${what}, expected ${expected}`);
    }
  }
  if (args['expect-links'] && result.links !== Number(args['expect-links'])) {
    failures.push(`${result.links} run links, expected ${args['expect-links']}`);
  }
  if (args.screenshot) {
    const { data } = await page('Page.captureScreenshot', { format: 'png', captureBeyondViewport: true });
    writeFileSync(args.screenshot, Buffer.from(data, 'base64'));
  }
  // Events still in flight.
  await sleep(100);
  errors.push(...(last ? last.errors : []));
  if (errors.length) failures.push('JavaScript errors: ' + errors.join('; '));
  result.failures = failures;
  console.log(JSON.stringify(result));
  await send('Browser.close').catch(() => {});
}

const watchdog = setTimeout(() => {
  console.log(JSON.stringify({ url: args.url, failures: ['timed out'] }));
  browser.kill('SIGKILL');
  process.exit(1);
}, timeoutMs + 20000);

main().catch((error) => {
  failures.push(String(error));
  console.log(JSON.stringify({ url: args.url, failures }));
}).finally(() => {
  clearTimeout(watchdog);
  process.exitCode = failures.length ? 1 : 0;
  // Chromium's helpers may still be writing its profile as it exits.
  browser.once('exit', () => {
    try {
      rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
    } catch {}
  });
  browser.kill('SIGKILL');
});
