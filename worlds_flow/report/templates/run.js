/* The run report: draws the map, the stops, the Reasoners, the Judge, the timeline and the usage
   from the JSON that worlds_flow.report.collect wrote into #run-data. No network, no libraries. */
"use strict";
const D = JSON.parse(document.getElementById("run-data").textContent);
const M = D.map;
const REASONER_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf"];
const tooltip = document.getElementById("tooltip");
const detail = document.getElementById("detail");
const mapSvg = document.getElementById("map");
let selectedShape = null;

/* --- ids anywhere in the report open the SWS record ------------------------------------- */
function oidLink(oid) {
  if (!oid) return "–";
  return h("a", {class: "oid", "data-oid": oid, title: (M.records[oid] || {}).label || oid,
    onclick: ev => { ev.preventDefault(); inspect(oid); }}, oid);
}

function kv(obj) {
  const box = h("div", {class: "kv"});
  for (const [k, v] of Object.entries(obj)) {
    if (v === null || v === undefined || (Array.isArray(v) && !v.length) ||
        (typeof v === "object" && !Array.isArray(v) && !Object.keys(v).length)) continue;
    box.appendChild(h("div", {class: "k"}, k));
    box.appendChild(h("div", {}, value(k, v)));
  }
  return box;
}

function value(k, v) {
  if (typeof v === "string" && M.records[v] && k !== "id" && k !== "label") return oidLink(v);
  if (Array.isArray(v)) {
    if (v.every(x => typeof x === "string")) return h("span", {}, v.map((x, i) => [i ? ", " : "", M.records[x] ? oidLink(x) : x]));
    if (v.every(x => typeof x === "number")) return h("span", {class: "mono"}, v.map(x => fmt(x, 2)).join(", "));
    if (k === "neighbours") return table(["id", "what", "m", "bearing"],
      v.map(n => [oidLink(n.id), (n.subtype ? n.cls + " (" + n.subtype + ")" : n.cls) + (n.name ? " “" + n.name + "”" : ""),
        fmt(n.distance_m, 1), n.bearing]), [2]);
    return h("div", {}, v.map(x => typeof x === "object" ? kv(x) : h("div", {}, String(x))));
  }
  if (typeof v === "object") return kv(v);
  if (typeof v === "number") return h("span", {class: "mono"}, fmt(v, Number.isInteger(v) ? undefined : 3));
  return String(v);
}

function inspect(oid) {
  const rec = M.records[oid];
  detail.replaceChildren(h("h3", {}, "Inspect ", h("code", {}, oid)));
  if (!rec) { detail.appendChild(h("p", {class: "hint"}, "no SWS record for this id in the report")); return; }
  detail.appendChild(h("p", {}, rec.label || ""));
  detail.appendChild(kv(rec));
  highlight(oid);
}

function highlight(oid) {
  if (selectedShape) selectedShape.remove();
  selectedShape = null;
  const shape = (M.shapes[oid] || M.runtime.find(r => r.id === oid) || M.footprints.find(f => f.id === oid));
  if (shape && shape.d) selectedShape = svg("path", {d: shape.d, class: "selected-shape"}, layers.top);
}

/* --- hover tooltips ---------------------------------------------------------------------- */
function hoverable(el, text) {
  el.addEventListener("mousemove", ev => {
    tooltip.textContent = typeof text === "function" ? text() : text;
    tooltip.style.display = "block";
    tooltip.style.left = (ev.clientX + 14) + "px";
    tooltip.style.top = (ev.clientY + 10) + "px";
  });
  el.addEventListener("mouseleave", () => { tooltip.style.display = "none"; });
}

function objectLabel(oid) {
  const r = M.records[oid];
  return r ? oid + ": " + r.label : oid;
}

/* --- the map ------------------------------------------------------------------------------ */
const [X0, Y0, X1, Y1] = M.extent;
const home = {x: X0, y: -Y1, w: X1 - X0, h: Y1 - Y0};
let vb = {...home};
function setViewBox() { mapSvg.setAttribute("viewBox", `${vb.x} ${vb.y} ${vb.w} ${vb.h}`); }
setViewBox();
const unit = Math.max(home.w, home.h) / 100;  // marker sizes scale with the map's extent

