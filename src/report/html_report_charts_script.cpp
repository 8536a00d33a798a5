// The second half of report.html's script (html_report_assets.hpp): the charts, drawn with
// Chart.js from the page's JSON block, and the page's wiring of tables, selection and charts.
#include "drivesweep/report/html_report_assets.hpp"

namespace drivesweep {

// clang-format off
const char* const kHtmlReportScriptCharts = R"js(  // --- the charts ---------------------------------------------------------------------------

  // "#1-#3, #5: ..." -> [1, 2, 3, 5].
  function ranksOf(label) {
    const head = label.split(":")[0];
    const out = [];
    head.split(",").forEach(part => {
      const m = /#(\d+)(?:-#(\d+))?/.exec(part);
      if (!m) return;
      const last = m[2] ? Number(m[2]) : Number(m[1]);
      for (let r = Number(m[1]); r <= last; r++) out.push(r);
    });
    return out;
  }
  function points(xs, ys) { return xs.map((x, i) => ({x: x, y: ys[i]})); }
  function axis(title, extra) {
    return Object.assign({type: "linear", title: {display: true, text: title}}, extra || {});
  }

  function linesChart(canvas, plot) {
    const series = plot.series.map((s, i) => ({
      label: s.label,
      data: points(s.x, s.y),
      showLine: true,
      pointRadius: 0,
      borderColor: s.baseline ? "#000000" : COLORS[(s.colour ?? i) % COLORS.length],
      backgroundColor: s.baseline ? "#000000" : COLORS[(s.colour ?? i) % COLORS.length],
      borderWidth: s.highlight ? 3 : 1.5,
      borderDash: s.dash || (s.baseline ? [6, 4] : []),
      ranks: s.baseline ? [] : ranksOf(s.label),
      baseline: !!s.baseline,
      mark: s.mark
    }));
    const datasets = series.slice();
    const marks = {label: plot.mark_label || "where each line covers the distance", data: [],
                   pointRadius: 5, showLine: false, backgroundColor: [], borderColor: []};
    if (plot.mark_label) datasets.push(marks);
    if (plot.hline) {
      const xs = plot.series.flatMap(s => s.x);
      datasets.push({label: plot.hline.label, showLine: true, pointRadius: 0,
                     borderColor: "#888888", borderDash: [3, 3], borderWidth: 1,
                     data: [{x: Math.min(...xs), y: plot.hline.y}, {x: Math.max(...xs), y: plot.hline.y}]});
    }
    const chart = new Chart(canvas, {
      type: "scatter",
      data: {datasets: datasets},
      options: {
        animation: false, responsive: true, maintainAspectRatio: false,
        interaction: {mode: "nearest", intersect: false},
        scales: {x: axis(plot.x_label), y: axis(plot.y_label)},
        plugins: {tooltip: {callbacks: {label: ctx => ctx.dataset.label + " (" +
          ctx.parsed.x + " s, " + ctx.parsed.y + ")"}}}
      }
    });
    // The selected designs' lines and the baseline's; the rank-1 line when none is selected.
    const refresh = () => {
      const wanted = state.selected.length ? state.selected : [1];
      marks.data = [];
      marks.backgroundColor = [];
      marks.borderColor = [];
      series.forEach(s => {
        s.hidden = !s.baseline && !s.ranks.some(r => wanted.includes(r));
        if (!s.hidden && s.mark) {
          marks.data.push({x: s.mark.x, y: s.mark.y});
          marks.backgroundColor.push(s.borderColor);
          marks.borderColor.push(s.borderColor);
        }
      });
      const missing = wanted.filter(r => !series.some(s => s.ranks.includes(r)));
      const note = canvas.closest("figure").querySelector(".curve-note") ||
                   canvas.closest("figure").appendChild(document.createElement("p"));
      note.className = "curve-note";
      note.textContent = missing.length
        ? missing.map(r => "#" + r).join(", ") + ": not among the plotted motions (the data holds " +
          "the top designs' motions only)."
        : "";
    };
    return {chart: chart, refresh: refresh};
  }

