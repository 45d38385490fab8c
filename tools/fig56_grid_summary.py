#!/usr/bin/env python3
"""The table of a Fig. 5.6 grid's results (sweeps/fig5_6_grid.yaml, sweeps/fig5_6_limits.yaml,
sweeps/fig5_6_ready.yaml, sweeps/fig5_6_no_wall.yaml; docs/hand.md secs. 14-16).

    build/bin/pushsim sweep sweeps/fig5_6_grid.yaml --out DIR --jobs 2
    tools/fig56_grid_summary.py DIR/results.csv

A run is recovered when it completed, did not fall and landed every planned step (as maxpush
judges a walk). The grid's axes are the wall (three distances), push.start, push.magnitude and
any others; each combination of the others is a setting (the hand off or on, a trigger, a
stabilizer's key...). Per wall distance and setting it prints the runs recovered of the grid,
and per gait time the first failure from below: the largest impulse of the grid with every
smaller one recovered (the thesis' "largest recoverable impulse" at the grid's 2 N s spacing;
"<12" when the smallest fails). With the hand off, settings that differ only in the hand's own
keys (controller.hand_*) must agree run for run, and the script says whether they do; they are
then shown once. Standard library only.
"""
import collections
import csv
import sys

DISTANCES = {"[0.0, 0.65, 1.0]": "0step", "[0.0, 0.77, 1.0]": "1step", "[0.0, 0.93, 1.0]": "2step",
             "[0.0, 5.0, 1.0]": "far"}  # sweeps/fig5_6_no_wall.yaml: the wall out of every reach
FIXED = {"case", "wall", "push.start", "push.magnitude"}


def setting_columns(header):
    cols = header[: header.index("outcome")]
    return [c for c in cols if c not in FIXED]


def label(row, cols):
    parts = []
    for c in cols:
        if row.get("hand") == "off" and c.startswith("controller.hand_"):
            continue  # the hand's keys do nothing with the hand off
        parts.append(f"{c.removeprefix('controller.')}={row[c]}")
    return ", ".join(parts) if parts else "-"


def main(path):
    with open(path) as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        header = reader.fieldnames or []
    if not rows:
        sys.exit(f"{path}: no rows")
    cols = setting_columns(header)
    ok = {}
    seen = collections.defaultdict(list)
    settings = []
    for r in rows:
        rec = (r["outcome"] == "completed" and r["fell"] == "false" and
               r["walking.steps_landed"] == r["walking.steps_planned"])
        s = label(r, cols)
        if s not in settings:
            settings.append(s)
        key = (DISTANCES[r["wall"]], s, round(float(r["push.start"]), 3), float(r["push.magnitude"]))
        seen[key].append(rec)
        ok[key] = rec
    repeated = [v for v in seen.values() if len(v) > 1]
    if repeated:
        disagree = sum(1 for v in repeated if len(set(v)) > 1)
        print(f"the hand off under several hand settings: {len(repeated)} runs, {disagree} disagree")
    times = sorted({k[2] for k in ok})
    impulses = sorted({k[3] for k in ok})
    n = len(times) * len(impulses)
    present = [d for d in DISTANCES.values() if any(k[0] == d for k in ok)]
    print("\nrecovered of " + str(n) + " per distance:")
    print("| setting | " + " | ".join(present) + " | all |\n|---|" + "---|" * (len(present) + 1))
    for s in settings:
        counts = [sum(ok.get((d, s, t, i), False) for t in times for i in impulses) for d in present]
        print(f"| {s} | " + " | ".join(str(c) for c in counts) + f" | {sum(counts)} |")
    for d in present:
        print(f"\n{d}: first failure from below (runs recovered of {len(impulses)})")
        print("| time [s] | " + " | ".join(settings) + " |\n|---|" + "---|" * len(settings))
        for t in times:
            cells = []
            for s in settings:
                first = None
                for i in impulses:
                    if not ok.get((d, s, t, i), False):
                        break
                    first = i
                cells.append(f"<{impulses[0]:.0f}" if first is None else f"{first:.0f}")
                cells[-1] += f" ({sum(ok.get((d, s, t, i), False) for i in impulses)})"
            print(f"| {t:.1f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
