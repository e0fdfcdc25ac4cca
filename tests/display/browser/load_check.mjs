// tma-display under load (issue 19: "40 aircraft at a 20x clock: the page keeps up, every
// update drawn, measured in the browser; the display process under 5 % of one core on
// average"). A measurement, not a unit test: it runs tma-advisord and tma-plant on
// config/service/test/forty.yaml (40 aircraft from update 0, 60 updates, a 20x clock: one
// update each 0.5 s) on its own DDS domain, tma-display subscribed, one page in Debian's
// headless Chromium connected before the plant's first state, and prints:
//  - frames received by the page and drawn (each drawn before the next replaced it; the
//    service's updates among them, to set against its count in tma-plant's summary), the
//    aircraft drawn at most, each frame's wait from its event to its drawing (mean, max)
//    and a draw's own time (mean, max), all measured in the page;
//  - the display process's CPU time over the plant's run as a share of one core;
//  - the service's updates, deadlines met and mean solve time, from tma-plant's summary.
// Exit 0 when every update received was drawn and the CPU share is under --max-cpu-pct
// (default 5), 1 otherwise, 2 on a setup error. With --shot 1 it saves OUT/forty.png once all
// 40 are drawn (a screenshot holds the page's rendering: the latencies then count it).
// scripts/display-load.sh runs it on a build.
import { readFileSync } from "node:fs";
import path from "node:path";
import { chromium } from "playwright-core";
import { Children, cpuSeconds, displayUrl, finish, parseArgs, runCheck, sleep, waitConnected } from "./live_common.mjs";

const a = parseArgs("load_check", { domain: "151", rate: "20", max_cpu_pct: "5" },
                    ["display", "advisord", "plant", "source", "out"]);
const cfg = path.join(a.source, "config/service/test/advisord.yaml");
const scenario = a.scenario || path.join(a.source, "config/service/test/forty.yaml");
const children = new Children(a.out);

async function main() {
  const failures = [];
  const display = children.start("display", a.display, ["--service", cfg, "--domain", a.domain, "--listen", "127.0.0.1:0",
                                                        "--rate", a.rate]);
  const url = await displayUrl(a.out);
  children.start("advisord", a.advisord, [cfg, "--domain", a.domain, "--threads", "1", "--rate", a.rate]);
  const browser = await chromium.launch({ executablePath: a.chromium, headless: true, args: ["--no-sandbox"] });
  let r = null;
  try {
    const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
    page.on("pageerror", (e) => failures.push(`page error: ${e.message}`));
    await page.goto(url);
    await waitConnected(page, 15000);
    const plant = children.start("plant", a.plant, [scenario, "--domain", a.domain, "--network", "loopback", "--rate", a.rate, "--quiet",
                                                    "--out", path.join(a.out, "plant")]);
    const plantDone = new Promise((res) => plant.on("exit", (code) => res(code)));
    const cpu0 = cpuSeconds(display.pid), wall0 = Date.now();
    let maxAircraft = 0, code = null, shot = false;
    while (code === null && Date.now() - wall0 < 300000) {
      const s = await page.evaluate(() => window.tmaDisplay.snapshot());
      maxAircraft = Math.max(maxAircraft, s.aircraft.length);
      if (a.shot === "1" && !shot && s.aircraft.length >= 40 && s.hasStatus) {
        shot = true;
        await page.screenshot({ path: path.join(a.out, "forty.png") });
      }
      code = await Promise.race([plantDone, sleep(250).then(() => null)]);
    }
    const wallS = (Date.now() - wall0) / 1000, cpuS = cpuSeconds(display.pid) - cpu0;
    await sleep(500);  // the last frames
    const c = await page.evaluate(() => ({ ...window.tmaDisplay.snapshot(), stats: window.tmaDisplay.drawStats() }));
    r = { code, wallS, cpuS, maxAircraft, c };
  } finally {
    await browser.close();
    await children.stop(failures, "load_check");
  }
  const { code, wallS, cpuS, maxAircraft, c } = r;
  const st = c.stats, cpuPct = (100 * cpuS) / wallS;
  const summary = readFileSync(path.join(a.out, "plant.log"), "utf8").split("\n").filter((l) => l.startsWith("service:"));
  console.log(`load_check: ${path.basename(scenario)} at ${a.rate}x on DDS domain ${a.domain}, plant ran ${wallS.toFixed(1)} s ` +
              `(exit ${code})`);
  console.log(`load_check: page: ${c.framesReceived} frames received, ${c.framesDrawn} drawn (${st.updates} of them ` +
              `service updates with their status), up to ${maxAircraft} ` +
              `aircraft; event to drawn ${(st.latencySumMs / Math.max(1, st.frames)).toFixed(1)} ms mean, ` +
              `${st.latencyMaxMs.toFixed(1)} ms max; a draw ${(st.drawSumMs / Math.max(1, st.draws)).toFixed(1)} ms mean, ` +
              `${st.drawMaxMs.toFixed(1)} ms max (${st.draws} draws)`);
  console.log(`load_check: tma-display CPU ${cpuS.toFixed(2)} s in ${wallS.toFixed(1)} s: ${cpuPct.toFixed(2)} % of one core`);
  if (summary.length) console.log(`load_check: ${summary[0]}`);
  if (c.framesDrawn < c.framesReceived - 1) failures.push(`${c.framesReceived} frames received, ${c.framesDrawn} drawn`);
  const seen = /service: (\d+) updates seen/.exec(summary[0] || "");
  if (seen && st.updates < Number(seen[1])) {
    failures.push(`the plant saw ${seen[1]} service updates, the page drew ${st.updates}`);
  }
  if (maxAircraft < 40 && !a.scenario) failures.push(`at most ${maxAircraft} aircraft drawn (want 40)`);
  if (cpuPct >= Number(a.max_cpu_pct)) failures.push(`display CPU ${cpuPct.toFixed(2)} % of one core (want < ${a.max_cpu_pct} %)`);
  finish("load_check", failures);
}

runCheck("load_check", main, children);
