#!/usr/bin/env python3
"""Reads `drivesweep simulate --csv FILE --csv-plain` as a data tool reads a CSV, with no
options (numpy.genfromtxt with the header as names), and checks its shape and its time column:
251 rows of the seven named columns, at 0, 0.02, ..., 5 s (the spec's default design at its
calculator's dt = 0.02 s over 5 s). Exits 1 with a message on the first difference."""
import sys

import numpy


def main(path):
    rows = numpy.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    names = ("time_s", "speed_mph", "accel_g", "force_n", "torque_nm", "status", "distance_m")
    if rows.dtype.names != names:
        sys.exit(f"{path}: columns {rows.dtype.names}, expected {names}")
    if len(rows) != 251:
        sys.exit(f"{path}: {len(rows)} rows, expected 251")
    for i, t in enumerate(rows["time_s"]):
        if t != round(i * 0.02, 2) or not numpy.isfinite(rows["speed_mph"][i]):
            sys.exit(f"{path}: row {i + 1} has time {t!r}, expected {round(i * 0.02, 2)}")
    if set(rows["status"]) != {"LIMIT", "MOTOR"}:
        sys.exit(f"{path}: statuses {set(rows['status'])}")


if __name__ == "__main__":
    main(sys.argv[1])