  function paretoChart(canvas, plot) {
    const sets = plot.sets.map(s => ({
      label: s.label,
      data: points(s.x, s.y),
      style: s.style,
      pointRadius: s.style === "front" ? 5 : 2.5,
      pointHoverRadius: s.style === "front" ? 8 : 4,
      backgroundColor: s.style === "front" ? "#1f77b4" : "rgba(150, 150, 150, 0.45)",
      borderColor: s.style === "front" ? "#0b4f80" : "rgba(150, 150, 150, 0.45)"
    }));
    const styles = {chosen: ["star", CHOSEN, 11], knee: ["rectRot", "#ff7f0e", 8],
                    baseline: ["crossRot", "#000000", 10]};
    const marked = plot.points.map(p => ({
      label: p.label, style: p.style, data: [{x: p.x, y: p.y}],
      pointStyle: styles[p.style][0], pointRadius: styles[p.style][2],
      pointHoverRadius: styles[p.style][2] + 2, borderWidth: 2,
      borderColor: styles[p.style][1], backgroundColor: styles[p.style][1]
    }));
    const front = sets.find(s => s.style === "front");
    const selected = {label: "selected", data: [], pointRadius: 12, pointHoverRadius: 12,
                      borderWidth: 3, borderColor: "#d62728", backgroundColor: "rgba(0,0,0,0)"};
    const frontIndex = sets.indexOf(front);
    const label = ctx => {
      const ds = ctx.dataset;
      if (ds === front) {
        const lines = ["Pareto group " + (ctx.dataIndex + 1)];
        const row = pareto ? bodyRows(pareto).find(
          r => cellNumber(r.cells[0].textContent) === ctx.dataIndex + 1) : null;
        if (row) lines.push(...describeRow(pareto, row));
        const rank = paretoRank(ctx.dataIndex);
        const rr = isNaN(rank) ? null : rankedRow(rank);
        if (rr) lines.push("--- as ranked:", ...describeRow(ranked, rr));
        return lines;
      }
      if (ds.style === "chosen" && rankedRow(1)) return [ds.label, ...describeRow(ranked, rankedRow(1))];
      return ds.label + ": (" + ctx.parsed.x + ", " + ctx.parsed.y + ")";
    };
    const chart = new Chart(canvas, {
      type: "scatter",
      data: {datasets: sets.concat(marked, [selected])},
      options: {
        animation: false, responsive: true, maintainAspectRatio: false,
        // Every dataset's point under the mouse: a front point under the star or the knee too.
        interaction: {mode: "point", intersect: true},
        scales: {x: axis(plot.x_label), y: axis(plot.y_label)},
        plugins: {tooltip: {callbacks: {label: label}}},
        onClick: (event, elements) => {
          const hit = elements.find(e => e.datasetIndex === frontIndex);
          if (hit) { selectGroup(hit.index); return; }
          const chosen = elements.find(e => chart.data.datasets[e.datasetIndex].style === "chosen");
          if (chosen) { toggle(1); update(); }
        }
      }
    });
    const refresh = () => {
      selected.data = [];
      if (!front) return;
      front.data.forEach((p, i) => {
        if (i === state.pareto || state.selected.includes(paretoRank(i))) selected.data.push(p);
      });
    };
    return {chart: chart, refresh: refresh};
  }

  // Viridis-like, from the worst value (dark) to the best (yellow).
  function ramp(t) {
    const stops = [[68, 1, 84], [33, 145, 140], [253, 231, 37]];
    const u = Math.min(1, Math.max(0, t)) * (stops.length - 1);
    const i = Math.min(stops.length - 2, Math.floor(u)), f = u - i;
    const c = stops[i].map((v, k) => Math.round(v + f * (stops[i + 1][k] - v)));
    return "rgb(" + c.join(", ") + ")";
  }

  function heatmapChart(canvas, plot) {
    const values = plot.z.flat().filter(v => v !== null);
    const lo = Math.min(...values), hi = Math.max(...values);
    const cells = [], colors = [];
    plot.z.forEach((row, iy) => row.forEach((v, ix) => {
      cells.push({x: ix, y: iy, v: v});
      const t = hi > lo ? (v - lo) / (hi - lo) : 1;
      colors.push(v === null ? "#dddddd" : ramp(plot.better === "lower" ? 1 - t : t));
    }));
    const nx = plot.x.length, ny = plot.y.length;
    // The points only catch the mouse; the plugin below fills each cell's rectangle.
    const size = ctx => {
      const a = ctx.chart.chartArea;
      return a ? Math.max(2, Math.min(a.width / nx, a.height / ny) / 2) : 4;
    };
    const fill = {id: "cells", beforeDatasetsDraw: chart => {
      const x = chart.scales.x, y = chart.scales.y, g = chart.ctx;
      g.save();
      cells.forEach((c, i) => {
        const left = x.getPixelForValue(c.x - 0.5), right = x.getPixelForValue(c.x + 0.5);
        const top = y.getPixelForValue(c.y + 0.5), bottom = y.getPixelForValue(c.y - 0.5);
        g.fillStyle = colors[i];
        g.fillRect(left, top, right - left + 0.5, bottom - top + 0.5);
      });
      g.restore();
    }};
    const at = (p, label, style, color) => ({
      label: label, data: [{x: plot.x.indexOf(p.x), y: plot.y.indexOf(p.y)}], pointStyle: style,
      pointRadius: 10, borderWidth: 2, borderColor: color, backgroundColor: color
    });
    const datasets = [{label: plot.z_label, data: cells, pointStyle: "rect", pointRadius: size,
                       pointHoverRadius: size, backgroundColor: "rgba(0, 0, 0, 0)",
                       borderColor: "rgba(0, 0, 0, 0)"}];
    if (plot.mark) datasets.push(at(plot.mark, plot.mark.label, "star", CHOSEN));
    if (plot.baseline) datasets.push(at(plot.baseline, plot.baseline.label, "crossRot", "#000000"));
    const ticks = list => ({min: -0.5, max: list.length - 0.5, grid: {display: false},
                            afterBuildTicks: scale => { scale.ticks = list.map((v, i) => ({value: i})); },
                            ticks: {autoSkip: true, callback: v => list[v] === undefined ? "" : list[v]}});
    const chart = new Chart(canvas, {
      type: "scatter",
      data: {datasets: datasets},
      plugins: [fill],
      options: {
        animation: false, responsive: true, maintainAspectRatio: false,
        scales: {x: axis(plot.x_label, ticks(plot.x)), y: axis(plot.y_label, ticks(plot.y))},
        plugins: {legend: {labels: {filter: item => item.datasetIndex > 0}},
                  subtitle: {display: true, text: "colour: " + plot.z_label +
                             " (dark: the worst here, yellow: the best; grey: none feasible)"},
                  tooltip: {callbacks: {label: ctx => {
          const p = ctx.raw;
          const where = plot.x_label + " " + plot.x[p.x] + ", " + plot.y_label + " " + plot.y[p.y];
          return ctx.datasetIndex === 0 ? where + ": " + (p.v === null ? "no feasible design" : p.v)
                                        : ctx.dataset.label + " (" + where + ")";
        }}}}
      }
    });
    return {chart: chart};
  }

