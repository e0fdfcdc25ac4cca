// tma-display's page: a plan view of the TMA in local metres (x east, y north of the
// airport reference point) drawn on a canvas, fed by the server's Server-Sent Events
// ("scene" once, then a "frame" per update). No libraries: the page must work with no
// internet, and a canvas is all a plan view needs.
"use strict";

(() => {
  const TRAIL_POINTS = 12;        // positions kept behind each aircraft (12 updates: 2 min at 10 s)
  const CHART_UPDATES = 120;      // solve times in the chart (20 min at 10 s)
  const GONE_AFTER_INTERVALS = 2; // no status this many intervals: "service gone" (issue 19)
  const COLOURS = { arrival: "#5ec8ff", departure: "#ffb347", conflict: "#ff4040", boundary: "#4f6b85",
                    runway: "#e8e8e8", envelope: "#3f8f5f", join: "#b0ff80", text: "#d8e0e8" };
  const FT_PER_M = 1 / 0.3048;

  const plan = document.getElementById("plan");
  const ctx = plan.getContext("2d");
  const chart = document.getElementById("solve-chart");

  const state = {
    scene: null,
    frame: null,
    trails: new Map(),         // id -> [[x, y], ...], oldest first
    solveTimes: [],            // [{update, solve_ms, budget_ms}]
    lastStatusWallMs: 0,       // performance.now() of the last status
    statusIntervalsMs: [],     // wall gaps between statuses, to learn the interval when rates differ
    framesReceived: 0,
    framesDrawn: 0,
    drawnUpdate: null,
    conflictsDrawn: [],
    // How the drawing keeps up (load checks read it): frames and service updates (frames with
    // a status) drawn, each frame's wait from its event to the end of its first draw, and
    // each draw's own time, in ms.
    drawStats: { frames: 0, updates: 0, latencySumMs: 0, latencyMaxMs: 0, draws: 0, drawSumMs: 0, drawMaxMs: 0 },        // [{update, a, b}]: the lines each frame drew, when first drawn (tests read it)
    selected: null,
    ended: false,
    connected: false,
    view: { cx: 0, cy: 0, mPerPx: 100 },  // centre (m) and scale
    dirty: true,
  };

  // ---- view: metres <-> pixels --------------------------------------------------------
  function toPx(x, y) {
    const v = state.view;
    return [plan.clientWidth / 2 + (x - v.cx) / v.mPerPx, plan.clientHeight / 2 - (y - v.cy) / v.mPerPx];
  }
  function toM(px, py) {
    const v = state.view;
    return [v.cx + (px - plan.clientWidth / 2) * v.mPerPx, v.cy - (py - plan.clientHeight / 2) * v.mPerPx];
  }
  function fitView() {
    const r = state.scene ? state.scene.tma_radius_m : 30000;
    const span = Math.min(plan.clientWidth, plan.clientHeight) || 600;
    state.view = { cx: 0, cy: 0, mPerPx: (2.15 * r) / span };
    state.dirty = true;
  }
  function zoom(factor, px, py) {
    const before = toM(px, py);
    state.view.mPerPx = Math.min(2000, Math.max(5, state.view.mPerPx * factor));
    const after = toM(px, py);  // keep the point under the cursor where it was
    state.view.cx += before[0] - after[0];
    state.view.cy += before[1] - after[1];
    state.dirty = true;
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    plan.width = Math.round(plan.clientWidth * dpr);
    plan.height = Math.round(plan.clientHeight * dpr);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    state.dirty = true;
  }

  // ---- drawing ------------------------------------------------------------------------
  function drawScene() {
    const s = state.scene;
    if (!s) return;
    const [ox, oy] = toPx(0, 0);
    ctx.strokeStyle = COLOURS.boundary;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([8, 6]);
    ctx.beginPath();
    ctx.arc(ox, oy, s.tma_radius_m / state.view.mPerPx, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = COLOURS.boundary;
    ctx.font = "12px monospace";
    ctx.fillText(`TMA ${s.airport}  ${(s.tma_radius_m / 1852).toFixed(0)} NM`, ox + 6,
                 oy - s.tma_radius_m / state.view.mPerPx + 16);

    if (s.envelope && s.envelope.length) {
      ctx.fillStyle = "rgba(63, 143, 95, 0.18)";
      ctx.strokeStyle = COLOURS.envelope;
      ctx.beginPath();
      s.envelope.forEach(([x, y], i) => { const [px, py] = toPx(x, y); i ? ctx.lineTo(px, py) : ctx.moveTo(px, py); });
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    }
    for (const r of s.runways) {
      const [ax, ay] = toPx(r.threshold[0], r.threshold[1]);
      const [bx, by] = toPx(r.end[0], r.end[1]);
      ctx.strokeStyle = COLOURS.runway;
      ctx.lineWidth = 4;
      ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
      ctx.lineWidth = 1;
      ctx.fillStyle = COLOURS.runway;
      const use = [r.arrival ? "arr" : "", r.departure ? "dep" : ""].filter(Boolean).join("/");
      ctx.fillText(`${r.name}${use ? " (" + use + ")" : ""}`, ax + 6, ay + 14);
    }
    if (s.join_point) {
      const [jx, jy] = toPx(s.join_point[0], s.join_point[1]);
      ctx.strokeStyle = COLOURS.join;
      ctx.beginPath(); ctx.moveTo(jx - 6, jy); ctx.lineTo(jx, jy - 6); ctx.lineTo(jx + 6, jy); ctx.lineTo(jx, jy + 6);
      ctx.closePath(); ctx.stroke();
      ctx.fillStyle = COLOURS.join;
      ctx.fillText("join", jx + 8, jy - 4);
    }
  }

  function drawScaleBar() {
    // A round length near 120 px.
    const targetM = 120 * state.view.mPerPx;
    const pow = Math.pow(10, Math.floor(Math.log10(targetM)));
    const lengthM = [1, 2, 5, 10].map((k) => k * pow).filter((m) => m <= targetM).pop();
    const lengthPx = lengthM / state.view.mPerPx;
    const x0 = 16, y0 = plan.clientHeight - 20;
    ctx.strokeStyle = COLOURS.text; ctx.fillStyle = COLOURS.text; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(x0, y0 - 5); ctx.lineTo(x0, y0); ctx.lineTo(x0 + lengthPx, y0); ctx.lineTo(x0 + lengthPx, y0 - 5);
    ctx.stroke();
    ctx.lineWidth = 1;
    const label = lengthM >= 1000 ? `${lengthM / 1000} km` : `${lengthM} m`;
    ctx.fillText(`${label} (${(lengthM / 1852).toFixed(1)} NM)`, x0, y0 - 8);
  }

  function altitudeText(ft) {
    // Flight levels above the transition altitude (UK 6,000 ft; the TMA's own is not configured).
    return ft >= 6000 ? `FL${String(Math.round(ft / 100)).padStart(3, "0")}` : `A${Math.round(ft / 100) * 100}`;
  }

  // A plan step's engines: the throttle, or the speed brakes' share when they are out (at idle).
  function throttleText(p) {
    return p.speed_brake > 0 ? `SB ${Math.round(p.speed_brake * 100)}%` : p.throttle.toFixed(2);
  }

  function dataBlock(a) {
    const lines = [`${a.callsign} ${a.type}`, `${altitudeText(a.alt_ft)} ${a.gs_kt}kt`];
    if (a.advice) {
      const v = a.advice;
      const vs = v.vs_fpm >= 0 ? `+${v.vs_fpm}` : `${v.vs_fpm}`;
      const brakes = v.plan && v.plan.length && v.plan[0].speed_brake > 0 ? " SPD BRK" : "";
      lines.push(`>H${String(v.hdg_deg).padStart(3, "0")} ${altitudeText(v.alt_ft)} ${v.speed_kt}kt ${vs}fpm${brakes}`);
      // The landing sequence: place, runway, the delay being absorbed, wake category, priority.
      if (v.landing) {
        const l = v.landing;
        const prio = l.priority === "low_fuel" ? " MINFUEL" : l.priority === "emergency" ? " EMERG" : "";
        lines.push(`#${l.number} ${l.runway}${l.delay_s > 0 ? ` +${l.delay_s}s` : ""} ${l.wake}${prio}`);
      }
    }
    const flags = flagList(a);
    if (flags.length) lines.push(flags.join(" "));
    return lines;
  }

  function flagList(a) {
    const f = a.advice ? a.advice.flags : {};
    const out = [];
    if (f.fallback) out.push("FALLBACK");
    if (f.surrogate_type) out.push(`SURR:${a.advice.performance_type}`);
    if (f.no_feasible_plan || a.infeasible_plan) out.push("NO-PLAN");
    if (f.input_rejected) out.push("REJ");
    if (f.coasted) out.push("COAST");
    return out;
  }

  function drawAircraft(a, conflicted) {
    const colour = COLOURS[a.role] || COLOURS.text;
    const trail = state.trails.get(a.id) || [];
    ctx.fillStyle = colour;
    for (let i = 0; i < trail.length - 1; ++i) {  // the last trail point is the aircraft itself
      const [tx, ty] = toPx(trail[i][0], trail[i][1]);
      ctx.globalAlpha = 0.25 + (0.6 * i) / trail.length;
      ctx.fillRect(tx - 1.5, ty - 1.5, 3, 3);
    }
    ctx.globalAlpha = 1;
    const [px, py] = toPx(a.x_m, a.y_m);
    if (a.predicted && a.predicted.length) {
      ctx.strokeStyle = colour;
      ctx.setLineDash(a.dead_reckoned ? [2, 4] : [6, 4]);
      ctx.beginPath(); ctx.moveTo(px, py);
      for (const [x, y] of a.predicted) { const [qx, qy] = toPx(x, y); ctx.lineTo(qx, qy); }
      ctx.stroke();
      ctx.setLineDash([]);
    }
    // Symbol: a square for arrivals, a diamond for departures, with a heading vector.
    ctx.strokeStyle = conflicted ? COLOURS.conflict : colour;
    ctx.lineWidth = 2;
    ctx.beginPath();
    if (a.role === "departure") { ctx.moveTo(px, py - 6); ctx.lineTo(px + 6, py); ctx.lineTo(px, py + 6); ctx.lineTo(px - 6, py); ctx.closePath(); }
    else ctx.rect(px - 5, py - 5, 10, 10);
    ctx.stroke();
    const h = (a.hdg_deg * Math.PI) / 180;  // compass: clockwise from north
    ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(px + 16 * Math.sin(h), py - 16 * Math.cos(h)); ctx.stroke();
    ctx.lineWidth = 1;
    if (state.selected === a.id) {
      ctx.strokeStyle = "#ffffff";
      ctx.beginPath(); ctx.arc(px, py, 11, 0, 2 * Math.PI); ctx.stroke();
    }
    // Data block, with a leader line.
    const lines = dataBlock(a);
    const bx = px + 14, by = py - 14 - 13 * (lines.length - 1);
    ctx.strokeStyle = colour;
    ctx.beginPath(); ctx.moveTo(px + 4, py - 4); ctx.lineTo(bx - 2, by + 13 * (lines.length - 1) + 2); ctx.stroke();
    ctx.font = "12px monospace";
    lines.forEach((t, i) => {
      ctx.fillStyle = i >= 3 || (i === 2 && !a.advice) ? "#ffb347" : i === 2 ? "#c8f0c8" : colour;
      ctx.fillText(t, bx, by + 13 * i);
    });
  }

  /** Draws the frame's conflict lines; returns the pairs drawn ([a, b]). */
  function drawConflicts(byId) {
    const drawn = [];
    ctx.strokeStyle = COLOURS.conflict;
    ctx.fillStyle = COLOURS.conflict;
    ctx.lineWidth = 2.5;
    for (const c of state.frame.conflicts) {
      const a = byId.get(c.a), b = byId.get(c.b);
      if (!a || !b) continue;
      const [ax, ay] = toPx(a.x_m, a.y_m), [bx, by] = toPx(b.x_m, b.y_m);
      ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
      const inS = Math.max(0, Math.round(c.t_s - state.frame.time_s));
      ctx.fillText(`${(c.lateral_m / 1852).toFixed(1)} NM / ${c.vertical_ft} ft in ${inS} s`, (ax + bx) / 2 + 6, (ay + by) / 2 - 6);
      drawn.push([c.a, c.b]);
    }
    ctx.lineWidth = 1;
    return drawn;
  }

  function draw() {
    const t0 = performance.now();
    ctx.clearRect(0, 0, plan.clientWidth, plan.clientHeight);
    drawScene();
    const f = state.frame;
    if (f) {
      const byId = new Map(f.aircraft.map((a) => [a.id, a]));
      const conflicted = new Set(f.conflicts.flatMap((c) => [c.a, c.b]));
      const lines = drawConflicts(byId);
      for (const a of f.aircraft) drawAircraft(a, conflicted.has(a.id));
      if (state.drawnUpdate !== f.seq) {
        for (const [a, b] of lines) state.conflictsDrawn.push({ update: window.tmaDisplay.lastUpdate(), a, b });
        while (state.conflictsDrawn.length > 500) state.conflictsDrawn.shift();
        if (!f.backlog) state.framesDrawn += 1;
        state.drawnUpdate = f.seq;
      }
    }
    drawScaleBar();
    drawChart();
    const d = state.drawStats, t1 = performance.now();
    d.draws += 1; d.drawSumMs += t1 - t0; d.drawMaxMs = Math.max(d.drawMaxMs, t1 - t0);
    if (f && !f.backlog && f.receivedMs !== undefined && !f.drawnOnce) {
      f.drawnOnce = true;
      d.frames += 1; if (f.status) d.updates += 1;
      d.latencySumMs += t1 - f.receivedMs; d.latencyMaxMs = Math.max(d.latencyMaxMs, t1 - f.receivedMs);
    }
  }

  function drawChart() {
    const c = chart.getContext("2d");
    const w = chart.width, h = chart.height;
    c.clearRect(0, 0, w, h);
    const pts = state.solveTimes;
    c.font = "10px monospace";
    if (!pts.length || pts.every((p) => p.solve_ms === null)) {
      c.fillStyle = "#9aa8b5";
      c.fillText("solve time: none in this source", 6, h / 2);
      return;
    }
    const budget = Math.max(...pts.map((p) => p.budget_ms || 0));
    const top = Math.max(budget * 1.2, ...pts.map((p) => p.solve_ms || 0), 1);
    const y = (ms) => h - 12 - ((h - 20) * ms) / top;
    if (budget > 0) {
      c.strokeStyle = "#a12020"; c.setLineDash([4, 3]);
      c.beginPath(); c.moveTo(0, y(budget)); c.lineTo(w, y(budget)); c.stroke(); c.setLineDash([]);
      c.fillStyle = "#ff8080"; c.fillText(`budget ${budget.toFixed(0)} ms`, w - 110, y(budget) - 2);
    }
    c.strokeStyle = "#5ec8ff";
    c.beginPath();
    pts.forEach((p, i) => { const x = (w * i) / (CHART_UPDATES - 1); i ? c.lineTo(x, y(p.solve_ms || 0)) : c.moveTo(x, y(p.solve_ms || 0)); });
    c.stroke();
    c.fillStyle = "#9aa8b5";
    c.fillText(`solve ms, last ${pts.length} updates (max ${top.toFixed(0)})`, 4, h - 2);
  }

  // ---- panels -------------------------------------------------------------------------
  function text(id, t) { document.getElementById(id).textContent = t; }

  function showStatus(s) {
    text("st-update", s.update);
    text("st-solve", s.solve_ms === null ? "not recorded (playback)" :
         `${s.solve_ms.toFixed(1)} / ${s.budget_ms > 0 ? s.budget_ms.toFixed(0) + " ms" : "no budget"}`);
    text("st-deadlines", s.deadlines_met === null ? "–" : `${s.deadlines_met} of ${s.updates_seen}`);
    text("st-fallbacks", s.fallbacks);
    text("st-infeasible", s.infeasible);
    const rej = Object.entries(s.rejected || {});
    text("st-rejected", rej.length ? rej.map(([k, v]) => `${k} ${v}`).join(", ") : "0");
    text("st-aircraft", s.aircraft);
    text("st-conflicts", state.frame ? state.frame.conflicts.length : s.predicted_conflicts);
    text("st-backend", s.backend || "–");
  }

  function showSelected() {
    const box = document.getElementById("selected");
    const a = state.frame && state.frame.aircraft.find((x) => x.id === state.selected);
    if (!a) { box.textContent = state.selected ? `${state.selected}: not in the picture now` : "click an aircraft"; return; }
    const rows = [];
    rows.push(`<div><b>${esc(a.callsign)}</b> ${esc(a.type)} ${esc(a.role)}: ${altitudeText(a.alt_ft)}, ` +
              `${a.gs_kt} kt GS, heading ${a.hdg_deg}°, ${a.vs_fpm} fpm</div>`);
    const flags = flagList(a);
    if (flags.length) rows.push(`<div class="flags">${esc(flags.join(" "))}</div>`);
    if (!a.advice) {
      rows.push(`<div class="warn">no advisory${state.scene && state.scene.source === "playback" ?
                 " (a finished run keeps none: the dashed line is its state flown straight on)" : ""}</div>`);
    } else {
      const v = a.advice;
      rows.push(`<div>advised: heading ${v.hdg_deg}°, ${altitudeText(v.alt_ft)}, ${v.speed_kt} kt, ${v.vs_fpm} fpm ` +
                `(${esc(v.plan_source)}, ${v.iterations} iterations, model ${esc(v.performance_type)})</div>`);
      // Plan times from the picture's (a replay's clock is UTC seconds since 1970).
      rows.push("<table><tr><th>+s</th><th>alt ft</th><th>kt</th><th>hdg</th><th>thr</th><th>bank</th><th>climb</th></tr>" +
        v.plan.map((p) => `<tr><td>${(p.t_s - state.frame.time_s).toFixed(0)}</td><td>${p.alt_ft}</td><td>${p.tas_kt}</td><td>${p.hdg_deg}</td>` +
          `<td>${throttleText(p)}</td><td>${p.bank_deg}</td><td>${p.climb_deg}</td></tr>`).join("") + "</table>");
      rows.push("<div>costs: " + Object.entries(v.costs).filter(([, c]) => c !== 0)
        .map(([k, c]) => `${esc(k)} ${Number(c).toPrecision(3)}`).join(", ") + "</div>");
    }
    box.innerHTML = rows.join("");
  }

  function esc(s) { return String(s).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`); }

  function serviceGone() {
    if (!state.scene || state.scene.source !== "live") return false;
    const intervalMs = (1000 * state.scene.interval_s) / state.scene.rate;
    return performance.now() - state.lastStatusWallMs > GONE_AFTER_INTERVALS * intervalMs;
  }

  function showServiceBadge() {
    const el = document.getElementById("service");
    if (state.ended) { el.textContent = "playback finished"; el.className = "badge info"; return; }
    if (!state.lastStatusWallMs) { el.textContent = "no status yet"; el.className = "badge"; return; }
    if (serviceGone()) {
      const s = ((performance.now() - state.lastStatusWallMs) / 1000).toFixed(0);
      el.textContent = `SERVICE GONE: no status for ${s} s`; el.className = "badge bad";
    } else {
      el.textContent = state.scene.source === "live" ? "service alive" : "playback"; el.className = "badge ok";
    }
  }

  // ---- data ---------------------------------------------------------------------------
  function onScene(s) {
    const first = !state.scene;
    state.scene = s;
    text("title", s.title);
    if (first) fitView();
    state.dirty = true;
  }

  // `backlog`: a frame from before this page connected, sent at once to fill the trails;
  // only the others count as updates to draw (framesReceived / framesDrawn).
  function onFrame(f, backlog) {
    if (!backlog) state.framesReceived += 1;
    state.frameSeq = (state.frameSeq || 0) + 1;
    f.seq = state.frameSeq;
    f.backlog = !!backlog;
    f.receivedMs = performance.now();
    const present = new Set();
    for (const a of f.aircraft) {
      present.add(a.id);
      const t = state.trails.get(a.id) || [];
      const last = t[t.length - 1];
      if (!last || last[0] !== a.x_m || last[1] !== a.y_m) t.push([a.x_m, a.y_m]);
      while (t.length > TRAIL_POINTS) t.shift();
      state.trails.set(a.id, t);
    }
    for (const id of [...state.trails.keys()]) if (!present.has(id)) state.trails.delete(id);  // vanished
    state.frame = f;
    if (f.status) {
      const now = performance.now();
      state.lastStatusWallMs = now;
      state.solveTimes.push({ update: f.status.update, solve_ms: f.status.solve_ms, budget_ms: f.status.budget_ms });
      while (state.solveTimes.length > CHART_UPDATES) state.solveTimes.shift();
      showStatus(f.status);
    }
    state.ended = false;
    showSelected();
    state.dirty = true;
  }

  function connect() {
    const es = new EventSource("/events");
    const badge = document.getElementById("connection");
    es.onopen = () => { state.connected = true; badge.textContent = "connected"; badge.className = "badge ok"; };
    es.onerror = () => {  // EventSource reconnects by itself; say so meanwhile
      state.connected = false; badge.textContent = "display server unreachable: retrying"; badge.className = "badge bad";
    };
    es.addEventListener("scene", (e) => onScene(JSON.parse(e.data)));
    es.addEventListener("frame", (e) => onFrame(JSON.parse(e.data), false));
    es.addEventListener("backlog", (e) => onFrame(JSON.parse(e.data), true));
    es.addEventListener("end", () => { state.ended = true; state.dirty = true; });
  }

  // ---- interaction --------------------------------------------------------------------
  let drag = null;
  plan.addEventListener("mousedown", (e) => { drag = { x: e.offsetX, y: e.offsetY, moved: false }; });
  window.addEventListener("mouseup", (e) => {
    if (drag && !drag.moved && e.target === plan) select(e.offsetX, e.offsetY);
    drag = null;
  });
  plan.addEventListener("mousemove", (e) => {
    if (!drag) return;
    const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 2) drag.moved = true;
    state.view.cx -= dx * state.view.mPerPx;
    state.view.cy += dy * state.view.mPerPx;
    drag.x = e.offsetX; drag.y = e.offsetY;
    state.dirty = true;
  });
  plan.addEventListener("wheel", (e) => { e.preventDefault(); zoom(e.deltaY > 0 ? 1.2 : 1 / 1.2, e.offsetX, e.offsetY); },
                        { passive: false });
  document.getElementById("zoom-in").onclick = () => zoom(1 / 1.5, plan.clientWidth / 2, plan.clientHeight / 2);
  document.getElementById("zoom-out").onclick = () => zoom(1.5, plan.clientWidth / 2, plan.clientHeight / 2);
  document.getElementById("zoom-fit").onclick = fitView;

  function select(px, py) {
    let best = null, bestD = 15;  // px
    for (const a of (state.frame ? state.frame.aircraft : [])) {
      const [x, y] = toPx(a.x_m, a.y_m);
      const d = Math.hypot(x - px, y - py);
      if (d < bestD) { best = a.id; bestD = d; }
    }
    state.selected = best;
    showSelected();
    state.dirty = true;
  }

  function loop() {
    if (state.dirty) { state.dirty = false; draw(); }
    showServiceBadge();
    requestAnimationFrame(loop);
  }

  // ---- what tests (and curious people) can ask the page --------------------------------
  window.tmaDisplay = {
    aircraftCount: () => (state.frame ? state.frame.aircraft.length : 0),
    lastUpdate: () => (state.frame && state.frame.status ? state.frame.status.update : state.frame ? state.frame.update : null),
    conflictLines: () => (state.frame ? state.frame.conflicts.map((c) => [c.a, c.b]) : []),
    serviceGone,
    framesReceived: () => state.framesReceived,
    framesDrawn: () => state.framesDrawn,
    conflictsDrawn: () => state.conflictsDrawn.slice(),
    drawStats: () => ({ ...state.drawStats }),
    // One consistent look at what is drawn now (the next frame may come between two calls).
    snapshot: () => ({
      update: window.tmaDisplay.lastUpdate(),
      aircraft: state.frame ? state.frame.aircraft.map((a) => a.id) : [],
      conflicts: window.tmaDisplay.conflictLines(),
      timeS: state.frame ? state.frame.time_s : null,
      statusAircraft: state.frame && state.frame.status ? state.frame.status.aircraft : null,
      hasStatus: !!(state.frame && state.frame.status),
      advised: state.frame ? state.frame.aircraft.filter((a) => a.advice).length : 0,
      // Each aircraft's data block, the lines as drawn (id -> [text, ...]).
      blocks: Object.fromEntries(state.frame ? state.frame.aircraft.map((a) => [a.id, dataBlock(a)]) : []),
      // The service's update of each advised aircraft's advisory (id -> update).
      adviceUpdates: Object.fromEntries(state.frame ? state.frame.aircraft.filter((a) => a.advice)
        .map((a) => [a.id, a.advice.update]) : []),
      statusUpdateText: document.getElementById("st-update").textContent,
      serviceGone: serviceGone(),
      framesReceived: state.framesReceived,
      framesDrawn: state.framesDrawn,
    }),
    select: (id) => { state.selected = id; showSelected(); state.dirty = true; },
    selectedText: () => document.getElementById("selected").textContent,
  };

  window.addEventListener("resize", resize);
  resize();
  fitView();
  connect();
  requestAnimationFrame(loop);
})();
