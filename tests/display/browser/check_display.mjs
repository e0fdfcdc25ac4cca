// Drives Debian's headless Chromium (playwright-core, no browser download) against
// tma-display playing back a finished run, and checks what the page draws against the
// run's own trajectory.csv:
//  - at every update the page shows, the aircraft it draws are exactly those active in the
//    trajectory at that step;
//  - the status panel's update number advances, and shows the update drawn;
//  - with --expect-conflict A,B: a conflict line is drawn between A and B at some update;
//  - with --all-drawn 1: every update that came after the page connected was drawn (the
//    page counts them);
//  - screenshots go to --out.
// Exit 0 when every check holds; 1 with the reasons otherwise; 2 on a usage or setup error.
// Run by tests/display/test_display_browser.cpp (ctest label "browser").
import { spawn } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import path from "node:path";
import { chromium } from "playwright-core";

function parseArgs(argv) {
  const a = { rate: "50", watch_s: "8", chromium: process.env.TMA_CHROMIUM || "/usr/bin/chromium", min_updates: "5" };
  for (let i = 2; i < argv.length; i += 2) {
    const k = argv[i].replace(/^--/, "").replace(/-/g, "_");
    a[k] = argv[i + 1];
  }
  for (const need of ["display", "run", "scenario", "out"]) {
    if (!a[need]) { console.error(`check_display: --${need} is required`); process.exit(2); }
  }
  return a;
}

/** step -> sorted ids active in the run at that step (trajectory.csv: one row per aircraft per step). */
function activeByStep(csvPath) {
  const lines = readFileSync(csvPath, "utf8").trim().split("\n");
  const head = lines[0].split(",");
  const iStep = head.indexOf("step"), iId = head.indexOf("id");
  const m = new Map();
  for (const line of lines.slice(1)) {
    const c = line.split(",");
    const step = Number(c[iStep]);
    if (!m.has(step)) m.set(step, []);
    m.get(step).push(c[iId]);
  }
  for (const ids of m.values()) ids.sort();
  return m;
}

/** Starts tma-display on a free loopback port; resolves with its URL and process. */
function startDisplay(a) {
  // From the run's first step whenever the browser comes (a loaded machine starts it late).
  const args = ["--play", a.run, "--scenario", a.scenario, "--rate", a.rate, "--listen", "127.0.0.1:0",
                "--wait-for-browser"];
  if (a.solver) args.push("--solver", a.solver);
  const proc = spawn(a.display, args, { stdio: ["ignore", "pipe", "pipe"] });
  let log = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`tma-display printed no URL in 10 s:\n${log}`)), 10000);
    proc.stderr.on("data", (d) => { log += d; });
    proc.stdout.on("data", (d) => {
      log += d;
      const m = /serving (http:\/\/\S+)/.exec(log);
      if (m) { clearTimeout(timer); resolve({ url: m[1], proc }); }
    });
    proc.on("exit", (code) => { clearTimeout(timer); reject(new Error(`tma-display exited (${code}):\n${log}`)); });
  });
}