const layers = {};
const layerNames = [];
function layer(name, label, swatch) {
  const g = svg("g", {id: "layer-" + name}, mapSvg);
  layers[name] = g;
  layerNames.push([name, label, swatch]);
  return g;
}

layer("footprints", "map footprints");
layer("views", "view footprints", "#c0392b");
layer("requests", "requested objects", "#111");
layer("runtime", "runtime nodes", "#ffd54f");
layer("tour", "tour path", "#c0392b");
const reasoners = D.reasoners || [];
reasoners.forEach((r, k) => layer("cand-" + r.reasoner_id,
  r.reasoner_id + " candidates" + (r.retained ? "" : " (not retained)"), REASONER_COLOURS[k % REASONER_COLOURS.length]));
layer("stops", "stops", "#c0392b");
layer("marks", "start / target / truth", "#dc143c");
layers.top = svg("g", {id: "layer-top"}, mapSvg);

function clickable(el, oid) {
  el.setAttribute("data-oid", oid);
  hoverable(el, () => objectLabel(oid));
  el.addEventListener("click", ev => { if (!dragMoved) { ev.stopPropagation(); inspect(oid); } });
}

for (const f of M.footprints) {
  const p = svg("path", {d: f.d, class: "footprint c-" + f.cls}, layers.footprints);
  clickable(p, f.id);
}
for (const r of M.runtime) {
  const p = svg("path", {d: r.d, class: "runtime"}, layers.runtime);
  clickable(p, r.id);
}
/* requested objects: one outline each; its tooltip lists every Reasoner's question about it */
const requested = new Map();
for (const r of reasoners) for (const q of r.requests) {
  if (!requested.has(q.object_id)) requested.set(q.object_id, []);
  requested.get(q.object_id).push(`${q.request_id}: ${q.question}` + (r.retained ? "" : " (not retained: not toured)"));
}
for (const [oid, questions] of requested) {
  const s = M.shapes[oid];
  if (!s || !s.d) continue;
  const p = svg("path", {d: s.d, class: "request", "data-oid": oid}, layers.requests);
  hoverable(p, () => objectLabel(oid) + "\n" + questions.join("\n"));
  p.addEventListener("click", ev => { if (!dragMoved) { ev.stopPropagation(); inspect(oid); } });
}

/* candidates: one marker per (Reasoner, candidate); markers of different Reasoners on the same
   object sit around its centroid so that each stays visible; size falls with the rank */
const nR = Math.max(1, reasoners.length);
reasoners.forEach((r, k) => {
  const colour = REASONER_COLOURS[k % REASONER_COLOURS.length];
  (r.candidates_now || []).forEach(([oid, score], rank) => {
    const c = M.centroids[oid];
    if (!c) return;
    const a = 2 * Math.PI * k / nR;
    const off = nR > 1 ? 1.6 * unit : 0;
    const el = svg("circle", {cx: c[0] + off * Math.cos(a), cy: -(c[1] + off * Math.sin(a)),
      r: Math.max(0.45, 1.25 - 0.15 * rank) * unit, fill: colour, class: "candidate",
      "data-reasoner": r.reasoner_id, "data-rank": rank}, layers["cand-" + r.reasoner_id]);
    el.setAttribute("data-oid", oid);
    hoverable(el, () => `${r.reasoner_id} candidate #${rank + 1} (score ${fmt(score, 3)}): ${objectLabel(oid)}`);
    el.addEventListener("click", ev => { if (!dragMoved) { ev.stopPropagation(); inspect(oid); } });
  });
});

