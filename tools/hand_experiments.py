#!/usr/bin/env python3
"""The closed-loop hand experiments of docs/hand.md sec. 10, run with the built pushsim.

    tools/hand_experiments.py --out /tmp/hand [--only fig56] [--offsets -0.4,0,0.4]
        [--distances 0step] [--variant NAME=KEY:VALUE;KEY:VALUE ...] [--walks "in place,0.5 m/s"]

Experiments:
  fig56   thesis Fig. 5.6: the largest impulse towards the wall at nine times around the double
          support after the fourth step, for the three wall distances of
          scenarios/wall_recovery_{0,1,2}step.yaml, with the hand on and off (54 maxpush
          searches; about 18 min on 2 cores). Writes fig56.csv, one PNG per distance
          (fig56_{0,1,2}step.png) and a markdown table with the mean gain of the hand.
          --variant compares hand settings side by side; --distances picks scenarios.
  fig57   thesis Fig. 5.7: scenarios/hand_recovery_10Ns.yaml, a 10 N s push caught with the
          hand; fig57.png plots the push, the hand's desired and measured force, the ZMP
          reference, the ZMP and the CoM (one run, seconds).
  brace   a 2025 study's terms (bracing against walls while walking): the largest force of a
          0.2 s chest push towards the wall from three directions (y, x+y, -x+y), at four times
          of a stride, walking in place, at 0.3 and at 0.5 m/s beside the wall
          (scenarios/wall_recovery_walking.yaml's wall and timing) and in place beside a wall
          at 30 degrees (scenarios/wall_recovery_angled.yaml); no hand, the hand deciding on
          all of the slack (hand_slack_axis: any) and on its part along the wall's normal
          (wall). 144 maxpush searches, about 30 min on 2 cores. Writes brace.csv and a table.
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
add_offsets, use_offsets = walking_experiments.offsets_option(
    OFFSETS, "comma-separated times from the double support's start [s] (default: nine from -0.4 to +0.4)")


def without_push(text, hand, keys=()):
    """The scenario with its pushes section removed, hand_contact set (maxpush pushes) and the
    controller keys `keys` ("key: value" strings) appended."""
    start, end = text.index("\npushes:"), text.index("\ncontroller:")
    text = text[:start] + text[end:]
    text = text.replace("hand_contact: on", f"hand_contact: {hand}").replace("../assets/", str(ROOT / "assets") + "/")
    return text.rstrip("\n") + "\n" + "".join(f"  {k}\n" for k in keys)


def maxpush(path, start, out_csv, direction="y", duration=0.1):
    out_csv.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([str(PUSHSIM), "maxpush", str(path), "--dir", direction, "--duration", str(duration),
                    "--start", f"{start:.3f}", "--settle", "2",
                    "--max-impulse", "50", "--tolerance", "1", "--scan", "4", "--out", str(out_csv), "-q"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out_csv) as f:
        return float(next(csv.DictReader(f))["impulse_recovered"])


def write_atomic(path, text):
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def fig56(out):
    # the columns: no hand, then each hand variant (the defaults are "hand")
    columns = ["no_hand"] + list(VARIANTS)
    paths = {}
    for d in DISTANCES:
        text = (ROOT / "scenarios" / f"wall_recovery_{d}.yaml").read_text()
        paths[d, "no_hand"] = out / "scenarios" / f"{d}_no_hand.yaml"
        paths[d, "no_hand"].parent.mkdir(parents=True, exist_ok=True)
        paths[d, "no_hand"].write_text(without_push(text, "off"))
        for name, keys in VARIANTS.items():
            paths[d, name] = out / "scenarios" / f"{d}_{name}.yaml"
            paths[d, name].write_text(without_push(text, "on", keys))
    results = out / "fig56.csv"
    rows = []
    for d in DISTANCES:
        for o in OFFSETS:
            row = {"distance": d, "offset": o}
            for c in columns:
                row[c] = maxpush(paths[d, c], T_DS + o, out / "runs" / f"{d}_{c}_{o}.csv")
            rows.append(row)
            print(f"  {d}, offset {o:+.1f} s: " + ", ".join(f"{c} {row[c]:.1f}" for c in columns) + " N s",
                  file=sys.stderr)
            write_atomic(results, "distance,offset," + ",".join(columns) + "\n" + "".join(
                f"{r['distance']},{r['offset']}," + ",".join(str(r[c]) for c in columns) + "\n" for r in rows))
    print("### Largest impulse towards the wall [N s], " + " / ".join(columns) + "\n")
    print("| time from the double support [s] | " + " | ".join(DISTANCES) + " |\n|---|" + "---|" * len(DISTANCES))
    for o in OFFSETS:
        cells = []
        for d in DISTANCES:
            r = next(r for r in rows if r["offset"] == o and r["distance"] == d)
            cells.append(" / ".join(f"{r[c]:.1f}" for c in columns))
        print(f"| {o:+.1f} | " + " | ".join(cells) + " |")
    print()
    for d in DISTANCES:
        mine = [r for r in rows if r["distance"] == d]
        mean = {c: sum(r[c] for r in mine) / len(mine) for c in columns}
        print(f"- {d}: mean " + ", ".join(
            f"{c} {mean[c]:.1f} N s" + (f" ({100 * (mean[c] / mean['no_hand'] - 1):+.0f} %)" if c != "no_hand" else "")
            for c in columns))
        per = out / f"fig56_{d}.csv"
        write_atomic(per, "offset," + ",".join(columns) + "\n" + "".join(
            f"{r['offset']}," + ",".join(str(r[c]) for c in columns) + "\n" for r in mine))
        subprocess.run([str(PUSHSIM), "plot", str(per), "--x", "offset", "--y", ",".join(columns),
                        "--out", str(out / f"fig56_{d}.png"), "--height", "360",
                        "--title", f"{d} recovery: largest impulse towards the wall vs time from the double support [N s]"],
                       check=True, stdout=subprocess.DEVNULL)
    print()


def fig57(out):
    """Thesis Fig. 5.7: scenarios/hand_recovery_10Ns.yaml run with its log; the push and the
    hand's desired and measured force (world axes), then the ZMP reference, the ZMP and the CoM
    across the wall (y)."""
    scenario = ROOT / "scenarios" / "hand_recovery_10Ns.yaml"
    run = out / "fig57"
    subprocess.run([str(PUSHSIM), "run", str(scenario), "--out", str(run)], check=True, stdout=subprocess.DEVNULL)
    forces = ",".join(["push_fy"] + [f"ctl_hand_force_{a}" for a in "xyz"] + [f"ctl_hand_force_ref_{a}" for a in "xyz"])
    subprocess.run([str(PUSHSIM), "plot", str(run / "log.csv"), "--y", forces, "--y", "ctl_zmp_ref_y,zmp_y,com_y",
                    "--from", "5.5", "--to", "9.5", "--out", str(out / "fig57.png"),
                    "--title", "10 N s towards the wall, caught with the hand: forces [N] (world axes), then y [m]"],
                   check=True, stdout=subprocess.DEVNULL)
    print(f"fig57: {out / 'fig57.png'}, the run in {run}")


# brace: the walks (name -> the scenario and the gait lines that replace its gait's pattern and
# length), the push directions, the push times (the stride of the 7th and 8th steps: their
# single supports begin at 4.5 and 5.0 s, the left foot swinging in the first) and the hand
BRACE_WALKS = {
    "in place": ("wall_recovery_walking", ["pattern: in_place", "steps: 14"]),
    "0.3 m/s": ("wall_recovery_walking", ["pattern: forward", "distance: 2.1", "step_length: 0.15"]),
    "0.5 m/s": ("wall_recovery_walking", None),
    "30 deg wall in place": ("wall_recovery_angled", None),
}
BRACE_DIRS = ["y", "x+y", "-x+y"]
BRACE_TIMES = [4.5, 4.75, 5.0, 5.25]
BRACE_PUSH = 0.2  # [s]
BRACE_VARIANTS = {"no_hand": ("off", "any"), "hand_any": ("on", "any"), "hand_wall": ("on", "wall")}


def brace_scenario(name, gait_lines, hand, axis):
    text = (ROOT / "scenarios" / f"{name}.yaml").read_text()
    text = without_push(text, hand)
    lines = text.split("\n")
    if gait_lines is not None:
        # the gait's pattern and length keys replaced, its timing kept
        keep = ("single_support", "double_support", "start", "wall_clearance")
        g = lines.index("gait:")
        end = next(i for i in range(g + 1, len(lines)) if lines[i] and not lines[i].startswith(" "))
        body = [l for l in lines[g + 1:end] if l.strip().split(":")[0] in keep]
        lines = lines[:g + 1] + [f"  {l}" for l in gait_lines] + body + lines[end:]
    text = "\n".join(l for l in lines if not l.strip().startswith("hand_slack_axis:"))
    return text.rstrip("\n") + f"\n  hand_slack_axis: {axis}\n"


def brace(out):
    paths = {}
    for walk, (name, gait) in BRACE_WALKS.items():
        for v, (hand, axis) in BRACE_VARIANTS.items():
            path = out / "scenarios" / f"brace_{walk.replace(' ', '_').replace('/', '')}_{v}.yaml"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(brace_scenario(name, gait, hand, axis))
            paths[walk, v] = path
    results = out / "brace.csv"
    rows = []
    for walk in BRACE_WALKS:
        for d in BRACE_DIRS:
            for t in BRACE_TIMES:
                row = {"walk": walk, "direction": d, "start": t}
                for v in BRACE_VARIANTS:
                    tag = f"{walk}_{v}_{d}_{t}".replace(" ", "_").replace("/", "")
                    row[v] = maxpush(paths[walk, v], t, out / "runs" / f"{tag}.csv", direction=d, duration=BRACE_PUSH)
                rows.append(row)
                print(f"  {walk}, {d}, {t:.2f} s: " + ", ".join(f"{v} {row[v] / BRACE_PUSH:.0f} N" for v in BRACE_VARIANTS),
                      file=sys.stderr)
                write_atomic(results, "walk,direction,start," + ",".join(BRACE_VARIANTS) + "\n" + "".join(
                    f"{r['walk']},{r['direction']},{r['start']}," + ",".join(str(r[v]) for v in BRACE_VARIANTS) + "\n"
                    for r in rows))
    print(f"### Largest force of a {BRACE_PUSH} s push [N]: mean (least) over the push times, "
          + " / ".join(BRACE_VARIANTS) + "\n")
    print("| walk | " + " | ".join(BRACE_DIRS) + " |\n|---|" + "---|" * len(BRACE_DIRS))
    for walk in BRACE_WALKS:
        cells = []
        for d in BRACE_DIRS:
            mine = [r for r in rows if r["walk"] == walk and r["direction"] == d]
            cells.append(" / ".join(f"{sum(r[v] for r in mine) / len(mine) / BRACE_PUSH:.0f} "
                                    f"({min(r[v] for r in mine) / BRACE_PUSH:.0f})" for v in BRACE_VARIANTS))
        print(f"| {walk} | " + " | ".join(cells) + " |")
    print()


# the hand's variants: name -> controller keys added to the scenario ("hand": its defaults)
VARIANTS = {"hand": []}


def add_arguments(parser):
    add_offsets(parser)
    parser.add_argument("--distances", help="comma-separated subset of " + ",".join(DISTANCES))
    parser.add_argument("--walks", help="brace: comma-separated subset of " + ",".join(BRACE_WALKS))
    parser.add_argument("--variant", action="append", metavar="NAME=KEY:VALUE[;KEY:VALUE]",
                        help="a hand variant with these controller keys (repeatable; replaces the "
                             "default 'hand'), e.g. plan=hand_slack_from:plan")


def use_arguments(args):
    use_offsets(args)
    if args.distances:
        DISTANCES[:] = args.distances.split(",")
    if args.walks:
        for w in list(BRACE_WALKS):
            if w not in args.walks.split(","):
                del BRACE_WALKS[w]
    if args.variant:
        VARIANTS.clear()
        for v in args.variant:
            name, _, keys = v.partition("=")
            VARIANTS[name] = [k.replace(":", ": ", 1) for k in keys.split(";") if k]


EXPERIMENTS = {"fig56": fig56, "fig57": fig57, "brace": brace}


if __name__ == "__main__":
    walking_experiments.main(__doc__, EXPERIMENTS, add_arguments, use_arguments)
