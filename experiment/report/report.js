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
// "tie { follow arrived }": the impasse's kind and the operators in it.
function impasseLabel(run, i) {
  const kind = impasseName(run, i);
  if (!kind) return "";
  const mask = run.inv ? run.inv[i] : 0, ops = [];
  for (let k = 0; k < run.operators.length && k < 53; k++)
    if (Math.floor(mask / 2 ** k) % 2 === 1) ops.push(run.operators[k]);
  return ops.length ? `${kind} { ${ops.join(" ")} }` : kind;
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
          if (i < t.length && impasseLabel(run, i) === impasseLabel(run, start)) continue;
          const kind = impasseLabel(run, start);
          if (kind) {
            const x0 = u.valToPos(t[start], "x", true), x1 = Math.max(x0 + 1, u.valToPos(t[i - 1], "x", true));
            ctx.beginPath();
            for (let x = x0 - h; x < x1; x += 8 * devicePixelRatio) {
              ctx.moveTo(Math.max(x, x0), top + Math.max(0, x0 - x));
              ctx.lineTo(Math.min(x + h, x1), top + Math.min(h, x1 - x));
            }
            ctx.stroke();
            const w = ctx.measureText(kind).width;
            if (x1 - x0 > w + 4) ctx.fillText(kind, x0 + 2, top + 11 * devicePixelRatio);
            else if (x1 - x0 > 30 * devicePixelRatio) ctx.fillText(impasseName(run, start), x0 + 2, top + 11 * devicePixelRatio);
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
    scales: {x: {time: false}, v: {range: (u, lo, hi) => [Math.min(0, lo), Math.max(1.2, hi)]}, d: {}},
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
    title: "Acceleration",
    width, height: 220,
    plugins: [bandsPlugin(run)],
    scales: {x: {time: false}, a: {}},
    series: [{label: "t (s)"}, {label: "acceleration (m/s²)", scale: "a", stroke: "#9467bd", width: 1}],
    axes: [{label: "time (s)"}, {scale: "a", label: "m/s²"}],
  };
  return new uPlot(opts, [run.t, run.acc], target);
}

// The jerk's root mean square over the 0.5 s before each sample: the
// cycle-to-cycle jerk alternates in sign, and its RMS is what reads.
function rmsOver(t, x, window) {
  const out = new Array(x.length).fill(0);
  let lo = 0, sum = 0;
  for (let i = 0; i < x.length; i++) {
    sum += x[i] * x[i];
    while (t[i] - t[lo] > window) { sum -= x[lo] * x[lo]; lo++; }
    out[i] = Math.sqrt(Math.max(0, sum) / (i - lo + 1));
  }
  return out;
}

function jerkPlot(run, width, target) {
  const opts = {
    title: "Jerk: RMS over 0.5 s",
    width, height: 200,
    plugins: [bandsPlugin(run)],
    scales: {x: {time: false}, j: {range: (u, lo, hi) => [0, Math.max(1, hi)]}},
    series: [{label: "t (s)"}, {label: "jerk, RMS over 0.5 s (m/s³)", scale: "j", stroke: "#8c564b", width: 1.5}],
    axes: [{label: "time (s)"}, {scale: "j", label: "m/s³"}],
  };
  return new uPlot(opts, [run.t, rmsOver(run.t, run.jerk, 0.5)], target);
}

// The extent of the walls and of the given paths ([x0, y0, x1, y1, ...] lists).
function extent(world, paths) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < world.walls.length; i += 4) {
    x0 = Math.min(x0, world.walls[i], world.walls[i + 2]); x1 = Math.max(x1, world.walls[i], world.walls[i + 2]);
    y0 = Math.min(y0, world.walls[i + 1], world.walls[i + 3]); y1 = Math.max(y1, world.walls[i + 1], world.walls[i + 3]);
  }
  for (const [xs, ys] of paths)
    for (let i = 0; i < xs.length; i++) {
      x0 = Math.min(x0, xs[i]); x1 = Math.max(x1, xs[i]); y0 = Math.min(y0, ys[i]); y1 = Math.max(y1, ys[i]);
    }
  return {x0, y0, x1, y1};
}