/* the tour: each pass from its start pose through its stops; the view footprint of every stop */
const observedByRef = {};
for (const s of D.stops) observedByRef[s.ref] = s;
let stopNumber = 0;
const markerAt = [];
for (const t of D.tours || []) {
  const pts = [[t.start.x, t.start.y], ...t.stops.map(s => [s.view.x, s.view.y])];
  if (t.stops.length)
    svg("polyline", {points: pts.map(([x, y]) => `${x},${-y}`).join(" "), class: "tour pass-" + t.pass_index}, layers.tour);
  for (const s of t.stops) {
    const v = s.view;
    svg("rect", {x: v.x - v.alt, y: -(v.y + v.alt), width: 2 * v.alt, height: 2 * v.alt, class: "view"}, layers.views);
    const obs = observedByRef[v.view_id];
    const g = svg("g", {class: "stop pass-" + t.pass_index + (obs ? "" : " planned"), "data-stop": stopNumber,
      "data-ref": v.view_id}, layers.stops);
    /* a stop where an earlier one stands (an extension revisiting a view) moves aside, with a
       leader line to its true position */
    let [mx, my] = [v.x, v.y];
    while (markerAt.some(([ax, ay]) => Math.hypot(ax - mx, ay - my) < 4.4 * unit)) mx += 4.6 * unit;
    markerAt.push([mx, my]);
    if (mx !== v.x) svg("line", {x1: v.x, y1: -v.y, x2: mx, y2: -my, class: "leader"}, g);
    svg("circle", {cx: mx, cy: -my, r: 2.2 * unit}, g);
    const tx = svg("text", {x: mx, y: -my, "font-size": 2.4 * unit}, g);
    tx.textContent = String(stopNumber);
    const n = stopNumber;
    hoverable(g, () => `stop ${n} (pass ${t.pass_index}, ${s.origin}) at (${fmt(v.x, 1)}, ${fmt(v.y, 1)}), ` +
      `${fmt(v.alt, 1)} m; ${s.request_ids.length} requests` + (obs ? `; ${obs.detections.length} detections` : "; not flown"));
    g.addEventListener("click", ev => { if (!dragMoved) { ev.stopPropagation(); showStop(v.view_id, n); } });
    stopNumber++;
  }
}

/* start, committed target, true target */
function star(x, y, r) {
  const p = [];
  for (let i = 0; i < 10; i++) {
    const a = Math.PI / 2 + i * Math.PI / 5, rr = i % 2 ? r * 0.45 : r;
    p.push(`${x + rr * Math.cos(a)},${-(y + rr * Math.sin(a))}`);
  }
  return p.join(" ");
}
if (M.start) {
  const s = M.start, r = 2.4 * unit;
  const el = svg("polygon", {id: "start", points: `${s.x},${-s.y - r} ${s.x - r},${-s.y + r} ${s.x + r},${-s.y + r}`}, layers.marks);
  hoverable(el, `start (${fmt(s.x, 1)}, ${fmt(s.y, 1)}), ${fmt(s.z, 0)} m, yaw ${fmt(s.yaw_deg, 0)}°`);
}
if (M.target_xy) {
  const el = svg("polygon", {id: "target", points: star(M.target_xy[0], M.target_xy[1], 3 * unit)}, layers.marks);
  if (M.target_id) clickable(el, M.target_id);
  hoverable(el, () => `committed target ${M.target_id} via ${(D.result || {}).via}: ${objectLabel(M.target_id)}`);
}
if (M.truth_xy) {
  const [x, y] = M.truth_xy, r = 2 * unit;
  const el = svg("path", {id: "truth", d: `M${x - r} ${-y - r} L${x + r} ${-y + r} M${x - r} ${-y + r} L${x + r} ${-y - r}`}, layers.marks);
  hoverable(el, `true target (scoring only) ${M.truth_id || ""} at (${fmt(x, 1)}, ${fmt(y, 1)})`);
}

/* layer switches */
const toolbar = document.getElementById("layers");
for (const [name, label, swatch] of layerNames) {
  const cb = h("input", {type: "checkbox", checked: true, "data-layer": name});
  cb.addEventListener("change", () => { layers[name].style.display = cb.checked ? "" : "none"; });
  toolbar.appendChild(h("label", {}, cb, swatch ? h("span", {class: "swatch", style: "background:" + swatch}) : null, label));
}

