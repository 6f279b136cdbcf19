#!/usr/bin/python3
"""Charts bench/accuracy's CSV: time per image against depth error.

One panel per surface, one line per configuration through its tolerances
and, where the CSV has it, Fidget's line through its depth levels, log-log;
the grey steps are each panel's Pareto front over every point. Usage:

    /usr/bin/python3 bench/plot.py accuracy.csv accuracy.png [--title TEXT]

Needs matplotlib (Debian's python3-matplotlib; scripts/setup installs it).
"""

import argparse
import math
import sys
import textwrap

import csv_rows  # bench/, beside this script

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

NUMBERS = [
    "setting",
    "median_ms",
    "both_hit",
    "mean_depth_error",
    "only_config",
    "only_reference",
    "reference_unverified",
    "reference_tolerance",
    "reference_tolerance_in_heights",
]
COLUMNS = ["surface", "tool", "configuration", "reference"] + NUMBERS
PEER = "Fidget"  # the tool whose settings are depth levels, not tolerances

# A log axis has no 0: errors of exactly 0 are drawn here, and the figure says so.
ERROR_FLOOR = 1e-17

# Colour by arithmetic (IA blues, AA browns, AA' green, RAA reds), marker by
# method; the renderer's defaults (RAA with beams) in black.
STYLES = {
    "IA pure": ("#1f4e9c", "o"),
    "IA Brent": ("#5b9bd5", "s"),
    "AA pure": ("#e07b00", "o"),
    "AA Brent": ("#8c510a", "s"),
    "AA' pure": ("#2e8b57", "v"),
    "RAA pure": ("#c0392b", "o"),
    "RAA Brent": ("#8e44ad", "s"),
    "RAA Newton": ("#e377c2", "D"),
    "RAA beams": ("#111111", "*"),
    PEER: ("#00a5a5", "P"),
}
FALLBACK_MARKERS = "^<>phX*"


def fail(message):
    sys.exit(f"plot.py: {message}")


def read_rows(path):
    return csv_rows.read_rows(path, "bench/accuracy's", COLUMNS, NUMBERS, fail)


def ordered(values):
    """The distinct values, in order of first appearance."""
    return list(dict.fromkeys(values))


def ranked_error(row):
    """As bench/accuracy ranks a cell: one that hits nothing the reference hits
    has measured nothing, and one that misses a proven hit is wrong."""
    if row["both_hit"] == 0 or row["only_reference"] > 0:
        return math.inf
    return row["mean_depth_error"]


def pareto_front(rows):
    """The (error, ms) points that no other point beats in both, by error."""
    points = [(ranked_error(r), r["median_ms"]) for r in rows]
    front = [
        p
        for p in points
        if p[0] != math.inf
        and not any(q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1]) for q in points)
    ]
    return sorted(set(front))


def label_times(ax, ms):
    """Plain millisecond labels, with more ticks per decade the less the panel spans."""
    positive = [t for t in ms if t > 0] or [1.0]
    decades = math.log10(max(positive) / min(positive))
    subs = (1, 1.5, 2, 3, 5, 7) if decades < 0.5 else (1, 2, 5) if decades < 1.5 else (1,)
    ax.yaxis.set_major_locator(ticker.LogLocator(subs=subs))
    ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(ticker.NullFormatter())


