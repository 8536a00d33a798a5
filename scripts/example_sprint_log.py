#!/usr/bin/env python3
"""Writes studies/logs/shear-force-sprint.csv, the example log of docs/fitting.md ("A worked
example"): a made-up telemetry log of the shear-force design, not a measured one.

Usage:  python3 scripts/example_sprint_log.py SIMULATE_PLAIN_CSV OUT_CSV

SIMULATE_PLAIN_CSV is `drivesweep simulate studies/shear-force.json --method exact --dt 0.001
--t-end 3 --csv-plain --csv FILE --set friction_coefficient=0.85 --set speed_factor=0.8 --set
drivetrain_efficiency=0.75`: the exact motion of a robot whose mu, s and eta the fit should find.
This script makes a logger's file of it: the robot at rest for 0.4 s before the throttle opens,
samples about every 10 ms with jitter, time in milliseconds, speed in mph with Gaussian noise of
0.05 mph, and a few empty cells (dropped packets). Seeded: the same file every time.
"""

import csv
import random
import sys

START_S, MEAN_INTERVAL_S, NOISE_MPH, SEED = 0.4, 0.010, 0.05, 14


def main(argv):
    with open(argv[1], encoding="utf-8") as f:
        rows = [(float(r["time_s"]), float(r["speed_mph"])) for r in csv.DictReader(f)]
    rng = random.Random(SEED)
    t, out = 0.0, []
    last = rows[-1][0] + START_S
    while t <= last:
        step = round((t - START_S) * 1000)  # the 1 ms row at t - START_S
        speed = 0.0 if step <= 0 else rows[min(step, len(rows) - 1)][1]
        cell = "" if rng.random() < 0.01 else f"{speed + rng.gauss(0.0, NOISE_MPH):.3f}"
        out.append((f"{t * 1000:.0f}", cell))
        t += round(MEAN_INTERVAL_S * rng.uniform(0.6, 1.4), 3)
    with open(argv[2], "w", encoding="utf-8", newline="\n") as f:
        f.write("time_ms,speed_mph\n")
        for time_ms, cell in out:
            f.write(f"{time_ms},{cell}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