/* pan and zoom on the viewBox */
let drag = null, dragMoved = false;
function toMap(ev) {
  const pt = mapSvg.createSVGPoint();
  pt.x = ev.clientX; pt.y = ev.clientY;
  return pt.matrixTransform(mapSvg.getScreenCTM().inverse());
}
function zoom(f, centre) {
  const c = centre || {x: vb.x + vb.w / 2, y: vb.y + vb.h / 2};
  vb = {x: c.x - (c.x - vb.x) * f, y: c.y - (c.y - vb.y) * f, w: vb.w * f, h: vb.h * f};
  setViewBox();
}
mapSvg.addEventListener("wheel", ev => { ev.preventDefault(); zoom(ev.deltaY > 0 ? 1.2 : 1 / 1.2, toMap(ev)); }, {passive: false});
mapSvg.addEventListener("pointerdown", ev => {
  drag = {x: ev.clientX, y: ev.clientY, vb: {...vb}, scale: vb.w / mapSvg.getBoundingClientRect().width};
  dragMoved = false;
});
window.addEventListener("pointermove", ev => {
  if (!drag) return;
  const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
  if (Math.abs(dx) + Math.abs(dy) > 3) { dragMoved = true; mapSvg.classList.add("dragging"); }
  if (dragMoved) { vb.x = drag.vb.x - dx * drag.scale; vb.y = drag.vb.y - dy * drag.scale; setViewBox(); }
});
window.addEventListener("pointerup", () => {
  drag = null; mapSvg.classList.remove("dragging");
  setTimeout(() => { dragMoved = false; }, 0);
});
document.getElementById("zoom-in").addEventListener("click", () => zoom(1 / 1.4));
document.getElementById("zoom-out").addEventListener("click", () => zoom(1.4));
document.getElementById("zoom-reset").addEventListener("click", () => { vb = {...home}; setViewBox(); });

/* --- stops: observation image with the detections' masks, verdicts beside it -------------- */
function observationFigure(s) {
  const wrap = h("div", {class: "obs-wrap"});
  if (!s.image) { wrap.appendChild(h("p", {class: "hint"}, "image not found: " + s.image_path)); return wrap; }
  wrap.appendChild(h("img", {class: "obs", src: s.image, width: s.image_w, height: s.image_h,
    alt: "observation " + s.ref}));
  const o = svg("svg", {viewBox: `0 0 ${s.image_w} ${s.image_h}`, preserveAspectRatio: "none"}, wrap);
  for (const d of s.detections) {
    if (!d.px_path) continue;
    const p = svg("path", {d: d.px_path, class: "det"}, o);
    hoverable(p, `${d.node_id}: ${d.concept} (${d.cls}${d.subtype ? "/" + d.subtype : ""}) score ${fmt(d.score, 2)}`);
    p.addEventListener("click", () => inspect(d.node_id));
    const m = /M([-\d.]+) ([-\d.]+)/.exec(d.px_path);
    if (m) { const t = svg("text", {x: +m[1], y: +m[2] - 4, class: "det-label"}, o); t.textContent = d.node_id; }
  }
  return wrap;
}

function verdictTable(s, compact) {
  if (!s.verdicts.length) return h("p", {class: "hint"}, "no verdicts at this stop");
  if (compact)  /* the side panel: the rationale goes below each row */
    return table(["request", "object", "outcome", "conf.", "source"],
      s.verdicts.map(v => [h("span", {}, v.request_id, h("div", {class: "hint"}, v.rationale || "")),
        oidLink(v.object_id), badge(v.outcome), fmt(v.confidence, 2), v.source]), [3]);
  return table(["request", "object", "outcome", "conf.", "source", "other", "rationale"],
    s.verdicts.map(v => [v.request_id, oidLink(v.object_id), badge(v.outcome), fmt(v.confidence, 2),
      v.source, v.other_object_id ? oidLink(v.other_object_id) : "", v.rationale || ""]), [3]);
}

