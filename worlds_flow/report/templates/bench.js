/* The benchmark report: report.md's tables and plots, and one row per episode with a link to its
   run report (a relative file link: the folder can be copied as a whole). */
"use strict";
const B = JSON.parse(document.getElementById("bench-data").textContent);
document.getElementById("title").textContent = B.title;
const chips = document.getElementById("chips");
const eps = B.episodes;
const arms = [...new Set(eps.map(e => e.arm))];
for (const t of [`${eps.length} rows`, `${new Set(eps.map(e => e.episode_id)).size} episodes`,
  `arms: ${arms.join(", ")}`, `primary budget ${B.budget}`, `results: ${B.results}`])
  chips.appendChild(h("span", {class: "chip"}, t));

/* report.md: headings, paragraphs, tables */
const tables = document.getElementById("tables");
for (const b of B.blocks) {
  if (b.kind === "table") tables.appendChild(h("div", {class: "md-table"}, table(b.header, b.rows, b.numeric)));
  else if (b.kind === "p") tables.appendChild(h("p", {}, b.text));
  else tables.appendChild(h(b.kind, {}, b.text));
}

const plots = document.getElementById("plots");
if (!B.plots.length) plots.appendChild(h("p", {class: "hint"}, "no plots (no finished rows)"));
for (const p of B.plots) plots.appendChild(h("figure", {style: "display:inline-block;margin:4px"},
  h("img", {class: "plot", src: p.src, alt: p.name}), h("figcaption", {class: "hint"}, p.name)));

/* episodes, filterable by arm */
const box = document.getElementById("episodes");
const filter = document.getElementById("episode-filter");
const shown = new Set(arms);
function yesno(v) { return v === true ? badge("PASS") : v === false ? badge("FAIL") : "–"; }
function render() {
  const rows = eps.filter(e => shown.has(e.arm));
  box.replaceChildren(table(["episode", "arm", "kind", `success@${B.budget}`, "oracle", "SPL", "NE (m)",
    "committed", "via", "stops", "requests", "wall (s)", "run report"],
    rows.map(e => [e.episode_id, e.arm, e.target_kind || "", yesno(e.success), yesno(e.oracle_success),
      fmt(e.spl, 3), fmt(e.ne_m, 1), e.committed ? "yes" : "no", e.via || "", fmt(e.stops), fmt(e.requests),
      fmt(e.wall_s, 2),
      e.link ? h("a", {class: "run-link", href: e.link, "data-run": e.run_id}, e.run_id)
        : h("span", {class: "hint"}, e.note || "–")]), [5, 6, 9, 10, 11]));
}
for (const a of arms) {
  const cb = h("input", {type: "checkbox", checked: true});
  cb.addEventListener("change", () => { if (cb.checked) shown.add(a); else shown.delete(a); render(); });
  filter.appendChild(h("label", {}, cb, a));
}
render();