// A top-down canvas over an extent: metres to pixels, the walls, a 1 m bar.
function mapCanvas(world, box, width) {
  const pad = 1, scale = (width - 20) / (box.x1 - box.x0 + 2 * pad);
  const canvas = el("canvas", {width: String(width), height: String(Math.ceil((box.y1 - box.y0 + 2 * pad) * scale) + 20)});
  const ctx = canvas.getContext("2d");
  const px = (x) => 10 + (x - box.x0 + pad) * scale, py = (y) => canvas.height - 10 - (y - box.y0 + pad) * scale;
  const ground = () => {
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
  };
  const scaleBar = () => {  // 1 m, bottom left
    const x = 14, y = canvas.height - 14;
    ctx.strokeStyle = "#000"; ctx.lineWidth = 3;
    ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + scale, y); ctx.stroke();
    ctx.fillStyle = "#000"; ctx.font = "11px sans-serif"; ctx.fillText("1 m", x + scale + 4, y + 4);
    return true;
  };
  const line = (xs, ys, from, to, color, w) => {
    if (to - from < 2) return;
    ctx.strokeStyle = color; ctx.lineWidth = w; ctx.beginPath();
    for (let i = from; i < to; i++) (i > from ? ctx.lineTo : ctx.moveTo).call(ctx, px(xs[i]), py(ys[i]));
    ctx.stroke();
  };
  return {canvas, ctx, px, py, scale, ground, scaleBar, line};
}

// Everyone's path over the run (the thesis's trajectory figures): the
// crowd's from the replay's snapshots, grey; the person's, orange; the
// robot's, blue.
function tracks(run) {
  const n = run.snaps.length ? run.snaps[0].p.length / 2 : 0, out = [];
  for (let k = 0; k < n; k++) {
    const xs = [], ys = [];
    for (const sn of run.snaps) { xs.push(sn.p[2 * k]); ys.push(sn.p[2 * k + 1]); }
    out.push([xs, ys]);
  }
  return out;
}

function xyPlot(run, world, width, target) {
  const people = tracks(run);
  const m = mapCanvas(world, extent(world, [[run.x, run.y], ...people]), width);
  m.ground();
  people.forEach(([xs, ys], k) => { if (k !== run.followed) m.line(xs, ys, 0, xs.length, "rgba(120,120,120,0.45)", 1); });
  if (people[run.followed]) m.line(people[run.followed][0], people[run.followed][1], 0, people[run.followed][0].length, "#f28e2b", 2.5);
  m.line(run.x, run.y, 0, run.x.length, "#1f4e99", 2.5);
  const bar = m.scaleBar();
  target.append(el("h3", {}, "Paths: the robot (blue), the followed person (orange), the crowd (grey)"), m.canvas);
  return {canvas: m.canvas, bar};
}

