// The live display against the plant's own record: tma-advisord and tma-plant on a test's
// DDS domain (config/service/test: the head-on pair 8 km apart, a 20x clock), tma-display
// subscribed and the page in Debian's headless Chromium (playwright-core), connected before
// the plant's first state. The plant writes the advisory it flew each aircraft-step by
// (advisories.csv: the service's update, the controller terms, the flags). Checks:
//  - the service predicted the pair's conflict in some update (both advisories flagged
//    predicted_conflict), and at each such update the page drew the conflict line between
//    WEST and EAST (the page's log of the lines it drew, window.tmaDisplay.conflictsDrawn);
//  - in every frame the page showed, each aircraft's data block shows the advisory the
//    plant flew that aircraft by for the advisory's update (the frame says which):
//    ">Hhhh FLfff sssktvvvfpm", heading, altitude, speed and vertical rate as the plant
//    received them, rounded as a controller reads them; at least half the blocks shown are
//    compared, and the page showed the advisory of each update the plant flew by (but the
//    last, which the page may not get before the plant ends);
//  - every update received is drawn.
// Screenshots: conflict_live.png (the first conflict drawn), advice_live.png.
// Exit 0 when all hold, 1 with the reasons, 2 on a setup error. Run by test_display_browser.
import path from "node:path";
import { chromium } from "playwright-core";
import { Children, cpuSeconds, displayUrl, finish, parseArgs, runCheck, readCsv, sleep, waitConnected, waitLog } from "./live_common.mjs";

const a = parseArgs("check_live_advice", { domain: "150" }, ["display", "advisord", "plant", "source", "out"]);
const cfg = path.join(a.source, "config/service/test/advisord.yaml");
const scenario = path.join(a.source, "config/service/test/head_on.yaml");
const PAIR = "EAST,WEST";
const children = new Children(a.out);

/** C++ std::round (half away from zero), as display_json.cpp rounds the terms. */
const roundAway = (x) => Math.sign(x) * Math.round(Math.abs(x));

/** The data block's advisory line for the plant's terms, as display.js writes it. */
function adviceLine(r) {
  const hdg = roundAway(Number(r.heading_deg)), ft = roundAway(Number(r.altitude_ft));
  const kt = roundAway(Number(r.speed_kt)), fpm = roundAway(Number(r.vertical_rate_fpm));
  const alt = ft >= 6000 ? `FL${String(Math.round(ft / 100)).padStart(3, "0")}` : `A${Math.round(ft / 100) * 100}`;
  return `>H${String(hdg).padStart(3, "0")} ${alt} ${kt}kt ${fpm >= 0 ? "+" + fpm : fpm}fpm`;
}

