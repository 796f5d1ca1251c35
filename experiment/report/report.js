// The report page: a run chooser, the thesis's Figures 5-10 for the chosen
// run (drawn by uPlot, bundled into the page), and a top-down replay.
// Everything it shows is in the page's JSON (#data); it needs no server.
"use strict";

const errors = [];
window.addEventListener("error", (e) => errors.push(String(e.message || e)));

const DATA = JSON.parse(document.getElementById("data").textContent);
const PALETTE = ["#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7",
                 "#9c755f", "#bab0ac", "#1f77b4", "#aec7e8"];
const TOPOLOGY_FILL = {"open": "#ffffff", "corridor": "#eef3fb", "nearing-intersection": "#fdf2e3",
                       "on-intersection": "#fbe3e3"};

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "style") e.style.cssText = v; else if (k.startsWith("on")) e.addEventListener(k.slice(2), v); else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function savePng(canvas, name) {
  const a = el("a", {href: canvas.toDataURL("image/png"), download: name});
  document.body.append(a);
  a.click();
  a.remove();
}

// The norm decisions as coloured bands behind a plot: one band per stretch
// of cycles with the same applied operator (none: no band); stretches that
// ended in an impasse (tie, conflict, constraint failure, no change) are
// hatched in grey and named at the top, whatever the policy then applied.
const IMPASSE = new Set(["tie", "conflict", "constraint-failure", "none"]);
function impasseName(run, i) {
  const name = run.outcomes ? run.outcomes[run.oc[i]] : "";
  return IMPASSE.has(name) ? name : "";
}
function bandsPlugin(run) {
  return {
    hooks: {
      drawClear: [(u) => {
        const ctx = u.ctx, t = run.t, op = run.op, top = u.bbox.top, h = u.bbox.height;
        ctx.save();
        ctx.globalAlpha = 0.18;
        let start = 0;
        for (let i = 1; i <= t.length; i++) {
          if (i < t.length && op[i] === op[start]) continue;
          if (op[start] >= 0) {
            const x0 = u.valToPos(t[start], "x", true), x1 = u.valToPos(t[i - 1], "x", true);
            ctx.fillStyle = PALETTE[op[start] % PALETTE.length];
            ctx.fillRect(x0, top, Math.max(1, x1 - x0), h);
          }
          start = i;
        }
        ctx.restore();
        if (!run.oc) return;
        ctx.save();
        ctx.strokeStyle = "rgba(80,80,80,0.45)";
        ctx.fillStyle = "#444";
        ctx.font = `${Math.round(10 * devicePixelRatio)}px sans-serif`;
        start = 0;
        for (let i = 1; i <= t.length; i++) {
          if (i < t.length && impasseName(run, i) === impasseName(run, start)) continue;
          const kind = impasseName(run, start);
          if (kind) {
            const x0 = u.valToPos(t[start], "x", true), x1 = Math.max(x0 + 1, u.valToPos(t[i - 1], "x", true));
            ctx.beginPath();
            for (let x = x0 - h; x < x1; x += 8 * devicePixelRatio) {
              ctx.moveTo(Math.max(x, x0), top + Math.max(0, x0 - x));
              ctx.lineTo(Math.min(x + h, x1), top + Math.min(h, x1 - x));
            }
            ctx.stroke();
            if (x1 - x0 > 30 * devicePixelRatio) ctx.fillText(kind, x0 + 2, top + 11 * devicePixelRatio);
          }
          start = i;
        }
        ctx.restore();
      }],
    },
  };
}

function speedPlot(run, width, target) {
  const opts = {
    title: "Speed, speed limit and distance to the person (bands: the norms' decisions; hatched: impasses)",
    width, height: 300,
    plugins: [bandsPlugin(run)],
    scales: {x: {time: false}, v: {range: [0, 1.2]}, d: {}},
    series: [
      {label: "t (s)"},
      {label: "speed (m/s)", scale: "v", stroke: "#1f4e99", width: 1.5},
      {label: "speed limit (m/s)", scale: "v", stroke: "#d62728", width: 1, dash: [6, 3]},
      {label: "admissible (m/s)", scale: "v", stroke: "#ff9896", width: 1},
      {label: "norm's speed (m/s)", scale: "v", stroke: "#2ca02c", width: 1, dash: [2, 2]},
      {label: "distance (m)", scale: "d", stroke: "#7f7f7f", width: 1.5},
    ],
    axes: [{label: "time (s)"}, {scale: "v", label: "m/s"}, {scale: "d", side: 1, label: "distance (m)", grid: {show: false}}],
  };
  return new uPlot(opts, [run.t, run.v, run.limit, run.admissible, run.norm, run.dist], target);
}