def style(configuration, index):
    if configuration in STYLES:
        return STYLES[configuration]
    return (f"C{index % 10}", FALLBACK_MARKERS[index % len(FALLBACK_MARKERS)])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="bench/accuracy --csv output")
    parser.add_argument("png", help="the chart to write")
    parser.add_argument("--title", help="the figure's title")
    args = parser.parse_args()

    rows = read_rows(args.csv)
    surfaces = ordered(r["surface"] for r in rows)
    configurations = ordered(r["configuration"] for r in rows)
    ours = [r for r in rows if r["tool"] != PEER]
    tolerances = sorted({r["setting"] for r in ours}, reverse=True)
    levels = sorted({int(r["setting"]) for r in rows if r["tool"] == PEER})
    reference = rows[0]["reference"]
    reference_tolerance = rows[0]["reference_tolerance"]

    columns = min(3, len(surfaces))
    panel_rows = math.ceil(len(surfaces) / columns)
    fig, axes = plt.subplots(
        panel_rows,
        columns,
        figsize=(4 * columns, 3.3 * panel_rows + 1.1),
        dpi=100,
        sharex=True,
        squeeze=False,
    )
    clamped = 0
    for index, surface in enumerate(surfaces):
        ax = axes[index // columns][index % columns]
        mine = [r for r in rows if r["surface"] == surface]
        points = [(r["mean_depth_error"], r["median_ms"]) for r in mine]

        # The front first, underneath: a grey staircase and a halo on its points.
        front = pareto_front(mine)
        xs = [max(e, ERROR_FLOOR) for e, _ in front]
        ys = [ms for _, ms in front]
        ax.step(xs, ys, where="post", color="0.55", lw=1.4, zorder=1)
        ax.scatter(xs, ys, s=190, color="0.82", edgecolors="none", zorder=2)

        for c, configuration in enumerate(configurations):
            colour, marker = style(configuration, c)
            line = [r for r in mine if r["configuration"] == configuration]
            if not line:
                continue
            peer = line[0]["tool"] == PEER
            # Coarse to fine: tolerances falling, depth levels rising.
            line.sort(key=lambda r: r["setting"] if peer else -r["setting"])
            errors = [max(r["mean_depth_error"], ERROR_FLOOR) for r in line]
            clamped += sum(r["mean_depth_error"] < ERROR_FLOOR for r in line)
            ms = [r["median_ms"] for r in line]
            ax.plot(errors, ms, color=colour, lw=2 if peer else 1.2, ls="--" if peer else "-",
                    alpha=0.85, zorder=3)
            if peer:  # each point's depth levels beside it
                for r, e, t in zip(line, errors, ms):
                    ax.annotate(f"{int(r['setting'])}", (e, t), textcoords="offset points",
                                xytext=(4, -9), fontsize=6.5, color=colour, zorder=5)
            for r, e, t in zip(line, errors, ms):
                mismatched = r["only_config"] + r["only_reference"] > 0
                ax.plot(
                    e,
                    t,
                    marker=marker,
                    ms=5.5,
                    color=colour,
                    mfc="white" if mismatched else colour,
                    mew=1.3,
                    zorder=4,
                )

        ax.axvline(mine[0]["reference_tolerance_in_heights"], color="0.4", ls=":", lw=1, zorder=0)
        ax.set_xscale("log")
        ax.set_yscale("log")
        label_times(ax, [ms for _, ms in points])
        unverified = int(mine[0]["reference_unverified"])
        title = surface if not unverified else f"{surface} ({unverified} ref. px unproven)"
        ax.set_title(title, fontsize=11)
        ax.grid(True, which="major", color="0.9", lw=0.6)
        ax.tick_params(labelsize=8)
        if index % columns == 0:
            ax.set_ylabel("median ms per image", fontsize=9)
    for index in range(len(surfaces), panel_rows * columns):
        axes[index // columns][index % columns].set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("mean depth error / box height", fontsize=9)
        ax.xaxis.set_tick_params(labelbottom=True)

    handles = []
    for c, configuration in enumerate(configurations):
        colour, marker = style(configuration, c)
        peer = configuration == PEER
        handles.append(
            Line2D([], [], color=colour, marker=marker, ms=6, lw=2 if peer else 1.2,
                   ls="--" if peer else "-",
                   label="Fidget (depth levels)" if peer else configuration)
        )
    handles += [
        Line2D(
            [], [], color="0.55", lw=1.4, marker="o", ms=12, mfc="0.82", mec="0.82",
            label="Pareto front",
        ),
        Line2D(
            [], [], color="0.3", marker="o", ms=6, mfc="white", lw=0,
            label="hollow: hit/miss mismatch",
        ),
        Line2D([], [], color="0.4", ls=":", lw=1, label="reference tolerance"),
    ]
    fig.legend(
        handles=handles, loc="upper center", ncol=6, fontsize=9, frameon=False,
        bbox_to_anchor=(0.5, 0.952),
    )

    tight, loose = tolerances[-1], tolerances[0]
    peer_title = f"; Fidget at {levels[0]} to {levels[-1]} depth levels" if levels else ""
    fig.suptitle(
        args.title
        or "Time per image against depth error, orthographic on Fidget's grid\n"
        f"tolerance {loose:.0e} to {tight:.0e} of the box diagonal{peer_title}",
        fontsize=13,
        y=0.995,
    )
    notes = [
        "Every point of a panel renders the same pixels: the surface seen along -z over its box, "
        "each ray down one of Fidget's voxel columns. Depth error: |t - t_ref| / box height "
        "(its z extent), mean over the pixels hit by both;",
        f"reference: {reference} at {reference_tolerance:.0e} of the box diagonal (dotted: that "
        "tolerance in box heights), outward rounding, its proven hits and misses only. Our lines "
        f"run through their tolerances from {loose:.0e} (right) to {tight:.0e} (left).",
    ]
    if levels:
        notes.append(
            "Fidget (dashed, its depth levels beside each point): the same columns at each number "
            "of voxels along z, its depth read as the z midway between the two samples where h "
            "changes sign (f32, nothing proven); its time is its render's, not its process's.")
    notes.append(
        "Hollow markers: some pixels hit by only one of the line and the reference. Pareto "
        "front: points no other point of the panel beats in both time and error. Time axes "
        "differ between panels.")
    if clamped:
        notes.append(f"{clamped} point(s) with a mean error of exactly 0 are drawn at "
                     f"{ERROR_FLOOR:.0e}.")
    lines = textwrap.wrap(" ".join(notes), 190)
    fig.text(0.01, 0.005, "\n".join(lines), fontsize=7.5, color="0.3", va="bottom")
    fig.tight_layout(rect=(0, 0.0105 * len(lines) + 0.01, 1, 0.925))
    fig.savefig(args.png)


if __name__ == "__main__":
    main()
