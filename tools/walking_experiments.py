#!/usr/bin/env python3
"""The experiments of docs/walking.md, run with the built pushsim.

Each experiment writes scenario variants into OUT/scenarios, runs `pushsim run` (or
`maxpush`, `gains`, `plot`) on them, and prints a Markdown table of summary.json's
`walking` figures; the PNG figures go to OUT/. Standard library only.

    tools/walking_experiments.py --out /tmp/walking [--only timing,table41,...]

Experiments: timing (60 s walks in place: the thesis timings, the fastest), step (the longest
forward step), table41 (thesis Table 4.1: weight shifts without contact switching, 1/3/5
poses), fig45 (desired vs measured CoP walking forward), gains (Frobenius distances between
the gain sets), pushes (thesis Fig. 5.6 layout: the largest impulse while walking in place),
blend (direct against via-PD blending of the gain sets).
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# PUSHSIM_BIN: a copy of the binary, so that a long sweep survives a rebuild of build/
PUSHSIM = pathlib.Path(os.environ.get("PUSHSIM_BIN", ROOT / "build" / "bin" / "pushsim"))
URDF = ROOT / "assets" / "humanoid" / "humanoid.urdf"


def scenario_yaml(gait, duration, controller=None, wall=True, pushes=""):
    lines = [
        "robot:",
        f"  urdf: {URDF}",
        "  posture: stand_centered",
        "world:",
        "  wall:",
    ]
    lines += ["    position: [0.0, 0.65, 1.0]", "    size: [40.0, 0.1, 2.0]"] if wall else ["    enabled: false"]
    lines += [f"duration: {duration}", "gait:"]
    lines += [f"  {k}: {v}" for k, v in gait.items()]
    lines += ["controller:", "  type: walking_lqr"]
    lines += [f"  {k}: {v}" for k, v in (controller or {}).items()]
    return "\n".join(lines) + "\n" + pushes


def walk_duration(gait, steps, settle=1.0):
    g = {"start": 1.0, "initial_double_support": 1.0, "final_double_support": 1.0}
    g.update(gait)
    return g["start"] + g["initial_double_support"] + steps * (g["single_support"] + g["double_support"]) + \
        g["final_double_support"] + settle


def run(out, name, yaml_text, log=False):
    """Runs one scenario; returns its summary.json."""
    folder = out / "runs" / name
    folder.mkdir(parents=True, exist_ok=True)
    path = out / "scenarios" / f"{name}.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    if not log:
        yaml_text += "output:\n  log: false\n"
    path.write_text(yaml_text)
    subprocess.run([str(PUSHSIM), "run", str(path), "--out", str(folder), "-q"], check=True)
    return json.loads((folder / "summary.json").read_text())


def parallel(jobs):
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        return list(pool.map(lambda j: j(), jobs))


def mm(x):
    return f"{1000.0 * x:.1f}"


def walking_row(label, s):
    w = s["walking"]
    if s["fell"]:
        return (f"| {label} | {w['steps_landed']}/{w['steps_planned']} | yes, at {s['fall_time']:.2f} s "
                f"({s['fall_reason']}) | - | - | - | - | {s['real_time_factor']:.1f}x |")
    return (f"| {label} | {w['steps_landed']}/{w['steps_planned']} | {'yes' if s['fell'] else 'no'} | "
            f"{mm(w['zmp_rmse'])} | {mm(w['max_landing_error'])} | {mm(w['com_rmse_x'])} / {mm(w['com_rmse_y'])} | "
            f"{w['max_torque_jump_at_switch']:.0f} | {s['real_time_factor']:.1f}x |")


HEADER = ("| walk | steps landed | fell | ZMP RMSE [mm] | max landing error [mm] | CoM RMSE x / y [mm] | "
          "max torque jump at a contact change [N m] | real time |\n|---|---|---|---|---|---|---|---|")


def timing(out):
    """60 s of walking in place at several timings."""
    timings = [(1.0, 0.1), (1.5, 1.8), (0.8, 0.1), (0.6, 0.1), (0.5, 0.1), (0.4, 0.1), (0.3, 0.1), (0.25, 0.1),
               (0.2, 0.1), (0.3, 0.05)]
    jobs = []
    for ss, ds in timings:
        g = {"pattern": "in_place", "single_support": ss, "double_support": ds, "start": 0.5}
        steps = int(60.0 // (ss + ds))
        g["steps"] = steps
        name = f"timing_{ss}_{ds}"
        jobs.append(lambda name=name, g=g, steps=steps: (name, run(out, name, scenario_yaml(g, walk_duration(g, steps)))))
    print("### 60 s walking in place\n\n" + HEADER.replace("| walk |", "| single / double support [s] |"))
    for (name, s), (ss, ds) in zip(parallel(jobs), timings):
        print(walking_row(f"{ss} / {ds}", s))
    print()


def step(out):
    """The longest forward step (20 steps, no wall: the walk runs off its end)."""
    lengths = [0.1, 0.125, 0.14, 0.15, 0.175, 0.2]
    jobs = []
    for length in lengths:
        g = {"pattern": "forward", "steps": 20, "step_length": length, "single_support": 1.0,
             "double_support": 0.1, "start": 0.5}
        name = f"step_{length}"
        jobs.append(lambda name=name, g=g: run(out, name, scenario_yaml(g, walk_duration(g, 20), wall=False)))
    print("### Walking forward, 20 steps at 1.0 / 0.1 s\n\n" + HEADER.replace("| walk |", "| step length [m] |"))
    for length, s in zip(lengths, parallel(jobs)):
        print(walking_row(f"{length}", s))
    print()


def table41(out):
    """Thesis Table 4.1: the ZMP side to side, feet down, 1/3/5 linearization poses."""
    cases = []
    for ss, ds in [(4.0, 4.0), (0.5, 2.0)]:
        for poses in [1, 3, 5]:
            cases.append((ss, ds, poses))
    jobs = []
    for ss, ds, poses in cases:
        g = {"pattern": "in_place", "lift": "false", "steps": 4, "single_support": ss, "double_support": ds,
             "initial_double_support": ds, "final_double_support": ds, "start": 0.5}
        name = f"table41_{ss}_{ds}_{poses}"
        jobs.append(lambda name=name, g=g, poses=poses: run(
            out, name, scenario_yaml(g, walk_duration(g, 4), {"poses_per_contact": poses})))
    print("### Thesis Table 4.1 layout: side-to-side ZMP without contact switching (4 shifts)\n")
    print("| SSP / DSP [s] | poses | CoM RMSE x [mm] | CoM RMSE y [mm] | ZMP RMSE [mm] | fell |\n|---|---|---|---|---|---|")
    for (ss, ds, poses), s in zip(cases, parallel(jobs)):
        w = s["walking"]
        if s["fell"]:
            print(f"| {ss} / {ds} | {poses} | - | - | - | yes, at {s['fall_time']:.2f} s |")
        else:
            print(f"| {ss} / {ds} | {poses} | {mm(w['com_rmse_x'])} | {mm(w['com_rmse_y'])} | {mm(w['zmp_rmse'])} | no |")
    print()


def fig45(out):
    """Desired vs measured CoP with the footsteps, walking forward 1.6 m beside the wall."""
    folder = out / "runs" / "walk_forward"
    subprocess.run([str(PUSHSIM), "run", str(ROOT / "scenarios" / "walk_forward.yaml"), "--out", str(folder), "-q"],
                   check=True)
    s = json.loads((folder / "summary.json").read_text())
    print("### Walking forward 1.6 m (scenarios/walk_forward.yaml)\n\n" + HEADER)
    print(walking_row("walk_forward", s) + "\n")
    subprocess.run([str(PUSHSIM), "plot", str(folder / "log.csv"), "--out", str(out / "walk_forward_cop.png"),
                    "--footsteps", str(folder / "footsteps.csv"), "--y", "ctl_zmp_ref_x:ctl_zmp_ref_y,zmp_x:zmp_y",
                    "--title", "walk_forward.yaml: desired and measured CoP (ZMP) on the ground, with the footsteps",
                    "--height", "520", "--width", "1400", "--from", "0.5", "--to", "19.5"], check=True)
    subprocess.run([str(PUSHSIM), "plot", str(folder / "log.csv"), "--out", str(out / "walk_forward_cop_time.png"),
                    "--y", "ctl_zmp_ref_x,zmp_x,com_x", "--y", "ctl_zmp_ref_y,zmp_y,com_y",
                    "--title", "walk_forward.yaml: ZMP reference, measured ZMP and CoM against time [m]",
                    "--from", "0.5", "--to", "19.5"], check=True)


def gains(out):
    """Frobenius distances between the gain sets (thesis Fig. 4.3 layout), 3 poses."""
    path = out / "scenarios" / "gains.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    g = {"pattern": "in_place", "steps": 2, "single_support": 1.0, "double_support": 0.1}
    path.write_text(scenario_yaml(g, 5.0, {"poses_per_contact": 3}))
    folder = out / "gains"
    subprocess.run([str(PUSHSIM), "gains", str(path), "--out", str(folder)], check=True)


def pushes(out, offsets=None):
    """The largest chest impulse (0.1 s) while walking in place, at gait times around the double
    support after the fourth step (right foot lands), towards the wall (+y) and away (-y)."""
    offsets = offsets or [-0.4, -0.3, -0.2, -0.1, 0.0, 0.05, 0.1, 0.2, 0.3, 0.4]
    g = {"pattern": "in_place", "steps": 8, "single_support": 1.0, "double_support": 0.1, "start": 0.5}
    t_ds = 0.5 + 1.0 + 3 * 1.1 + 1.0  # the touchdown of step 3 (right foot): double support [5.8, 5.9)
    path = out / "scenarios" / "pushes.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(scenario_yaml(g, walk_duration(g, 8)))
    rows = []
    for o in offsets:
        row = {"offset": o}
        for d, key in [("y", "towards_wall"), ("-y", "away_from_wall")]:
            csv_path = out / "runs" / f"pushes_{o}_{key}.csv"
            csv_path.parent.mkdir(parents=True, exist_ok=True)
            subprocess.run([str(PUSHSIM), "maxpush", str(path), "--dir", d, "--start", str(t_ds + o), "--settle", "2.0",
                            "--max-impulse", "40", "--tolerance", "0.5", "--out", str(csv_path), "-q"], check=True)
            with open(csv_path) as f:
                row[key] = float(next(csv.DictReader(f))["impulse_recovered"])
        rows.append(row)
        print(f"  offset {o:+.2f} s: towards the wall {row['towards_wall']:.2f} N s, away {row['away_from_wall']:.2f} N s",
              file=sys.stderr)
    results = out / "pushes_while_walking.csv"
    with open(results, "w") as f:
        f.write("offset,towards_wall,away_from_wall\n")
        for r in rows:
            f.write(f"{r['offset']},{r['towards_wall']},{r['away_from_wall']}\n")
    print("### Largest recoverable chest impulse (0.1 s) walking in place, no stepping adjustment\n")
    print("| time from the double support's start [s] | towards the wall [N s] | away from the wall [N s] |\n|---|---|---|")
    for r in rows:
        print(f"| {r['offset']:+.2f} | {r['towards_wall']:.2f} | {r['away_from_wall']:.2f} |")
    print()
    subprocess.run([str(PUSHSIM), "plot", str(results), "--x", "offset", "--y", "towards_wall,away_from_wall",
                    "--out", str(out / "pushes_while_walking.png"), "--height", "420",
                    "--title", "Largest impulse recovered while walking in place vs time from double support [N s]"],
                   check=True)


def blend(out):
    """Gain-set blending at contact changes: direct against via the joint PD, several times."""
    cases = [("direct", 0.001), ("direct", 0.005), ("direct", 0.01), ("direct", 0.02), ("direct", 0.05),
             ("via_pd", 0.005), ("via_pd", 0.01), ("via_pd", 0.02), ("via_pd", 0.05), ("via_pd", 0.1)]
    g = {"pattern": "in_place", "steps": 10, "single_support": 1.0, "double_support": 0.1, "start": 0.5}
    jobs = []
    for kind, t in cases:
        name = f"blend_{kind}_{t}"
        jobs.append(lambda name=name, kind=kind, t=t: run(
            out, name, scenario_yaml(g, walk_duration(g, 10), {"gain_blend": kind, "blend_time": t})))
    print("### Blending the gain sets at contact changes (10 steps in place, 1.0 / 0.1 s)\n\n" +
          HEADER.replace("| walk |", "| blend, time [s] |"))
    for (kind, t), s in zip(cases, parallel(jobs)):
        print(walking_row(f"{kind}, {t}", s))
    print()


EXPERIMENTS = {"timing": timing, "step": step, "table41": table41, "fig45": fig45, "gains": gains, "pushes": pushes,
               "blend": blend}


def offsets_option(offsets, help_text):
    """An --offsets option that overwrites the list `offsets` in place: the (add_arguments,
    use_arguments) pair that main() takes."""
    def add(parser):
        parser.add_argument("--offsets", help=help_text)

    def use(args):
        if args.offsets:
            offsets[:] = [float(x) for x in args.offsets.split(",")]
    return add, use


def main(doc=__doc__, experiments=None, add_arguments=None, use_arguments=None, default=None):
    """Runs the experiments named by --only (default: `default`, else all) into --out; the other
    experiment tools call it with their own experiments (and extra arguments)."""
    experiments = experiments or EXPERIMENTS
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, type=pathlib.Path)
    parser.add_argument("--only", default=",".join(default or experiments), help="comma-separated experiments")
    if add_arguments:
        add_arguments(parser)
    args = parser.parse_args()
    if use_arguments:
        use_arguments(args)
    if not PUSHSIM.exists():
        sys.exit(f"{PUSHSIM} not found: build first (scripts/setup-build.sh)")
    args.out.mkdir(parents=True, exist_ok=True)
    for name in args.only.split(","):
        if name not in experiments:
            sys.exit(f"unknown experiment '{name}' (known: {', '.join(experiments)})")
        experiments[name](args.out)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
