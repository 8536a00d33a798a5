#!/usr/bin/env python3
"""Draws the design-review plots of a `drivesweep run` from the plot data it writes.

Usage:  python3 scripts/plot.py PLOT_DATA.json OUT_DIR

drivesweep decides what each plot shows (src/report/plot_data.cpp); this script only renders
the data with matplotlib (Debian: apt-get install python3-matplotlib). Each PNG is drawn to a
temporary file in OUT_DIR and renamed over its name, so no half-written PNG is ever left.

Exit codes: 0 every plot drawn, 1 a plot failed, 2 usage or unreadable data, 3 matplotlib is
missing (drivesweep then tries its next interpreter, or says how to install it).
"""

import json
import math
import os
import sys
import tempfile

EXIT_FAILED, EXIT_USAGE, EXIT_NO_MATPLOTLIB = 1, 2, 3

WIDTH_IN, HEIGHT_IN, DPI = 9.0, 5.6, 110  # 990 x 616 px
CHOSEN_COLOUR = "#d62728"
KNEE_COLOUR = "#ff7f0e"
FRONT_COLOUR = "#1f77b4"
BASELINE_COLOUR = "black"


def load_matplotlib():
    try:
        import matplotlib

        matplotlib.use("Agg")  # no display needed
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"matplotlib is missing ({e}); install it with: apt-get install python3-matplotlib",
              file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    return plt


def finite(values):
    return [math.nan if v is None else float(v) for v in values]


def new_figure(plt, plot):
    fig, ax = plt.subplots(figsize=(WIDTH_IN, HEIGHT_IN), dpi=DPI, layout="constrained")
    ax.set_title(plot["title"], fontsize=12)
    ax.set_xlabel(plot["x_label"], fontsize=11)
    ax.set_ylabel(plot["y_label"], fontsize=11)
    return fig, ax


def line_colours(plt):
    """tab10 without its red, which marks the chosen design alone."""
    return [c for i, c in enumerate(plt.get_cmap("tab10").colors) if i != 3]


def draw_series(ax, drawn, mark_size):
    """drawn: (series, colour, width, zorder) tuples; returns the line handles."""
    handles = []
    for s, colour, width, z in drawn:
        (line,) = ax.plot(finite(s["x"]), finite(s["y"]), label=s["label"], color=colour,
                          linewidth=width, zorder=z,
                          linestyle="--" if s.get("baseline") else "-")
        handles.append(line)
        mark = s.get("mark")
        if mark is not None and mark["x"] is not None:
            ax.plot([mark["x"]], [mark["y"]], marker="o", markersize=mark_size, color=colour,
                    markeredgecolor="black", markeredgewidth=0.6, zorder=z + 2)
    return handles


def draw_lines(plt, plot):
    fig, ax = new_figure(plt, plot)
    colours = line_colours(plt)
    drawn = []
    others = 0
    for s in plot["series"]:
        if s.get("baseline"):
            drawn.append((s, BASELINE_COLOUR, 2.0, 4))
        elif s.get("highlight"):
            drawn.append((s, CHOSEN_COLOUR, 3.0, 3))
        else:
            drawn.append((s, colours[others % len(colours)], 1.6, 2))
            others += 1
    handles = draw_series(ax, drawn, 7)
    if plot.get("mark_label"):  # a legend entry for the dots
        handles.append(ax.plot([], [], linestyle="none", marker="o", markersize=7,
                               color="white", markeredgecolor="black",
                               label=plot["mark_label"])[0])
    hline = plot.get("hline")
    if hline is not None:
        handles.append(ax.axhline(hline["y"], color="0.35", linestyle="--", linewidth=1.2,
                                  label=hline["label"], zorder=1))
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(handles=handles, loc="lower right", fontsize=9, framealpha=0.92)
    if plot.get("zoom"):
        zoom_on_marks(plt, ax, drawn, hline)
    return fig


def zoom_on_marks(plt, ax, drawn, hline):
    """An inset magnifying where the ranked designs' lines reach their marks (the objective's
    distance): they differ there by a few per cent, too little to see on the full axes."""
    marks = [s["mark"] for s, _, _, _ in drawn
             if s.get("mark") and s["mark"]["x"] is not None and not s.get("baseline")]
    if len(marks) < 2:
        return
    x0 = min(m["x"] for m in marks)
    x1 = max(m["x"] for m in marks)
    pad = max(0.25 * (x1 - x0), 0.004)
    lo, hi = x0 - pad, x1 + pad
    inset = ax.inset_axes([0.06, 0.42, 0.42, 0.52])
    draw_series(inset, drawn, 6)
    if hline is not None:
        inset.axhline(hline["y"], color="0.35", linestyle="--", linewidth=1.0, zorder=1)
    ys = [y for s, _, _, _ in drawn for x, y in zip(finite(s["x"]), finite(s["y"]))
          if lo <= x <= hi]
    inset.set_xlim(lo, hi)
    if ys:
        inset.set_ylim(min(ys), max(ys))
    inset.xaxis.set_major_locator(plt.MaxNLocator(5))
    inset.yaxis.set_major_locator(plt.MaxNLocator(5))
    inset.grid(True, alpha=0.3)
    inset.tick_params(labelsize=8)
    inset.set_title("zoomed in where the lines reach it", fontsize=9)
    ax.indicate_inset_zoom(inset, edgecolor="0.3")