async function main() {
  const a = parseArgs(process.argv);
  mkdirSync(a.out, { recursive: true });
  const active = activeByStep(path.join(a.run, "trajectory.csv"));
  const expectPair = a.expect_conflict ? a.expect_conflict.split(",").sort() : null;
  const failures = [];
  const t0 = Date.now();

  const { url, proc } = await startDisplay(a);
  // The display's CPU time over the watch (utime + stime, /proc/PID/stat, 1/100 s ticks).
  const cpuS = () => { const f = readFileSync(`/proc/${proc.pid}/stat`, "utf8").split(") ")[1].split(" ");
                       return (Number(f[11]) + Number(f[12])) / 100; };
  const cpu0 = cpuS(), wall0 = Date.now();
  const browser = await chromium.launch({ executablePath: a.chromium, headless: true, args: ["--no-sandbox"] });
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    page.on("pageerror", (e) => failures.push(`page error: ${e.message}`));
    page.on("console", (m) => { if (m.type() === "error") failures.push(`console error: ${m.text()}`); });
    await page.goto(url);
    await page.waitForFunction(() => window.tmaDisplay && window.tmaDisplay.lastUpdate() !== null, null, { timeout: 15000 });

    const seen = [];            // updates in the order the page showed them
    let mismatches = 0, conflictSeenAt = null, shotMid = false;
    const until = Date.now() + 1000 * Number(a.watch_s);
    while (Date.now() < until) {
      const s = await page.evaluate(() => window.tmaDisplay.snapshot());
      if (seen[seen.length - 1] !== s.update) {
        seen.push(s.update);
        const expected = active.get(s.update) || [];
        const shown = [...s.aircraft].sort();
        if (JSON.stringify(shown) !== JSON.stringify(expected)) {
          mismatches += 1;
          failures.push(`update ${s.update}: page draws ${shown.length} aircraft [${shown}], the run has ` +
                        `${expected.length} [${expected}]`);
        }
        if (String(s.update) !== s.statusUpdateText) {
          // The panel is written in the same handler as the frame; a difference is a bug.
          failures.push(`update ${s.update}: the status panel says update ${s.statusUpdateText}`);
        }
        if (expectPair && conflictSeenAt === null &&
            s.conflicts.some((p) => JSON.stringify([...p].sort()) === JSON.stringify(expectPair))) {
          conflictSeenAt = s.update;
          await page.screenshot({ path: path.join(a.out, "conflict.png") });
        }
        if (!shotMid && s.aircraft.length >= Number(a.shot_min_aircraft || 1) && seen.length >= 3) {
          shotMid = true;
          await page.screenshot({ path: path.join(a.out, "display.png") });
        }
      }
      await page.waitForTimeout(40);
    }
    await page.screenshot({ path: path.join(a.out, "last.png") });
    const counters = await page.evaluate(() => window.tmaDisplay.snapshot());

    // Every update drawn: each frame that came after the page connected was on screen
    // before the next replaced it (the last may still be waiting for its animation frame).
    // Asked for at the 20x (2 updates a second); at 100x a screenshot (which holds
    // the page's rendering) can take longer than an update, so it is reported only.
    if (a.all_drawn === "1" && counters.framesDrawn < counters.framesReceived - 1) {
      failures.push(`${counters.framesReceived} updates received, ${counters.framesDrawn} drawn`);
    }
    const increasing = seen.every((u, i) => i === 0 || u > seen[i - 1]);
    if (!increasing) failures.push(`updates did not advance in order: ${seen.join(" ")}`);
    if (seen.length < Number(a.min_updates)) {
      failures.push(`only ${seen.length} updates shown in ${a.watch_s} s (want ${a.min_updates}): ${seen.join(" ")}`);
    }
    if (expectPair && conflictSeenAt === null) failures.push(`no conflict line between ${expectPair} was drawn`);
    console.log(`check_display: ${seen.length} updates shown (${seen[0]}..${seen[seen.length - 1]}), ` +
                `${mismatches} with other aircraft than the run, conflict ${expectPair ? expectPair + " at " + conflictSeenAt : "not asked"}, ` +
                `frames received ${counters.framesReceived}, drawn ${counters.framesDrawn}, display CPU ` +
                `${(100 * (cpuS() - cpu0) / ((Date.now() - wall0) / 1000)).toFixed(1)} % of one core, ` +
                `${((Date.now() - t0) / 1000).toFixed(1)} s`);
  } finally {
    await browser.close();
    proc.kill("SIGTERM");
  }
  if (failures.length) {
    console.error("check_display: FAILED\n  " + failures.slice(0, 20).join("\n  "));
    process.exit(1);
  }
}

main().catch((e) => { console.error(`check_display: ${e.stack || e}`); process.exit(2); });
