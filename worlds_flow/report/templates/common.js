/* Helpers shared by the run and the benchmark report (inlined before the page's own script). */
"use strict";
const SVGNS = "http://www.w3.org/2000/svg";

function svg(tag, attrs, parent) {
  const e = document.createElementNS(SVGNS, tag);
  for (const [k, v] of Object.entries(attrs || {})) if (v !== undefined && v !== null) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

/* h("td", {class: "num"}, "text", childNode, ...) */
function h(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? "" : v);
  }
  for (const c of children.flat(Infinity)) {
    if (c === undefined || c === null) continue;
    e.appendChild(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

function fmt(v, nd) {
  if (v === null || v === undefined || (typeof v === "number" && Number.isNaN(v))) return "–";
  if (typeof v === "number") return nd === undefined ? String(v) : v.toFixed(nd);
  return String(v);
}

function table(headers, rows, numeric) {
  const num = new Set(numeric || []);
  return h("table", {},
    h("thead", {}, h("tr", {}, headers.map((x, i) => h("th", {class: num.has(i) ? "num" : null}, x)))),
    h("tbody", {}, rows.map(r => h("tr", {}, r.map((c, i) => h("td", {class: num.has(i) ? "num" : null}, c))))));
}

function badge(text) { return h("span", {class: "badge " + text}, text); }