def draw_match(plt, plot):
    """A match: per design one motor's winding temperature (solid) and case temperature (dotted,
    the same colour) against match time; the windings' limit as a dashed line."""
    fig, ax = new_figure(plt, plot)
    colours = line_colours(plt)
    handles = []
    others = 0
    for s in plot["series"]:
        if s.get("baseline"):
            colour, width, z = BASELINE_COLOUR, 1.8, 4
        elif s.get("highlight"):
            colour, width, z = CHOSEN_COLOUR, 2.6, 3
        else:
            colour, width, z = colours[others % len(colours)], 1.6, 2
            others += 1
        x = finite(s["x"])
        (line,) = ax.plot(x, finite(s["winding"]), label=s["label"], color=colour,
                          linewidth=width, zorder=z,
                          linestyle="--" if s.get("baseline") else "-")
        handles.append(line)
        ax.plot(x, finite(s["case"]), color=colour, linewidth=max(1.0, width - 0.6), zorder=z,
                linestyle=":")
    handles.append(ax.plot([], [], color="0.3", linestyle=":", label=plot["case_label"])[0])
    limit = plot.get("limit")
    if limit is not None:
        handles.append(ax.axhline(limit["y"], color="0.35", linestyle="--", linewidth=1.2,
                                  label=limit["label"], zorder=1))
    ax.set_xlim(left=0)
    ax.grid(True, alpha=0.3)
    ax.legend(handles=handles, loc="best", fontsize=9, framealpha=0.92)
    return fig


def draw_scatter(plt, plot):
    fig, ax = new_figure(plt, plot)
    for s in plot["sets"]:
        x, y = finite(s["x"]), finite(s["y"])
        if s["style"] == "front":
            ax.scatter(x, y, s=60, color=FRONT_COLOUR, edgecolor="white", linewidth=0.6,
                       label=s["label"], zorder=3)
        else:
            ax.scatter(x, y, s=14, color="0.6", alpha=0.7, linewidth=0, label=s["label"],
                       zorder=2)
    for p in plot["points"]:
        if p["x"] is None or p["y"] is None:
            continue
        if p["style"] == "chosen":
            ax.scatter([p["x"]], [p["y"]], s=320, marker="*", color=CHOSEN_COLOUR,
                       edgecolor="black", linewidth=0.8, label=p["label"], zorder=5)
        elif p["style"] == "baseline":
            ax.scatter([p["x"]], [p["y"]], s=150, marker="X", color=BASELINE_COLOUR,
                       edgecolor="white", linewidth=0.8, label=p["label"], zorder=6)
        else:
            ax.scatter([p["x"]], [p["y"]], s=170, marker="D", facecolor="none",
                       edgecolor=KNEE_COLOUR, linewidth=2.2, label=p["label"], zorder=4)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=9, framealpha=0.92)
    return fig


def tick_positions(n, most=16):
    step = max(1, math.ceil(n / most))
    return list(range(0, n, step))


def draw_heatmap(plt, plot):
    import numpy as np

    fig, ax = new_figure(plt, plot)
    xs, ys = plot["x"], plot["y"]
    z = np.array([finite(row) for row in plot["z"]], dtype=float)
    cmap = plt.get_cmap("viridis_r" if plot["better"] == "lower" else "viridis").copy()
    cmap.set_bad("0.88")  # no feasible design
    image = ax.imshow(np.ma.masked_invalid(z), origin="lower", aspect="auto", cmap=cmap,
                      interpolation="nearest")
    bar = fig.colorbar(image, ax=ax)
    bar.set_label(plot["z_label"], fontsize=10)
    for axis, values, setter, labeler in ((ax.xaxis, xs, ax.set_xticks, ax.set_xticklabels),
                                          (ax.yaxis, ys, ax.set_yticks, ax.set_yticklabels)):
        ticks = tick_positions(len(values))
        setter(ticks)
        labeler([f"{values[i]:g}" for i in ticks])
    mark = plot.get("mark")
    marked = False
    if mark is not None and mark["x"] in xs and mark["y"] in ys:
        ax.scatter([xs.index(mark["x"])], [ys.index(mark["y"])], s=260, marker="*",
                   color=CHOSEN_COLOUR, edgecolor="white", linewidth=1.0,
                   label=f'{mark["label"]}, the chosen design', zorder=5)
        marked = True
    baseline = plot.get("baseline")
    if baseline is not None and baseline["x"] in xs and baseline["y"] in ys:
        ax.scatter([xs.index(baseline["x"])], [ys.index(baseline["y"])], s=150, marker="X",
                   color=BASELINE_COLOUR, edgecolor="white", linewidth=1.0,
                   label=baseline["label"], zorder=6)
        marked = True
    if marked:
        ax.legend(loc="upper right", fontsize=9, framealpha=0.9)
    ax.text(1.0, -0.13, "grey: no feasible design", transform=ax.transAxes, ha="right",
            va="top", fontsize=8, color="0.35")
    return fig


