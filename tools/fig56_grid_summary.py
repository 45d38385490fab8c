#!/usr/bin/env python3
"""The table of sweeps/fig5_6_grid.yaml's results (docs/hand.md sec. 14).

    build/bin/pushsim sweep sweeps/fig5_6_grid.yaml --out DIR --jobs 2
    tools/fig56_grid_summary.py DIR/results.csv

A run is recovered when it completed, did not fall and landed every planned step (as maxpush
judges a walk). Per wall distance and hand setting it prints the runs recovered of the grid,
and per gait time the first failure from below: the largest impulse of the grid with every
smaller one recovered (the thesis' "largest recoverable impulse" at the grid's 2 N s spacing;
"<12" when the smallest fails). The hand off appears twice in the grid, once per trigger
setting; the two must agree, and the script says whether they do. Standard library only.
"""
import collections
import csv
import sys

DISTANCES = {"[0.0, 0.65, 1.0]": "0step", "[0.0, 0.77, 1.0]": "1step", "[0.0, 0.93, 1.0]": "2step"}


def setting(row):
    if row["hand"] == "off":
        return "no_hand"
    return "tip" if float(row["controller.hand_tip_rate"]) > 0 else "hand"


def main(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    ok = {}
    off_pairs = collections.defaultdict(list)
    for r in rows:
        rec = (r["outcome"] == "completed" and r["fell"] == "false" and
               r["walking.steps_landed"] == r["walking.steps_planned"])
        key = (DISTANCES[r["wall"]], setting(r), round(float(r["push.start"]), 3), float(r["push.magnitude"]))
        if key[1] == "no_hand":
            off_pairs[key].append(rec)
        ok[key] = rec
    disagree = sum(1 for v in off_pairs.values() if len(set(v)) > 1)
    print(f"hand off twice: {len(off_pairs)} pairs, {disagree} disagree")
    settings = ["no_hand", "hand", "tip"]
    times = sorted({k[2] for k in ok})
    impulses = sorted({k[3] for k in ok})
    for d in DISTANCES.values():
        counts = {s: sum(ok.get((d, s, t, i), False) for t in times for i in impulses) for s in settings}
        n = len(times) * len(impulses)
        print(f"\n{d}: recovered of {n}: " + ", ".join(f"{s} {counts[s]}" for s in settings))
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