async function main() {
  const failures = [];
  const t0 = Date.now();
  const display = children.start("display", a.display, ["--service", cfg, "--domain", a.domain, "--listen", "127.0.0.1:0"]);
  const url = await displayUrl(a.out);
  children.start("advisord", a.advisord, [cfg, "--domain", a.domain, "--threads", "1"]);
  const browser = await chromium.launch({ executablePath: a.chromium, headless: true, args: ["--no-sandbox"] });
  const shown = [];  // snapshots of the frames the page showed
  let plantCode = null, drawnLog = [], counters = null;
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    page.on("pageerror", (e) => failures.push(`page error: ${e.message}`));
    await page.goto(url);
    await waitConnected(page, 15000);
    // The conflict is predicted in the first update only: the display must read the
    // service's advisories and status before it (each topic's endpoints match on their own,
    // late under load), and the plant starts when the display reads its states too.
    await waitLog(a.out, "display", [/advisories from 1 writer/, /status from 1 writer/], 15000);
    const cpu0 = cpuSeconds(display.pid), wall0 = Date.now();
    const plant = children.start("plant", a.plant, [scenario, "--domain", a.domain, "--network", "loopback", "--rate", "20", "--quiet",
                                                    "--wait-readers", "2", "--out", path.join(a.out, "plant")]);
    const plantDone = new Promise((r) => plant.on("exit", (code) => r(code)));
    let conflictShot = false;
    const until = Date.now() + 60000;
    while (plantCode === null && Date.now() < until) {
      const s = await page.evaluate(() => window.tmaDisplay.snapshot());
      if (!(shown.length && shown[shown.length - 1].framesReceived === s.framesReceived)) {
        shown.push(s);
        if (shown.length === 8) await page.screenshot({ path: path.join(a.out, "advice_live.png") });
      }
      if (!conflictShot && s.conflicts.length) {
        conflictShot = true;
        await page.screenshot({ path: path.join(a.out, "conflict_live.png") });
      }
      plantCode = await Promise.race([plantDone, sleep(20).then(() => null)]);
    }
    const cpuShare = (cpuSeconds(display.pid) - cpu0) / ((Date.now() - wall0) / 1000);
    if (plantCode === null) failures.push("tma-plant did not finish within 60 s");
    drawnLog = await page.evaluate(() => window.tmaDisplay.conflictsDrawn());
    counters = await page.evaluate(() => window.tmaDisplay.snapshot());
    console.log(`check_live_advice: display CPU ${(100 * cpuShare).toFixed(1)} % of one core while the plant ran`);
  } finally {
    await browser.close();
    await children.stop(failures, "check_live_advice");
  }
  if (plantCode !== 0 && plantCode !== 1) failures.push(`tma-plant ended with ${plantCode} (see plant.log)`);
  if (counters.framesDrawn < counters.framesReceived - 1) {
    failures.push(`${counters.framesReceived} updates received, ${counters.framesDrawn} drawn`);
  }

  // The plant's record: update -> id -> the row it flew by.
  const rows = readCsv(path.join(a.out, "plant/advisories.csv"));
  const byUpdate = new Map();
  for (const r of rows) {
    if (!byUpdate.has(r.update)) byUpdate.set(r.update, new Map());
    byUpdate.get(r.update).set(r.id, r);
  }
  const seenUpdates = new Set(shown.filter((s) => s.hasStatus).map((s) => String(s.update)));

  // A conflict the service predicted, drawn at each update of it that the page showed.
  const flagged = [...byUpdate.entries()]
    .filter(([, m]) => PAIR.split(",").every((id) => m.get(id) && m.get(id).predicted_conflict === "1"))
    .map(([u]) => u);
  const drawnAt = new Set(drawnLog.filter((d) => [d.a, d.b].sort().join(",") === PAIR).map((d) => String(d.update)));
  if (!flagged.length) failures.push("the service predicted no conflict between the pair in any update (scenario too easy?)");
  const flaggedShown = flagged.filter((u) => seenUpdates.has(u));
  if (flagged.length && !flaggedShown.length) failures.push(`the page showed none of the conflict's updates ${flagged}`);
  for (const u of flaggedShown) {
    if (!drawnAt.has(u)) failures.push(`update ${u}: the service predicted the ${PAIR} conflict, the page drew no line`);
  }

  // Each aircraft's data block against the advisory of the same update the plant flew it by.
  let compared = 0, blocks = 0;
  const shownAdvice = new Set();  // "update id" pairs shown
  for (const s of shown) {
    for (const [id, lines] of Object.entries(s.blocks)) {
      blocks += 1;
      const u = s.adviceUpdates[id];
      if (u === undefined) continue;  // no advisory yet: no advisory line to check
      shownAdvice.add(`${u} ${id}`);
      const r = byUpdate.get(String(u)) && byUpdate.get(String(u)).get(id);
      if (!r) continue;  // the plant flew it by another update's advisory (or none)
      compared += 1;
      const want = adviceLine(r);
      const got = lines.find((l) => l.startsWith(">")) || "(no advisory line)";
      if (!got.startsWith(want)) failures.push(`advisory ${u} ${id}: data block '${got}', the plant flew by '${want}'`);
    }
  }
  if (compared < blocks / 2 || compared === 0) {
    failures.push(`only ${compared} of ${blocks} data blocks shown have an advisory the plant flew by`);
  }
  const lastFlown = Math.max(...rows.map((r) => Number(r.update)));
  const unshown = rows.filter((r) => Number(r.update) < lastFlown && !shownAdvice.has(`${r.update} ${r.id}`));
  if (unshown.length) {
    failures.push(`the plant flew by ${unshown.length} advisories the page never showed: ` +
                  unshown.slice(0, 5).map((r) => `${r.update} ${r.id}`).join(", "));
  }
  console.log(`check_live_advice: ${shown.length} frames shown (${seenUpdates.size} with a status); conflict predicted at update(s) ${flagged.join(" ") || "none"}, ` +
              `line drawn at ${[...drawnAt].join(" ") || "none"}; ${compared} of ${blocks} data blocks compared with the ` +
              `plant's advisories; frames received ${counters.framesReceived}, drawn ${counters.framesDrawn}; ` +
              `${((Date.now() - t0) / 1000).toFixed(1)} s`);
  finish("check_live_advice", failures);
}

runCheck("check_live_advice", main, children);