function accelPlot(run, width, target) {
  const opts = {
    title: "Acceleration and jerk",
    width, height: 260,
    plugins: [bandsPlugin(run)],
    scales: {x: {time: false}, a: {}, j: {}},
    series: [
      {label: "t (s)"},
      {label: "acceleration (m/s²)", scale: "a", stroke: "#9467bd", width: 1},
      {label: "jerk (m/s³)", scale: "j", stroke: "#8c564b", width: 1},
    ],
    axes: [{label: "time (s)"}, {scale: "a", label: "m/s²"}, {scale: "j", side: 1, label: "m/s³", grid: {show: false}}],
  };
  return new uPlot(opts, [run.t, run.acc, run.jerk], target);
}

// The index of the last sample at or before time t.
function sampleAt(run, t) {
  let lo = 0, hi = run.t.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (run.t[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

function replay(run, world, width, target) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < world.walls.length; i += 4) {
    x0 = Math.min(x0, world.walls[i], world.walls[i + 2]); x1 = Math.max(x1, world.walls[i], world.walls[i + 2]);
    y0 = Math.min(y0, world.walls[i + 1], world.walls[i + 3]); y1 = Math.max(y1, world.walls[i + 1], world.walls[i + 3]);
  }
  for (let i = 0; i < run.x.length; i++) {
    x0 = Math.min(x0, run.x[i]); x1 = Math.max(x1, run.x[i]); y0 = Math.min(y0, run.y[i]); y1 = Math.max(y1, run.y[i]);
  }
  const pad = 1, scale = (width - 20) / (x1 - x0 + 2 * pad);
  const canvas = el("canvas", {width: String(width), height: String(Math.ceil((y1 - y0 + 2 * pad) * scale) + 20)});
  const ctx = canvas.getContext("2d");
  const px = (x) => 10 + (x - x0 + pad) * scale, py = (y) => canvas.height - 10 - (y - y0 + pad) * scale;
  const slider = el("input", {type: "range", min: "0", max: String(Math.max(0, run.snaps.length - 1)), value: "0"});
  const label = el("span", {});
  const state = {robot: [0, 0], frame: 0};
  function draw(k) {
    const snap = run.snaps[k];
    if (!snap) return;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    for (const r of world.regions) {
      ctx.beginPath();
      for (let i = 0; i < r.polygon.length; i += 2) (i ? ctx.lineTo : ctx.moveTo).call(ctx, px(r.polygon[i]), py(r.polygon[i + 1]));
      ctx.closePath();
      ctx.fillStyle = TOPOLOGY_FILL[r.topology] || "#f4f4f4";
      ctx.fill();
    }
    ctx.strokeStyle = "#333"; ctx.lineWidth = 2;
    for (let i = 0; i < world.walls.length; i += 4) {
      ctx.beginPath(); ctx.moveTo(px(world.walls[i]), py(world.walls[i + 1]));
      ctx.lineTo(px(world.walls[i + 2]), py(world.walls[i + 3])); ctx.stroke();
    }
    if (snap.path.length >= 4) {
      ctx.strokeStyle = "#2ca02c"; ctx.lineWidth = 1.5; ctx.setLineDash([5, 4]); ctx.beginPath();
      for (let i = 0; i < snap.path.length; i += 2) (i ? ctx.lineTo : ctx.moveTo).call(ctx, px(snap.path[i]), py(snap.path[i + 1]));
      ctx.stroke(); ctx.setLineDash([]);
    }
    for (let i = 0; i < snap.p.length; i += 2) {
      const followed = i / 2 === run.followed;
      ctx.beginPath(); ctx.arc(px(snap.p[i]), py(snap.p[i + 1]), Math.max(2, 0.25 * scale), 0, 2 * Math.PI);
      ctx.fillStyle = followed ? "#f28e2b" : "#999"; ctx.fill();
    }
    const s = sampleAt(run, snap.t), rx = px(run.x[s]), ry = py(run.y[s]);
    ctx.beginPath(); ctx.arc(rx, ry, Math.max(3, 0.3 * scale), 0, 2 * Math.PI);
    ctx.fillStyle = "#1f4e99"; ctx.fill();
    ctx.beginPath(); ctx.moveTo(rx, ry);
    ctx.lineTo(rx + Math.cos(run.h[s]) * 0.6 * scale, ry - Math.sin(run.h[s]) * 0.6 * scale);
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 2; ctx.stroke();
    ctx.strokeStyle = "#d62728"; ctx.lineWidth = 2;
    const gx = px(run.gx[s]), gy = py(run.gy[s]);
    ctx.beginPath(); ctx.moveTo(gx - 4, gy - 4); ctx.lineTo(gx + 4, gy + 4); ctx.moveTo(gx - 4, gy + 4); ctx.lineTo(gx + 4, gy - 4); ctx.stroke();
    const op = run.op[s] >= 0 ? run.operators[run.op[s]] : "(no operator)";
    label.textContent = `t = ${snap.t.toFixed(1)} s   speed ${run.v[s].toFixed(2)} m/s   limit ${run.limit[s].toFixed(2)} m/s   ${op}`;
    state.robot = [rx, ry];
    state.frame = k;
  }
  let timer = null;
  const play = el("button", {onclick: () => {
    if (timer) { clearInterval(timer); timer = null; play.textContent = "play"; return; }
    play.textContent = "pause";
    timer = setInterval(() => {
      const k = (Number(slider.value) + 1) % run.snaps.length;
      slider.value = String(k);
      draw(k);
    }, 62);  // snapshots are 0.25 s apart: four times real time
  }}, "play");
  slider.addEventListener("input", () => draw(Number(slider.value)));
  const save = el("button", {onclick: () => savePng(canvas, `${run.scenario}-${run.system}-${run.seed}-replay.png`)}, "save PNG");
  target.append(el("div", {class: "replay"}, el("div", {class: "bar"}, play, slider, save), label, canvas,
                   el("div", {class: "legend-ops"}, el("span", {}, "grey: people; orange: the followed person; blue: the robot; red ×: its waypoint; green: the plan"))));
  draw(0);
  return {canvas, slider, state, draw};
}

function showRun(index, host) {
  host.innerHTML = "";
  const run = DATA.runs[index], world = DATA.scenarios[run.scenario];
  const width = Math.min(1300, Math.max(600, document.body.clientWidth - 40));
  const m = run.metrics;
  host.append(el("p", {class: "metrics"},
    `distance ${m.distance.toFixed(2)} m · duration ${m.duration.toFixed(1)} s · violation ${m.violation.toFixed(3)} m/s ` +
    `(${m.violation_share.toFixed(1)} % of the time the norm applies) · acceleration energy ${m.accel_energy.toFixed(3)} (m/s²)² s · ` +
    `jerk energy ${m.jerk_energy.toFixed(2)} (m/s³)² s · ${m.switches.toFixed(1)} limit switches/min · ${run.settled ? "settled" : "did not settle"}`));
  const legend = el("div", {class: "legend-ops"});
  run.operators.forEach((name, i) => legend.append(el("span", {}, el("i", {style: `background:${PALETTE[i % PALETTE.length]};opacity:.5`}), name)));
  host.append(legend);
  const p1 = el("div", {}), p2 = el("div", {}), rp = el("div", {});
  host.append(p1, p2, el("h3", {}, "Replay"), rp);
  const plots = [speedPlot(run, width, p1), accelPlot(run, width, p2)];
  const names = ["speed", "acceleration"];
  plots.forEach((u, i) => (i ? p2 : p1).append(el("button", {onclick: () => savePng(u.ctx.canvas, `${run.scenario}-${run.system}-${run.seed}-${names[i]}.png`)}, "save PNG")));
  return {plots, replay: replay(run, world, width, rp)};
}

function inked(canvas) {  // how many pixels have been drawn on
  const d = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
  let n = 0;
  for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
  return n;
}

function main() {
  const host = document.getElementById("runs");
  const select = el("select", {});
  DATA.runs.forEach((r, i) => select.append(el("option", {value: String(i)}, `${r.scenario} · ${r.system} · seed ${r.seed}`)));
  const view = el("div", {});
  host.append(el("div", {class: "run-controls"}, el("label", {}, "run ", select)), view);
  let shown = DATA.runs.length ? showRun(0, view) : null;
  select.addEventListener("change", () => { shown = showRun(Number(select.value), view); });
  // uPlot draws on a later tick: look once it has.
  if (location.hash === "#selftest") setTimeout(() => selftest(shown), 300);
}

// For the headless-browser test: the plots and the replay have drawn
// something, the slider moves the robot, and no script error happened.
function selftest(shown) {
  const out = [];
  if (!shown) out.push("no run");
  else {
    shown.plots.forEach((u, i) => { const n = inked(u.ctx.canvas); if (n < 500) out.push(`plot ${i} has only ${n} drawn pixels`); });
    const n = inked(shown.replay.canvas);
    if (n < 500) out.push(`the replay has only ${n} drawn pixels`);
    const r = shown.replay;
    r.slider.value = "0"; r.slider.dispatchEvent(new Event("input"));
    const before = r.state.robot.slice();
    r.slider.value = String(Math.floor(Number(r.slider.max) / 2)); r.slider.dispatchEvent(new Event("input"));
    const after = r.state.robot;
    if (Math.hypot(after[0] - before[0], after[1] - before[1]) < 2) out.push("the slider did not move the robot");
  }
  out.push(...errors.map((e) => "script error: " + e));
  const text = out.length ? "SELFTEST FAIL: " + out.join("; ") : `SELFTEST PASS (${DATA.runs.length} runs)`;
  document.getElementById("selftest").textContent = text;
  document.title = text;
}

try { main(); } catch (e) { errors.push(String(e && e.stack || e)); document.getElementById("selftest").textContent = "SELFTEST FAIL: " + errors.join("; "); }