function detectionTable(s) {
  if (!s.detections.length) return h("p", {class: "hint"}, "no detections" +
    (s.unsupported_concepts.length ? "; concepts the segmenter cannot see: " + s.unsupported_concepts.join(", ") : ""));
  return table(["node", "concept", "class", "score", "attributes"],
    s.detections.map(d => [oidLink(d.node_id), d.concept, d.subtype ? d.cls + "/" + d.subtype : d.cls, fmt(d.score, 2),
      Object.entries(d.attributes).filter(([k]) => k !== "concept_kind").map(([k, v]) => k + "=" + v).join(", ")]), [3]);
}

function stopHeader(s, n) {
  const v = s.view;
  return h("div", {}, h("h3", {}, `Stop ${n} · pass ${s.pass_index} · ${s.ref}`),
    h("p", {class: "hint"}, `view at (${fmt(v.x, 1)}, ${fmt(v.y, 1)}) m, ${fmt(v.alt, 1)} m above ground ` +
      `(footprint ${fmt(2 * v.alt, 0)} m); ${s.source} image, ${fmt(s.gsd_m, 3)} m/px; ` +
      `${s.detections.length} detections, ${s.verdicts.length} verdicts`));
}

function showStop(ref, n) {
  const s = observedByRef[ref];
  document.querySelectorAll(".stop.selected, .stop-card.selected").forEach(e => e.classList.remove("selected"));
  document.querySelectorAll(`.stop[data-ref="${ref}"], .stop-card[data-ref="${ref}"]`).forEach(e => e.classList.add("selected"));
  if (!s) { detail.replaceChildren(h("h3", {}, `Stop ${n}`), h("p", {class: "hint"}, "planned, not flown")); return; }
  detail.replaceChildren(stopHeader(s, n), observationFigure(s), h("h3", {}, "Examiner's verdicts"), verdictTable(s, true),
    h("h3", {}, "Detections"), detectionTable(s));
}

const stopsBox = document.getElementById("stops");
const refNumber = {};
document.querySelectorAll(".stop").forEach(g => { refNumber[g.getAttribute("data-ref")] = +g.getAttribute("data-stop"); });
if (!D.stops.length) stopsBox.appendChild(h("p", {class: "hint"}, "no stop was observed"));
for (const s of D.stops) {
  const n = refNumber[s.ref];
  stopsBox.appendChild(h("div", {class: "stop-card", "data-ref": s.ref},
    h("div", {}, observationFigure(s)),
    h("div", {}, stopHeader(s, n), h("h3", {}, "Examiner's verdicts"), verdictTable(s), h("h3", {}, "Detections"), detectionTable(s))));
}

/* --- header -------------------------------------------------------------------------------- */
const R = D.result || {};
document.getElementById("title").textContent = `Run ${D.run_id} · ${D.mission} on ${D.map_name}`;
document.getElementById("instruction").textContent = "“" + D.instruction + "”";
const chips = document.getElementById("chips");
function chip(text, cls) { chips.appendChild(h("span", {class: "chip " + (cls || "")}, text)); }
chip(R.status ? R.status + (R.target_id ? " " + R.target_id : "") + (R.via ? " via " + R.via : "") : "unfinished (next: " + D.next.join(", ") + ")",
  R.status === "committed" ? "good" : "bad");
const planned = (D.tours || []).reduce((a, t) => a + t.stops.length, 0);
if (R.status) chip(`${R.passes} pass(es), ${R.stops} stops, ${R.requests} requests`);
else chip(`${D.stops.length} of ${planned} planned stops observed; resume: worlds resume ${D.run_id}`);
if (R.scoring) {
  const sc = R.scoring;
  chip(sc.commit_error_m === null || sc.commit_error_m === undefined ? "no commitment to score" :
    `${fmt(sc.commit_error_m, 1)} m from the true target (${sc.commit_success ? "within" : "outside"} 20 m)`,
    sc.commit_success ? "good" : "bad");
}
chip(`wall ${fmt(R.wall_s, 2)} s`);
chip(`retained ${(R.retained || []).join(", ") || "–"}`);
chip(`concepts: ${(D.concepts || []).join(", ") || "–"}`);

