#!/usr/bin/env python3
"""The closed-loop hand experiments of docs/hand.md sec. 10, run with the built pushsim.

    tools/hand_experiments.py --out /tmp/hand [--only fig56] [--offsets -0.4,0,0.4]

Experiments:
  fig56   thesis Fig. 5.6: the largest impulse towards the wall at nine times around the double
          support after the fourth step, for the three wall distances of
          scenarios/wall_recovery_{0,1,2}step.yaml, with the hand on and off (54 maxpush
          searches; about 45 min on 2 cores). Writes fig56.csv, one PNG per distance
          (fig56_{0,1,2}step.png) and a markdown table with the mean gain of the hand.
Standard library only; each maxpush search runs its trials on all cores. PUSHSIM_BIN picks the
binary (default build/bin/pushsim).
"""
import csv
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import walking_experiments  # noqa: E402
from walking_experiments import PUSHSIM, ROOT  # noqa: E402

# the double support after the fourth step (step 3, the right foot) of the scenarios' gait
# (start 0.5, initial double support 1.0, 1.0 s single and 0.1 s double supports): [5.8, 5.9) s
T_DS = 0.5 + 1.0 + 3 * 1.1 + 1.0
OFFSETS = [-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4]
DISTANCES = ["0step", "1step", "2step"]


def without_push(text, hand):
    """The scenario with its pushes section removed and hand_contact set (maxpush pushes)."""
    start, end = text.index("\npushes:"), text.index("\ncontroller:")
    text = text[:start] + text[end:]
    return text.replace("hand_contact: on", f"hand_contact: {hand}").replace(
        "../assets/", str(ROOT / "assets") + "/")


def maxpush(path, start, out_csv):
    out_csv.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([str(PUSHSIM), "maxpush", str(path), "--dir", "y", "--start", f"{start:.3f}", "--settle", "2",
                    "--max-impulse", "50", "--tolerance", "1", "--scan", "4", "--out", str(out_csv), "-q"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out_csv) as f:
        return float(next(csv.DictReader(f))["impulse_recovered"])


def fig56(out):
    paths = {}
    for d in DISTANCES:
        text = (ROOT / "scenarios" / f"wall_recovery_{d}.yaml").read_text()
        for hand in ("on", "off"):
            p = out / "scenarios" / f"{d}_{hand}.yaml"
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(without_push(text, hand))
            paths[d, hand] = p
    results = out / "fig56.csv"
    rows = []
    for d in DISTANCES:
        for o in OFFSETS:
            row = {"distance": d, "offset": o}
            for hand in ("off", "on"):
                row[hand] = maxpush(paths[d, hand], T_DS + o, out / "runs" / f"{d}_{hand}_{o}.csv")
            rows.append(row)
            print(f"  {d}, offset {o:+.1f} s: no hand {row['off']:.1f}, hand {row['on']:.1f} N s", file=sys.stderr)
            tmp = results.with_suffix(".csv.tmp")
            with open(tmp, "w") as f:
                f.write("distance,offset,no_hand,hand\n")
                for r in rows:
                    f.write(f"{r['distance']},{r['offset']},{r['off']},{r['on']}\n")
            tmp.replace(results)
    print("### Largest impulse towards the wall [N s], no hand / hand\n")
    print("| time from the double support [s] | " + " | ".join(DISTANCES) + " |\n|---|" + "---|" * len(DISTANCES))
    for o in OFFSETS:
        cells = []
        for d in DISTANCES:
            r = next(r for r in rows if r["offset"] == o and r["distance"] == d)
            cells.append(f"{r['off']:.1f} / {r['on']:.1f}")
        print(f"| {o:+.1f} | " + " | ".join(cells) + " |")
    print()
    for d in DISTANCES:
        mine = [r for r in rows if r["distance"] == d]
        off = sum(r["off"] for r in mine) / len(mine)
        on = sum(r["on"] for r in mine) / len(mine)
        print(f"- {d}: mean no hand {off:.1f} N s, hand {on:.1f} N s, gain {100 * (on / off - 1):+.0f} %")
        per = out / f"fig56_{d}.csv"
        with open(per, "w") as f:
            f.write("offset,no_hand,hand\n")
            for r in mine:
                f.write(f"{r['offset']},{r['off']},{r['on']}\n")
        subprocess.run([str(PUSHSIM), "plot", str(per), "--x", "offset", "--y", "no_hand,hand",
                        "--out", str(out / f"fig56_{d}.png"), "--height", "360",
                        "--title", f"{d} recovery: largest impulse towards the wall vs time from the double support [N s]"],
                       check=True, stdout=subprocess.DEVNULL)
    print()


EXPERIMENTS = {"fig56": fig56}


if __name__ == "__main__":
    add, use = walking_experiments.offsets_option(
        OFFSETS, "comma-separated times from the double support's start [s] (default: nine from -0.4 to +0.4)")
    walking_experiments.main(__doc__, EXPERIMENTS, add, use)
