#include "drivesweep/report/html_report_assets.hpp"

namespace drivesweep {

// clang-format off
const char* const kHtmlReportStyle = R"css(body { font-family: system-ui, sans-serif; margin: 0; color: #1a1a1a; background: #ffffff; }
nav { position: sticky; top: 0; z-index: 2; background: #f4f6f8; border-bottom: 1px solid #d0d7de;
      padding: 0.4rem 1rem; font-size: 0.9rem; }
nav a { margin-right: 1rem; color: #0b4f80; text-decoration: none; }
main { padding: 0 1rem 2rem; max-width: 100rem; }
h1 { font-size: 1.6rem; margin: 1rem 0 0.5rem; }
h2 { font-size: 1.25rem; border-bottom: 1px solid #d0d7de; padding-bottom: 0.2rem; margin-top: 1.6rem; }
h3 { font-size: 1.05rem; }
p, li { line-height: 1.4; max-width: 70rem; }
code { background: #f0f0f0; padding: 0 0.2rem; border-radius: 3px; }
.table-box { overflow-x: auto; }
table.data { border-collapse: collapse; font-size: 0.85rem; margin: 0.5rem 0; }
table.data th, table.data td { border: 1px solid #d0d7de; padding: 0.2rem 0.45rem; vertical-align: top; }
table.data th { background: #f4f6f8; text-align: left; }
table.data td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.data tbody tr:nth-child(even) { background: #fafbfc; }
table.data th.sortable { cursor: pointer; }
table.data th[aria-sort="ascending"]::after { content: " \25B2"; }
table.data th[aria-sort="descending"]::after { content: " \25BC"; }
table.data tr.ranges th { background: #ffffff; }
table.data tr.ranges input { width: 4.2rem; display: block; font-size: 0.75rem; }
table.data tr.selectable { cursor: pointer; }
table.data tr.selected { background: #ffe8e8 !important; outline: 2px solid #d62728; }
table.data tr.baseline { background: #eeeeee; font-style: italic; }
.filters { margin: 0.5rem 0; }
.filters input { width: 22rem; }
.alert { background: #fff4e5; border: 1px solid #f0a020; padding: 0.6rem; }
#selection { background: #f4f6f8; border: 1px solid #d0d7de; padding: 0.3rem 0.6rem; font-size: 0.85rem; }
#selection p { margin: 0.3rem 0; }
.chart-grid { display: grid; grid-template-columns: repeat(auto-fit, minmax(34rem, 1fr)); gap: 0 1.5rem; }
figure.chart { margin: 1rem 0; min-width: 0; }
.chart-box { position: relative; height: 24rem; }
figcaption, .curve-note { font-size: 0.85rem; color: #444444; }
.skipped { font-size: 0.85rem; color: #444444; }
)css";

// The tables: every one sortable by a click on a header (numbers by value, "-" last); the
// ranked table filterable by text and by a min and max per numeric column. The selection: ranks
// clicked in the ranked table or on the Pareto front, the rank-1 design at first, shown in
// #selection (data-selected: the ranks; data-pareto: the Pareto group). The charts: one per plot
// of the JSON block, by its "kind"; the speed and distance charts show the selected designs'
// lines and the baseline's. document.body's data-ready is set once everything is drawn.
const char* const kHtmlReportScriptTables = R"js((function () {
  "use strict";
  const data = JSON.parse(document.getElementById("plot-data").textContent);
  const plots = data.plots || [];
  const COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf",
                  "#bcbd22"];
  const CHOSEN = "#d62728";
  const state = {selected: [], pareto: null};  // ranks; a Pareto group's index
  const charts = [];

  // --- the tables ---------------------------------------------------------------------------

  function sectionTable(id) {
    const section = document.getElementById(id);
    return section ? section.querySelector("table.data") : null;
  }
  const ranked = sectionTable("ranked-designs");
  const pareto = sectionTable("pareto-front");

  // "1.192 (#1)" -> 1.192, "#2" -> 2, "-" or a name -> NaN.
  function cellNumber(text) {
    const m = /^#?(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)(?:\s|$|\()/i.exec(text.trim());
    return m ? parseFloat(m[1]) : NaN;
  }
  function headerCells(table) { return Array.from(table.tHead.rows[0].cells); }
  function bodyRows(table) { return Array.from(table.tBodies[0].rows); }
  function rankOf(row) { return cellNumber(row.cells[0].textContent); }
  // A row as "header: value" lines.
  function describeRow(table, row) {
    const names = headerCells(table).map(c => c.textContent);
    return Array.from(row.cells).map((c, i) => names[i] + ": " + c.textContent);
  }
  function rankedRow(rank) {
    return ranked ? bodyRows(ranked).find(r => rankOf(r) === rank) : undefined;
  }
  // The ranks column of the Pareto table ("#3" or "-") by group.
  function paretoRank(group) {
    if (!pareto) return NaN;
    const rows = bodyRows(pareto).filter(r => cellNumber(r.cells[0].textContent) === group + 1);
    const col = headerCells(pareto).findIndex(c => c.textContent === "ranked");
    return rows.length && col >= 0 ? cellNumber(rows[0].cells[col].textContent) : NaN;
  }

  // Unknown values ("-") last either way; numbers by value; words alphabetically.
  function compareCells(a, b, ascending) {
    const x = cellNumber(a), y = cellNumber(b);
    if (isNaN(x) !== isNaN(y)) return isNaN(x) ? 1 : -1;
    const r = isNaN(x) ? a.localeCompare(b) : x - y;
    return ascending ? r : -r;
  }

  function makeSortable(table) {
    const ths = headerCells(table);
    bodyRows(table).forEach((r, i) => { r.dataset.order = String(i); });
    ths.forEach((th, col) => {
      th.classList.add("sortable");
      th.tabIndex = 0;
      th.title = "Sort by this column";
      const sort = () => {
        const ascending = th.getAttribute("aria-sort") !== "ascending";
        ths.forEach(t => t.removeAttribute("aria-sort"));
        th.setAttribute("aria-sort", ascending ? "ascending" : "descending");
        const rows = bodyRows(table);
        rows.sort((a, b) => compareCells(a.cells[col].textContent, b.cells[col].textContent,
                                         ascending) || a.dataset.order - b.dataset.order);
        rows.forEach(r => table.tBodies[0].appendChild(r));
      };
      th.addEventListener("click", sort);
      th.addEventListener("keydown", e => {
        if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sort(); }
      });
    });
  }

  // A text filter over every cell, and a min and max per numeric column.
  function addFilters(table) {
    const rows = bodyRows(table);
    const box = document.createElement("div");
    box.className = "filters";
    const label = document.createElement("label");
    label.textContent = "Filter the ranked designs: ";
    const text = document.createElement("input");
    text.type = "search";
    text.id = "ranked-filter";
    text.placeholder = "text in any cell (a part, a belt, a value)";
    label.appendChild(text);
    const shown = document.createElement("span");
    shown.id = "ranked-shown";
    box.append(label, " ", shown);
    table.parentNode.parentNode.insertBefore(box, table.parentNode);
    const ranges = table.tHead.insertRow(1);
    ranges.className = "ranges";
    const limits = [];
    headerCells(table).forEach((th, col) => {
      const cell = document.createElement("th");
      const values = rows.map(r => r.cells[col].textContent.trim());
      const numeric = values.some(v => !isNaN(cellNumber(v))) &&
                      values.every(v => v === "-" || !isNaN(cellNumber(v)));
      if (numeric) {
        ["min", "max"].forEach(end => {
          const input = document.createElement("input");
          input.type = "number";
          input.step = "any";
          input.placeholder = end;
          input.className = end;
          input.setAttribute("aria-label", end + " " + th.textContent);
          input.dataset.col = String(col);
          cell.appendChild(input);
          limits.push(input);
        });
      }
      ranges.appendChild(cell);
    });
    const apply = () => {
      const needle = text.value.trim().toLowerCase();
      let count = 0;
      rows.forEach(r => {
        let ok = !needle ||
                 Array.from(r.cells).some(c => c.textContent.toLowerCase().includes(needle));
        limits.forEach(input => {
          if (!ok || input.value === "") return;
          const v = cellNumber(r.cells[Number(input.dataset.col)].textContent);
          const limit = parseFloat(input.value);
          if (isNaN(v) || (input.className === "min" ? v < limit : v > limit)) ok = false;
        });
        r.hidden = !ok;
        if (ok) count++;
      });
      shown.textContent = count + " of " + rows.length + " shown";
    };
    text.addEventListener("input", apply);
    limits.forEach(input => input.addEventListener("input", apply));
    apply();
  }

  // --- the selection ------------------------------------------------------------------------

  function toggle(rank) {
    const i = state.selected.indexOf(rank);
    if (i >= 0) state.selected.splice(i, 1); else state.selected.push(rank);
    state.selected.sort((a, b) => a - b);
  }

  function selectGroup(group) {
    state.pareto = state.pareto === group ? null : group;
    const rank = paretoRank(group);
    if (!isNaN(rank)) toggle(rank);
    update();
  }

  function renderSelection() {
    const box = document.getElementById("selection");
    if (!box) return;
    box.dataset.selected = state.selected.join(",");
    box.dataset.pareto = state.pareto === null ? "" : String(state.pareto + 1);
    box.replaceChildren();
    const title = document.createElement("p");
    const names = state.selected.map(r => "#" + r);
    if (state.pareto !== null) names.push("Pareto group " + (state.pareto + 1));
    title.textContent = names.length ? "Selected: " + names.join(", ")
                                     : "Nothing selected: click a row or a point.";
    box.appendChild(title);
    const lines = [];
    state.selected.forEach(r => {
      const row = rankedRow(r);
      if (row) lines.push(describeRow(ranked, row).join("; "));
    });
    if (state.pareto !== null && isNaN(paretoRank(state.pareto)) && pareto) {
      const row = bodyRows(pareto)[state.pareto];
      if (row) lines.push(describeRow(pareto, row).join("; "));
    }
    lines.forEach(l => {
      const p = document.createElement("p");
      p.className = "selected-design";
      p.textContent = l;
      box.appendChild(p);
    });
    if (names.length) {
      const clear = document.createElement("button");
      clear.type = "button";
      clear.textContent = "Clear the selection";
      clear.addEventListener("click", () => { state.selected = []; state.pareto = null; update(); });
      box.appendChild(clear);
    }
  }

  function update() {
    if (ranked) {
      bodyRows(ranked).forEach(r => {
        const on = state.selected.includes(rankOf(r));
        r.classList.toggle("selected", on);
        r.setAttribute("aria-selected", on ? "true" : "false");
      });
    }
    if (pareto) {
      bodyRows(pareto).forEach(r => {
        const group = cellNumber(r.cells[0].textContent) - 1;
        r.classList.toggle("selected", group === state.pareto);
      });
    }
    renderSelection();
    charts.forEach(c => { if (c.refresh) c.refresh(); c.chart.update("none"); });
  }

)js";
// clang-format on

}  // namespace drivesweep
