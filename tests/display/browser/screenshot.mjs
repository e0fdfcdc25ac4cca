// A picture of a running tma-display for the README (not a test): waits until the page
// draws at least --min-aircraft aircraft, selects --select (or the first advised aircraft)
// so the plan steps show, and saves --out (with --watch-s, again at each new most aircraft). Usage:
//   node tests/display/browser/screenshot.mjs --url http://127.0.0.1:8090/ --out docs/images/x.png
import { chromium } from "playwright-core";

const a = { chromium: process.env.TMA_CHROMIUM || "/usr/bin/chromium", min_aircraft: "6", timeout_s: "300" };
for (let i = 2; i < process.argv.length; i += 2) a[process.argv[i].replace(/^--/, "").replace(/-/g, "_")] = process.argv[i + 1];
const browser = await chromium.launch({ executablePath: a.chromium, headless: true, args: ["--no-sandbox"] });
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 950 } });
  await page.goto(a.url);
  await page.waitForFunction((n) => window.tmaDisplay && window.tmaDisplay.aircraftCount() >= n, Number(a.min_aircraft),
                             { timeout: 1000 * Number(a.timeout_s), polling: 200 });
  await page.waitForTimeout(Number(a.settle_ms || 3000));  // trails fill
  const shoot = async () => {
    await page.evaluate((id) => {
      const s = window.tmaDisplay.snapshot();
      window.tmaDisplay.select(id || s.aircraft[0]);
    }, a.select || null);
    await page.waitForTimeout(300);
    await page.screenshot({ path: a.out });
    const s = await page.evaluate(() => window.tmaDisplay.snapshot());
    console.log("screenshot:", a.out, `update ${s.update}, ${s.aircraft.length} aircraft, ${s.conflicts.length} conflicts`);
    return s.aircraft.length;
  };
  let most = await shoot();
  // --watch-s N: for N s more, shoot again whenever the page draws more aircraft than the
  // last picture had (the busiest moment of a replay).
  const until = Date.now() + 1000 * Number(a.watch_s || 0);
  while (Date.now() < until) {
    await page.waitForTimeout(500);
    if ((await page.evaluate(() => window.tmaDisplay.aircraftCount())) > most) most = await shoot();
  }
} finally {
  await browser.close();
}
