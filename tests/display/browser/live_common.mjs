// What the live browser checks share (check_live.mjs, check_live_advice.mjs,
// load_check.mjs): their arguments, child processes with a log each, the display's URL and
// CPU time, polling the page, and stopping what still runs.
import { spawn } from "node:child_process";
import { mkdirSync, openSync, readFileSync } from "node:fs";
import path from "node:path";

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** --key value pairs (dashes in keys become underscores) over `defaults`; exits 2 when one of `need` is missing. */
export function parseArgs(name, defaults, need) {
  const a = { chromium: process.env.TMA_CHROMIUM || "/usr/bin/chromium", ...defaults };
  for (let i = 2; i < process.argv.length; i += 2) a[process.argv[i].replace(/^--/, "").replace(/-/g, "_")] = process.argv[i + 1];
  for (const k of need) {
    if (!a[k]) { console.error(`${name}: --${k} is required`); process.exit(2); }
  }
  mkdirSync(a.out, { recursive: true });
  return a;
}

/** Child processes of one check, each logging to OUT/NAME.log. */
export class Children {
  constructor(outDir) { this.outDir = outDir; this.list = []; }

  start(name, exe, args) {
    const log = openSync(path.join(this.outDir, `${name}.log`), "w");
    const p = spawn(exe, args, { stdio: ["ignore", log, log] });
    this.list.push(p);
    return p;
  }

  /** Stops what still runs, as a person would (SIGINT); each must be gone within 5 s, else a failure. */
  async stop(failures, name) {
    const running = this.list.filter((p) => p.exitCode === null && p.signalCode === null);
    await Promise.all(running.map(async (p) => {
      const t = Date.now();
      const exited = new Promise((r) => p.on("exit", r));
      p.kill("SIGINT");
      if ((await Promise.race([exited.then(() => "ok"), sleep(5000).then(() => "late")])) === "late") {
        failures.push(`${path.basename(p.spawnfile)} (pid ${p.pid}) did not stop within 5 s of SIGINT`);
        p.kill("SIGKILL");
      } else {
        console.log(`${name}: ${path.basename(p.spawnfile)} stopped ${Date.now() - t} ms after SIGINT`);
      }
    }));
  }

  kill() { for (const p of this.list) if (p.exitCode === null) p.kill("SIGKILL"); }
}

/** The URL tma-display prints in OUT/display.log; throws after 10 s without one. */
export async function displayUrl(outDir) {
  for (let i = 0; i < 100; ++i) {
    await sleep(100);
    const m = /serving (http:\/\/\S+)/.exec(readFileSync(path.join(outDir, "display.log"), "utf8"));
    if (m) return m[1];
  }
  throw new Error("tma-display printed no URL in 10 s (see display.log)");
}

/** Waits until OUT/NAME.log matches every pattern; throws after timeoutMs naming those missing. */
export async function waitLog(outDir, name, patterns, timeoutMs) {
  const t0 = Date.now();
  let missing = patterns;
  while (Date.now() - t0 < timeoutMs) {
    const log = readFileSync(path.join(outDir, `${name}.log`), "utf8");
    missing = patterns.filter((p) => !p.test(log));
    if (!missing.length) return;
    await sleep(50);
  }
  throw new Error(`${name}.log has no ${missing.join(", ")} after ${timeoutMs} ms`);
}

/** utime + stime of a process (/proc/PID/stat, in clock ticks of 1/100 s), in seconds. */
export function cpuSeconds(pid) {
  const f = readFileSync(`/proc/${pid}/stat`, "utf8").split(") ")[1].split(" ");
  return (Number(f[11]) + Number(f[12])) / 100;
}

/** Polls the page's snapshot every 20 ms until fn(snapshot) holds: {s, ms}; throws after timeoutMs. */
export async function waitFor(page, fn, timeoutMs, what) {
  const t0 = Date.now();
  while (Date.now() - t0 < timeoutMs) {
    const s = await page.evaluate(() => window.tmaDisplay.snapshot());
    if (fn(s)) return { s, ms: Date.now() - t0 };
    await sleep(20);
  }
  throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
}

/** The page connected to the display's event stream (its badge says so). */
export async function waitConnected(page, timeoutMs) {
  await page.waitForFunction(() => document.getElementById("connection").textContent === "connected", null,
                             { timeout: timeoutMs });
}

/** A CSV file's rows as objects keyed by its header. */
export function readCsv(file) {
  const lines = readFileSync(file, "utf8").trim().split("\n");
  const head = lines[0].split(",");
  return lines.slice(1).map((l) => Object.fromEntries(l.split(",").map((v, i) => [head[i], v])));
}

/** Ends a check: exit 0 when `failures` is empty, else prints them and exits 1 (not waiting for pending timers). */
export function finish(name, failures) {
  if (failures.length) {
    console.error(`${name}: FAILED\n  ` + failures.slice(0, 20).join("\n  "));
    process.exit(1);
  }
  process.exit(0);
}

/** Runs a check's main; a throw is a setup error: its children killed, exit 2. */
export function runCheck(name, main, children) {
  main().catch((e) => {
    children.kill();
    console.error(`${name}: ${e.stack || e}`);
    process.exit(2);
  });
}