/* --- Reasoners ------------------------------------------------------------------------------ */
document.getElementById("reasoners").appendChild(table(
  ["Reasoner", "seed", "valid", "retained", "candidates before flight", "candidates now", "requests", "errors"],
  reasoners.map((r, k) => [
    h("span", {}, h("span", {class: "swatch", style: "background:" + REASONER_COLOURS[k % REASONER_COLOURS.length]}), r.reasoner_id),
    r.seed, r.valid ? "yes" : "no", r.retained ? "yes" : "no",
    h("div", {}, r.candidates_before_flight.map(([o, sc]) => h("div", {}, oidLink(o), " " + fmt(sc, 2)))),
    h("div", {}, r.candidates_now.map(([o, sc]) => h("div", {}, oidLink(o), " " + fmt(sc, 2)))),
    h("div", {}, r.requests.map(q => h("div", {}, h("code", {}, q.request_id), " ", oidLink(q.object_id), " ", q.question,
      q.kind === "geometric" ? " (geometric)" : ""))),
    r.errors.length ? r.errors.join("; ") : ""]), [1]));

/* --- Judge ------------------------------------------------------------------------------------ */
const judge = document.getElementById("judge");
if (!(D.decisions || []).length) judge.appendChild(h("p", {class: "hint"}, "the Judge made no decision (no valid plan, or the run stopped early)"));
else judge.appendChild(table(["pass", "action", "target", "via", "ranking", "extension objects", "rationale"],
  D.decisions.map(d => [d.pass_index, badge(d.action), d.target_id ? oidLink(d.target_id) : "–", d.via,
    h("div", {}, (d.ranking || []).map(c => h("div", {title: c.justification}, oidLink(c.object_id), " " + fmt(c.score, 2)))),
    h("div", {}, (d.extension_object_ids || []).map(o => h("div", {}, oidLink(o)))), d.rationale || ""]), [0]));
const fin = D.finalize || {};
const fallbacks = fin.fallback_chain || [];
judge.appendChild(h("p", {}, h("b", {}, "Finalize: "),
  `${fin.status || R.status || "–"}` + (fin.target_id ? ` ${fin.target_id}` : "") + ` via ${fin.via || R.via || "–"}; ` +
  (fallbacks.length ? "fallback chain: " + fallbacks.map(f => typeof f === "string" ? f : JSON.stringify(f)).join(" → ") : "no fallback needed"),
  R.rationale ? " — " + R.rationale : ""));
const ext = (D.tours || []).filter(t => t.pass_index > 0);
judge.appendChild(h("p", {}, h("b", {}, "Extensions: "), ext.length ? ext.map(t =>
  `pass ${t.pass_index}: ${t.stops.length} stop(s) (${t.solver}, ${fmt(t.length_m, 0)} m)`).join("; ") : "none"));
if ((D.judge_errors || []).length) judge.appendChild(h("p", {}, h("b", {}, "Invalid Judge replies: "), D.judge_errors.join("; ")));
judge.appendChild(h("h3", {}, "Tours"));
judge.appendChild(table(["pass", "stops", "solver", "status", "cover", "order", "length (m)", "flight (s)", "solve (ms)", "uncovered"],
  (D.tours || []).map(t => [t.pass_index, t.stops.length, t.solver, t.solver_status, `${t.cover_size}${t.cover_optimal ? " (optimal)" : ""}`,
    `${t.order_method}${t.order_optimal ? " (optimal)" : ""}`, fmt(t.length_m, 1), fmt(t.flight_time_s, 1), fmt(t.solve_ms, 1),
    (t.uncovered || []).map(u => u.request_id + (u.reason ? ": " + u.reason : "")).join("; ")]), [0, 1, 6, 7, 8]));