// The systems of one scenario and seed together (the thesis's Figures
// 5-10 compare the systems): their speeds over time and their paths.
function overlay(run, width, target) {
  const same = DATA.runs.filter((r) => r.scenario === run.scenario && r.seed === run.seed);
  const world = DATA.scenarios[run.scenario];
  const series = [{label: "t (s)"}], tables = [];
  same.forEach((r, i) => {
    series.push({label: `${r.system} (m/s)`, stroke: PALETTE[i % PALETTE.length], width: r === run ? 2 : 1.2});
    tables.push([r.t, r.v]);
  });
  const data = uPlot.join(tables);
  const plot = new uPlot({title: `Speed of every system, ${run.scenario}, seed ${run.seed}`, width, height: 240,
                          scales: {x: {time: false}, y: {range: (u, lo, hi) => [Math.min(0, lo), Math.max(1.2, hi)]}},
                          series, axes: [{label: "time (s)"}, {label: "m/s"}]}, data, target);
  const m = mapCanvas(world, extent(world, same.map((r) => [r.x, r.y])), width);
  m.ground();
  same.forEach((r, i) => m.line(r.x, r.y, 0, r.x.length, PALETTE[i % PALETTE.length], r === run ? 2.5 : 1.5));
  m.scaleBar();
  const legend = el("div", {class: "legend-ops"});
  same.forEach((r, i) => legend.append(el("span", {}, el("i", {style: `background:${PALETTE[i % PALETTE.length]}`}), r.system)));
  target.append(legend, m.canvas);
  return {plot, canvas: m.canvas, systems: same.length};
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
  const m = mapCanvas(world, extent(world, [[run.x, run.y]]), width);
  const {canvas, ctx, px, py, scale} = m;
  const slider = el("input", {type: "range", min: "0", max: String(Math.max(0, run.snaps.length - 1)), value: "0"});
  const label = el("span", {});
  const state = {robot: [0, 0], frame: 0, trail: 0, bar: false};
  function draw(k) {
    const snap = run.snaps[k];
    if (!snap) return;
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    m.ground();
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
    // the robot's trail: where it was over the last 10 s
    const from = sampleAt(run, snap.t - 10);
    m.line(run.x, run.y, from, s + 1, "rgba(31,78,153,0.45)", 2);
    state.trail = s + 1 - from;
    state.bar = m.scaleBar();
    ctx.beginPath(); ctx.arc(rx, ry, Math.max(3, 0.3 * scale), 0, 2 * Math.PI);
    ctx.fillStyle = "#1f4e99"; ctx.fill();
    ctx.beginPath(); ctx.moveTo(rx, ry);
    ctx.lineTo(rx + Math.cos(run.h[s]) * 0.6 * scale, ry - Math.sin(run.h[s]) * 0.6 * scale);
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 2; ctx.stroke();
    ctx.strokeStyle = "#d62728"; ctx.lineWidth = 2;
    const gx = px(run.gx[s]), gy = py(run.gy[s]);
    ctx.beginPath(); ctx.moveTo(gx - 4, gy - 4); ctx.lineTo(gx + 4, gy + 4); ctx.moveTo(gx - 4, gy + 4); ctx.lineTo(gx + 4, gy - 4); ctx.stroke();
    const imp = impasseLabel(run, s);
    const op = (run.op[s] >= 0 ? run.operators[run.op[s]] : "") + (imp ? `${run.op[s] >= 0 ? " after " : ""}impasse ${imp}` : "") ||
               "no operator proposed";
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
                   el("div", {class: "legend-ops"}, el("span", {}, "grey: people; orange: the followed person; blue: the robot and its trail (10 s); red ×: its waypoint; green: the plan"))));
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
  const p1 = el("div", {}), p2 = el("div", {}), p3 = el("div", {}), xy = el("div", {}), ov = el("div", {}), rp = el("div", {});
  host.append(p1, p2, p3, xy, el("h3", {}, "The systems together"), ov, el("h3", {}, "Replay"), rp);
  const plots = [speedPlot(run, width, p1), accelPlot(run, width, p2), jerkPlot(run, width, p3)];
  const names = ["speed", "acceleration", "jerk"];
  plots.forEach((u, i) => [p1, p2, p3][i].append(el("button", {onclick: () => savePng(u.ctx.canvas, `${run.scenario}-${run.system}-${run.seed}-${names[i]}.png`)}, "save PNG")));
  return {plots, xy: xyPlot(run, world, width, xy), overlay: overlay(run, width, ov), replay: replay(run, world, width, rp)};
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
    for (const [name, c] of [["the x-y plot", shown.xy.canvas], ["the overlay's paths", shown.overlay.canvas],
                             ["the overlay's speeds", shown.overlay.plot.ctx.canvas]]) {
      const k = inked(c);
      if (k < 500) out.push(`${name} has only ${k} drawn pixels`);
    }
    if (!shown.xy.bar) out.push("the x-y plot has no scale bar");
    if (shown.overlay.systems < 2) out.push(`the overlay has ${shown.overlay.systems} system(s)`);
    if (shown.plots.length !== 3) out.push("the acceleration and jerk panels are not apart");
    const r = shown.replay;
    r.slider.value = "0"; r.slider.dispatchEvent(new Event("input"));
    const before = r.state.robot.slice();
    r.slider.value = String(Math.floor(Number(r.slider.max) / 2)); r.slider.dispatchEvent(new Event("input"));
    const after = r.state.robot;
    if (Math.hypot(after[0] - before[0], after[1] - before[1]) < 2) out.push("the slider did not move the robot");
    if (r.state.trail < 2) out.push("the replay draws no trail");
    if (!r.state.bar) out.push("the replay has no scale bar");
    const imp = DATA.runs.some((run) => run.oc.some((_, i) => impasseLabel(run, i).includes("{")));
    if (DATA.runs.some((run) => run.oc.some((o) => IMPASSE.has(run.outcomes[o]) && run.outcomes[o] !== "none")) && !imp)
      out.push("an impasse's operators are not named");
  }
  out.push(...errors.map((e) => "script error: " + e));
  const text = out.length ? "SELFTEST FAIL: " + out.join("; ") : `SELFTEST PASS (${DATA.runs.length} runs)`;
  document.getElementById("selftest").textContent = text;
  document.title = text;
}

try { main(); } catch (e) { errors.push(String(e && e.stack || e)); document.getElementById("selftest").textContent = "SELFTEST FAIL: " + errors.join("; "); }
