"""Reads a benchmark's CSV for the chart scripts (plot.py, plot_models.py):
every row as a dict, the number columns as floats, and any mistake named
with the file and its line through the caller's fail(message)."""

import csv
import math


def read_rows(path, whose, columns, numbers, fail, positive=False):
    """The rows of `path`, `whose` CSV, which must have `columns`; the
    `numbers` among them finite (and > 0 with `positive`)."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames is None:
                fail(f"{path} is empty")
            missing = [c for c in columns if c not in reader.fieldnames]
            if missing:
                fail(f"{path} is not {whose} CSV: no column {', '.join(missing)}")
            rows = list(reader)
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")
    if not rows:
        fail(f"{path} has no rows")
    for line, row in enumerate(rows, start=2):
        for column in numbers:
            try:
                row[column] = float(row[column])
            except (TypeError, ValueError):
                fail(f"{path}:{line}: {column} is not a number: {row[column]!r}")
            if not math.isfinite(row[column]):
                fail(f"{path}:{line}: {column} is not finite")
            if positive and not row[column] > 0:
                fail(f"{path}:{line}: {column} is not a positive number")
    return rows