  function boxChart(canvas, plot) {
    const labels = plot.boxes.map(b => b.label);
    const color = b => b.highlight ? CHOSEN : "#1f77b4";
    const low = b => (b.min === null ? b.p10 : b.min), high = b => (b.max === null ? b.p90 : b.max);
    const boxes = {label: "p10 to p90", data: plot.boxes.map(b => [b.p10, b.p90]),
                   backgroundColor: plot.boxes.map(b => color(b) + "66"),
                   borderColor: plot.boxes.map(color), borderWidth: 1.5, barPercentage: 0.6,
                   grouped: false};
    const whiskers = {label: "min to max", data: plot.boxes.map(b => [low(b), high(b)]),
                      backgroundColor: "#555555", borderWidth: 0, barPercentage: 0.06,
                      grouped: false};
    const dot = (key, label, style) => ({type: "line", label: label, showLine: false,
                                         data: plot.boxes.map(b => b[key]), pointStyle: style,
                                         pointRadius: 6, backgroundColor: "#000000",
                                         borderColor: "#000000"});
    const chart = new Chart(canvas, {
      type: "bar",
      data: {labels: labels, datasets: [whiskers, boxes, dot("mean", "mean", "circle"),
                                        dot("statistic", plot.statistic_label, "rectRot")]},
      options: {
        animation: false, responsive: true, maintainAspectRatio: false,
        scales: {x: {title: {display: true, text: plot.x_label}},
                 y: axis(plot.y_label, {beginAtZero: false})},
        onClick: (event, elements) => {
          if (elements.length) { toggle(ranksOf(labels[elements[0].index])[0]); update(); }
        }
      }
    });
    const refresh = () => {
      boxes.borderWidth = plot.boxes.map(b => state.selected.includes(ranksOf(b.label)[0]) ? 4 : 1.5);
    };
    return {chart: chart, refresh: refresh};
  }

  // A match: per design one motor's winding temperature (solid) and its case's (dotted, the
  // same colour) against match time, the selected designs' and the baseline's; the limit dashed.
  function matchChart(canvas, plot) {
    const series = [];
    plot.series.forEach((s, k) => {
      const common = {x: s.x, baseline: s.baseline, highlight: s.highlight, colour: k};
      series.push(Object.assign({label: s.label + " (winding)", y: s.winding}, common));
      series.push(Object.assign({label: s.label + " (case)", y: s.case, dash: [2, 3]}, common));
    });
    return linesChart(canvas, {x_label: plot.x_label, y_label: plot.y_label, series: series,
                               hline: plot.limit});
  }

  const makers = {lines: linesChart, scatter: paretoChart, heatmap: heatmapChart, box: boxChart,
                  match: matchChart};

  function drawCharts() {
    if (typeof Chart === "undefined") return;
    Chart.defaults.font.family = "system-ui, sans-serif";
    plots.forEach((plot, k) => {
      const canvas = document.getElementById("chart-" + k);
      const make = makers[plot.kind];
      if (canvas && make) charts.push(make(canvas, plot));
    });
  }

  document.querySelectorAll("table.data").forEach(makeSortable);
  if (ranked) {
    addFilters(ranked);
    bodyRows(ranked).forEach(r => {
      r.classList.add("selectable");
      r.addEventListener("click", () => { toggle(rankOf(r)); update(); });
    });
    if (bodyRows(ranked).length) state.selected = [1];
  }
  if (pareto) {
    bodyRows(pareto).forEach(r => {
      r.classList.add("selectable");
      r.addEventListener("click", () => selectGroup(cellNumber(r.cells[0].textContent) - 1));
    });
  }
  drawCharts();
  update();
  document.body.dataset.ready = "true";
})();
)js";
// clang-format on

}  // namespace drivesweep