/* --- timeline ----------------------------------------------------------------------------------- */
const tl = document.getElementById("timeline");
const steps = (D.timeline || []).filter(x => x.duration_s !== null && x.duration_s !== undefined);
const total = steps.reduce((a, x) => Math.max(a, x.t_s || 0), 0) || 1;
const bars = h("div", {class: "timeline"});
for (const x of steps) {
  const name = (x.wrote || []).join("+") || x.source;
  const known = ["reason", "retain", "tour", "observe", "examine", "update", "judge", "finalize"];
  const cls = known.includes((x.wrote || [])[0]) ? "n-" + x.wrote[0] : "n-other";
  const left = 100 * ((x.t_s || 0) - x.duration_s) / total, width = Math.max(0.3, 100 * x.duration_s / total);
  const b = h("div", {class: "bar " + cls, style: `left:${left}%;width:${width}%`}, name);
  hoverable(b, `step ${x.step}: ${name}, ${fmt(x.duration_s, 3)} s (checkpoint ${x.checkpoint_id})`);
  bars.appendChild(b);
}
tl.appendChild(bars);
tl.appendChild(table(["step", "source", "wrote", "t (s)", "duration (s)", "checkpoint id", "next"],
  (D.timeline || []).map(x => [x.step, x.source, (x.wrote || []).join(", "), fmt(x.t_s, 3), fmt(x.duration_s, 3),
    h("code", {}, x.checkpoint_id), (x.next || []).join(", ")]), [0, 3, 4]));
const st = Object.entries(D.stage_s || {});
if (st.length) {
  tl.appendChild(h("h3", {}, "Wall time per stage (the process that finished the run)"));
  tl.appendChild(table(["stage", "s", "calls"], st.map(([k, v]) => [k, fmt(v, 3), (D.trace_counts || {})[k] ?? ""]), [1, 2]));
}

/* --- usage -------------------------------------------------------------------------------------- */
const models = (D.metadata || {}).model_ids || {};
/* every counter the accounting records, the usual ones first (new counters show up by themselves) */
function usageTable(first, rows, label) {
  const entries = Object.entries(rows || {}).filter(([, u]) => u && typeof u === "object" && "requests" in u);
  const firstCols = ["requests", "input_tokens", "output_tokens", "cached_tokens", "latency_s", "tool_calls", "invalid_replies"];
  const cols = [...firstCols.filter(c => entries.some(([, u]) => c in u)),
    ...[...new Set(entries.flatMap(([, u]) => Object.keys(u)))].filter(c => !firstCols.includes(c) && entries.some(([, u]) => typeof u[c] !== "object"))];
  return table([first, ...(label ? ["model"] : []), ...cols.map(c => c.replace(/_/g, " ").replace("latency s", "latency (s)"))],
    entries.map(([name, u]) => [name, ...(label ? [label(name)] : []),
      ...cols.map(c => typeof u[c] === "number" && !Number.isInteger(u[c]) ? fmt(u[c], 3) : fmt(u[c]))]),
    cols.map((_, i) => i + (label ? 2 : 1)));
}
const usageBox = document.getElementById("usage");
const roleRows = Object.fromEntries(Object.entries(D.usage || {}).filter(([k]) => k !== "stages"));
if (Object.keys(roleRows).length)
  usageBox.appendChild(usageTable("role", roleRows, role => models[role] || models[role.replace(/_.*/, "")] ||
    (role === "total" ? "" : (D.metadata || {}).agents_backend || "")));
else usageBox.appendChild(h("p", {class: "hint"}, "no usage recorded (unfinished run)"));
if (D.usage && D.usage.stages && Object.keys(D.usage.stages).length) {
  usageBox.appendChild(h("h3", {}, "Per stage"));
  usageBox.appendChild(h("div", {id: "usage-stages"}, usageTable("stage", D.usage.stages)));
}

/* --- run ------------------------------------------------------------------------------------------ */
const md = D.metadata || {};
document.getElementById("runinfo").append(kv({
  "run folder": D.run_dir, "checkpoint": D.checkpoint_id, "config hash": md.config_hash, "seed": md.seed,
  "scene seed": md.scene_seed, "prior hash": md.prior_hash, "agents": md.agents_backend, "prompt hashes": md.prompt_hashes,
  "forked from": (D.manifest || {}).forked_from, "checkpoints": D.checkpoint_stats}),
  h("details", {}, h("summary", {}, "config.yaml"), h("pre", {}, D.config_yaml)));
