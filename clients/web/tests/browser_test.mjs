// The web frontend in a real browser (Debian's headless chromium driven by playwright-core)
// against a running swingfree-server: the page loads without console errors; the paper case
// through the form shows plots and the animation, with the figures the API gives; a bad input
// shows the API's message at its field; in trainee mode keys move the crane, the swing plot
// grows and a score appears. Screenshots of each step go to SCREENSHOT_DIR.
// usage: node browser_test.mjs BASE_URL SCREENSHOT_DIR
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';

const [base, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const consoleErrors = [];
let page;

function check(ok, what) {
  if (!ok) throw new Error(`FAIL: ${what}`);
  console.log(`ok: ${what}`);
}

async function api(method, path, body) {
  const res = await fetch(base + path, { method, headers: { 'Content-Type': 'application/json' },
    body: body && JSON.stringify(body) });
  return { status: res.status, body: await res.json() };
}

const paperCase = { start: { slew: 0, luff: 65, hoist: 1 }, end: { slew: 40, luff: 35, hoist: 1 },
  model: 'paper-servo', objective: 'min_time' };
const points = (id) => page.$eval(`#${id}`, (c) => Number(c.dataset.points || 0));
const shot = (name) => page.screenshot({ path: `${shots}/${name}.png`, fullPage: true });

async function explorer() {
  await page.click('#compute');
  await page.waitForSelector('[data-figure="duration_s"][data-value]:not([data-value=""])', { timeout: 90000 });
  for (const id of ['ex-plot-rates', 'ex-plot-joints', 'ex-plot-swing']) {
    check((await points(id)) > 100, `plot ${id} drawn`);
  }
  await page.click('#ex-play');
  await page.waitForTimeout(1500);
  const t = await page.$eval('#ex-top', (c) => Number(c.dataset.t));
  check(t > 0.5, `the animation plays (t = ${t} s)`);
  // The figures on the page are the API's for the same request (a cache hit by now).
  const m = (await api('POST', '/v1/maneuvers', paperCase)).body.result;
  // The page keeps each figure's exact value (empty where the API has null: never settled).
  const figure = (k) => page.$eval(`[data-figure="${k}"]`, (e) => e.dataset.value);
  const same = async (k, v) => check((await figure(k)) === (v === null ? '' : String(v)), `${k} ${v} as the API's`);
  await same('duration_s', m.duration_s);
  const metrics = m.metrics.servo;
  await same('settle_time_s', metrics.settle_time_s);
  await same('residual_pct', Math.max(metrics.residual_fraction_tangential_pct, metrics.residual_fraction_radial_pct));
  check(await page.$eval('#ex-csv', (a) => !a.hidden && a.href.startsWith('blob:')), 'CSV download offered');
  await shot('02_explorer_paper_case');
}

async function badInput() {
  await page.fill('[data-path="start.luff"]', '95');
  await page.click('#compute');
  const shown = await page.waitForSelector('.error[data-error-for="start.luff"]', { timeout: 10000 });
  const api400 = await api('POST', '/v1/maneuvers', { ...paperCase, start: { slew: 0, luff: 95, hoist: 1 } });
  check(api400.status === 400 && api400.body.error.path === 'start.luff', 'the API refuses luff 95 at start.luff');
  check((await shown.textContent()) === api400.body.error.message, `the page shows "${api400.body.error.message}" at the field`);
  await shot('03_explorer_bad_input');
  await page.fill('[data-path="start.luff"]', '65');
}

async function trainee() {
  await page.click('#tab-trainee');
  await page.click('#train-start');
  await page.waitForSelector('body[data-session]');
  await page.waitForSelector('[data-state="slew"]');
  const slew0 = Number(await page.$eval('[data-state="slew"]', (e) => e.dataset.value));
  await page.waitForTimeout(300);
  const before = await points('tr-plot-swing');
  await page.keyboard.down('ArrowLeft');
  await page.keyboard.down('ArrowDown');
  await page.waitForTimeout(2000);
  await page.keyboard.up('ArrowLeft');
  await page.keyboard.up('ArrowDown');
  await page.waitForTimeout(1500);
  const slew1 = Number(await page.$eval('[data-state="slew"]', (e) => e.dataset.value));
  check(slew1 > slew0 + 5, `the left key slews the crane (${slew0.toFixed(2)} -> ${slew1.toFixed(2)} deg)`);
  const after = await points('tr-plot-swing');
  check(after > before + 100, `the swing plot grows (${before} -> ${after} points)`);
  await shot('04_trainee_driving');
  await page.click('#train-finish');
  await page.waitForSelector('#tr-score[data-ready="true"]', { timeout: 90000 });
  check((await page.$$('#tr-score table tr')).length >= 5, 'a score appears');
  check((await points('tr-plot-compare')) > after, 'both swings are plotted');
  await shot('05_trainee_score');
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
});
let failed = false;
try {
  page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.on('console', (msg) => { if (msg.type() === 'error') consoleErrors.push(msg.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  await page.goto(base + '/');
  await page.waitForSelector('body[data-ready="true"]', { timeout: 15000 });
  await shot('01_loaded');
  check(consoleErrors.length === 0, `the page loads without console errors ${consoleErrors.join('; ')}`);
  await explorer();
  await badInput();
  await trainee();
  // The bad input's 400 is logged by the browser as a failed resource load: the only error allowed.
  const unexpected = consoleErrors.filter((e) => !e.includes('400 (Bad Request)'));
  check(unexpected.length === 0, `no console errors ${unexpected.join('; ')}`);
} catch (e) {
  failed = true;
  console.error(e.message);
  if (page) await shot('failure').catch(() => {});
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