def draw_fit(plt, plot):
    """`drivesweep fit`: one panel per logged column, its samples as points and, when given, the
    fitted model as a line (a residual panel has a zero line instead)."""
    panels = plot["panels"]
    # Each panel at least 2.2 in tall, room for its y label: the figure grows past two panels.
    height = max(HEIGHT_IN, 2.2 * len(panels) + 0.8)
    fig, axes = plt.subplots(len(panels), 1, figsize=(WIDTH_IN, height), dpi=DPI,
                             layout="constrained", sharex=True, squeeze=False)
    fig.suptitle(plot["title"], fontsize=12)
    for ax, panel in zip(axes[:, 0], panels):
        points = panel["points"]
        ax.plot(finite(points["x"]), finite(points["y"]), linestyle="none", marker=".",
                markersize=3, color=FRONT_COLOUR, label=points["label"], zorder=2)
        line = panel.get("line")
        if line is not None:
            ax.plot(finite(line["x"]), finite(line["y"]), color=CHOSEN_COLOUR, linewidth=1.8,
                    label=line["label"], zorder=3)
        else:
            ax.axhline(0.0, color="0.35", linestyle="--", linewidth=1.0, zorder=1)
        ax.set_ylabel(panel["y_label"], fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=9, framealpha=0.92)
    axes[-1, 0].set_xlabel(plot["x_label"], fontsize=11)
    return fig


def draw_box(plt, plot):
    """One box per design: p10 to p90, whiskers min to max (a whisker whose end is null, not
    reached in some scenario, stops at the box), a dot at the mean, a diamond at the statistic."""
    fig, ax = new_figure(plt, plot)
    boxes = plot["boxes"]
    stats = []
    for b in boxes:
        low, high = b["p10"], b["p90"]
        stats.append({"label": b["label"], "q1": low, "q3": high, "med": b["mean"],
                      "whislo": low if b["min"] is None else b["min"],
                      "whishi": high if b["max"] is None else b["max"]})
    colours = [CHOSEN_COLOUR if b["highlight"] else FRONT_COLOUR for b in boxes]
    drawn = ax.bxp(stats, positions=range(1, len(boxes) + 1), widths=0.55, showfliers=False,
                   patch_artist=True, medianprops={"linewidth": 0})
    for patch, colour in zip(drawn["boxes"], colours):
        patch.set_facecolor(colour)
        patch.set_alpha(0.35)
        patch.set_edgecolor(colour)
    xs = list(range(1, len(boxes) + 1))
    means = finite([b["mean"] for b in boxes])
    statistics = finite([b["statistic"] for b in boxes])
    ax.scatter(xs, means, s=30, color="black", label="mean", zorder=4)
    ax.scatter(xs, statistics, s=70, marker="D", facecolor="none", edgecolor=KNEE_COLOUR,
               linewidth=2.0, label=plot["statistic_label"], zorder=5)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(loc="best", fontsize=9, framealpha=0.92)
    return fig


DRAW = {"lines": draw_lines, "scatter": draw_scatter, "heatmap": draw_heatmap, "fit": draw_fit,
        "box": draw_box, "match": draw_match}


def save_atomically(plt, fig, path):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=DPI, metadata={"Software": None})
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    finally:
        plt.close(fig)


def main(argv):
    if len(argv) != 3:
        print("usage: plot.py PLOT_DATA.json OUT_DIR", file=sys.stderr)
        return EXIT_USAGE
    plt = load_matplotlib()
    try:
        with open(argv[1], encoding="utf-8") as f:
            data = json.load(f)
        plots = data["plots"]
    except (OSError, ValueError, KeyError) as e:
        print(f"{argv[1]}: cannot read the plot data: {e}", file=sys.stderr)
        return EXIT_USAGE
    for plot in plots:
        try:
            fig = DRAW[plot["kind"]](plt, plot)
            save_atomically(plt, fig, os.path.join(argv[2], plot["file"]))
        except Exception as e:  # one line for drivesweep's message
            print(f'{plot.get("file", "?")}: {type(e).__name__}: {e}', file=sys.stderr)
            return EXIT_FAILED
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
