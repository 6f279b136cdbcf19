#!/usr/bin/python3
"""Charts bench/models' CSV: time per image against model size.

One point per model and renderer (rangecast, Fidget's JIT, Fidget's VM),
labelled with the model, log-log; the unions of balls joined by a line per
renderer, since they are one model growing. Usage:

    /usr/bin/python3 bench/plot_models.py models.csv models.png [--title TEXT]

Needs matplotlib (Debian's python3-matplotlib; scripts/setup installs it).
"""

import argparse
import sys

import csv_rows  # bench/, beside this script

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

COLUMNS = ["model", "ops", "renderer", "median_ms"]

# Ours in black, as the defaults are in plot.py; Fidget's two evaluators in colour.
STYLES = {
    "rangecast": ("#111111", "o", "rangecast (defaults)"),
    "rangecast-other": ("#888888", "x", "rangecast, the other of ia and raa"),
    "fidget-jit": ("#c0392b", "s", "Fidget 0.5.1 JIT"),
    "fidget-vm": ("#1f4e9c", "D", "Fidget 0.5.1 VM"),
}


def fail(message):
    sys.exit(f"plot_models.py: {message}")


def read_rows(path):
    rows = csv_rows.read_rows(path, "bench/models'", COLUMNS, ["ops", "median_ms"], fail,
                              positive=True)
    for line, row in enumerate(rows, start=2):
        if row["renderer"] not in STYLES:
            fail(f"{path}:{line}: unknown renderer {row['renderer']!r}")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="bench/models --csv output")
    parser.add_argument("png", help="the chart to write")
    parser.add_argument("--title", help="the figure's title")
    args = parser.parse_args()

    rows = read_rows(args.csv)
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=100)
    for renderer, (colour, marker, label) in STYLES.items():
        mine = [r for r in rows if r["renderer"] == renderer]
        if not mine:
            continue
        balls = sorted((r for r in mine if r["model"].startswith("balls-")), key=lambda r: r["ops"])
        if len(balls) > 1:
            ax.plot([r["ops"] for r in balls], [r["median_ms"] for r in balls], color=colour,
                    lw=1, alpha=0.5, zorder=2)
        ax.scatter([r["ops"] for r in mine], [r["median_ms"] for r in mine], color=colour,
                   marker=marker, s=36, label=label, zorder=3)
        # Only ours is labelled: Fidget's points sit at the same ops, below or above.
        if renderer == "rangecast":
            for r in mine:
                ax.annotate(r["model"], (r["ops"], r["median_ms"]), xytext=(5, 4),
                            textcoords="offset points", fontsize=8, color="0.25")
    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.set_xlabel("model size: tape operations (rangecast's parse_vm, after folding and sharing)",
                  fontsize=9)
    ax.set_ylabel("median ms per image", fontsize=9)
    ax.grid(True, which="major", color="0.9", lw=0.6)
    ax.legend(fontsize=9, frameon=False, loc="upper left")
    ax.set_title(args.title or "Time per image against model size, same run (bench/models)",
                 fontsize=12)
    fig.tight_layout()
    fig.savefig(args.png)


if __name__ == "__main__":
    main()
