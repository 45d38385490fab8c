#!/usr/bin/env python3
"""The experiments of docs/mpc.md, run with the built pushsim: the walking controller's two
planners (the ZMP preview on fixed footsteps, the footstep MPC) under its two stabilizers (the
LQR gain library, the whole-body ID-QP), side by side on the same walks and pushes.

    tools/mpc_experiments.py --out /tmp/mpc [--only walk,directions,phases,sweep,standing,bounds]

Experiments:
  walk        ten steps in place, undisturbed: tracking and speed of the four variants
  directions  the largest chest impulse (0.1 s) 40 % into the third left single support, in
              +x, -x, +y, -y, for the four variants (no wall, so that nothing but the feet
              holds the robot)
  phases      the same impulse at nine times around the double support after the fourth step
              (thesis Fig. 5.6's layout), forward and sideways, preview against MPC (both on
              the ID-QP) and the LQR preview walk for reference
  standing    from standing: the ankle-only LQR (lqr_momentum) against the walking controller
              with the MPC, which may step
  sweep       nine times around the double support in the eight ground-plane directions,
              fixed footsteps against the MPC (both on the ID-QP): 144 maxpush runs, 95 min
              on 2 cores shared with other work (not part of the default set)
  timing      the phases' pushes on the MPC + ID-QP walk with the gait's fixed step timing
              against mpc_step_timing adapt (the next step's swing quickened to a push)
  bounds      the capture-point bounds for 0, 1 and 2 steps beside what `directions` measured
Standard library only; each maxpush bisection runs its trials on all cores.
"""
import csv
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import walking_experiments  # noqa: E402
from walking_experiments import PUSHSIM, URDF, mm, parallel, run, scenario_yaml, walk_duration  # noqa: E402

VARIANTS = {
    "preview+lqr": {"planner": "preview", "stabilizer": "lqr"},
    "mpc+lqr": {"planner": "mpc", "stabilizer": "lqr"},
    "preview+id_qp": {"planner": "preview", "stabilizer": "id_qp"},
    "mpc+id_qp": {"planner": "mpc", "stabilizer": "id_qp"},
}
# the timing experiment's second walk: the MPC + ID-QP with the next step's timing adapted
TIMING_VARIANTS = {"mpc+id_qp": VARIANTS["mpc+id_qp"],
                   "mpc+id_qp+timing": {**VARIANTS["mpc+id_qp"], "mpc_step_timing": "adapt"}}
GAIT = {"pattern": "in_place", "steps": 8, "single_support": 1.0, "double_support": 0.1, "start": 0.5}
# 40 % into the third left single support (the right foot's third swing, [7.0, 8.0] s)
T_PUSH = 0.5 + 1.0 + 5 * 1.1 + 0.4
# the double support after the fourth step (step 3, the right foot): [5.8, 5.9) s
T_DS = 0.5 + 1.0 + 3 * 1.1 + 1.0


def maxpush(path, direction, start, out_csv, settle=3.0, scan=0, tolerance=0.5):
    out_csv.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([str(PUSHSIM), "maxpush", str(path), "--dir", direction, "--start", str(start),
                    "--settle", str(settle), "--max-impulse", "50", "--tolerance", str(tolerance),
                    "--scan", str(scan), "--out", str(out_csv), "-q"],
                   check=True)
    with open(out_csv) as f:
        return float(next(csv.DictReader(f))["impulse_recovered"])


def write(out, name, text):
    path = out / "scenarios" / f"{name}.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def walk(out):
    g = dict(GAIT, steps=10)
    names = list(VARIANTS)
    jobs = [lambda v=v: run(out, f"walk_{v}", scenario_yaml(g, walk_duration(g, 10), VARIANTS[v])) for v in names]
    print("### Ten steps in place, undisturbed (1.0 / 0.1 s)\n")
    print("| variant | steps landed | fell | ZMP RMSE [mm] | max landing error [mm] | max MPC slack [mm] | "
          "real time |\n|---|---|---|---|---|---|---|")
    for v, s in zip(names, parallel(jobs)):
        w = s["walking"]
        slack = mm(w["mpc"]["max_slack"]) if "mpc" in w else "-"
        print(f"| {v} | {w['steps_landed']}/{w['steps_planned']} | {'yes' if s['fell'] else 'no'} | "
              f"{mm(w['zmp_rmse'])} | {mm(w['max_landing_error'])} | {slack} | {s['real_time_factor']:.1f}x |")
    print()


def directions(out):
    dirs = ["x", "-x", "y", "-y"]
    print("### Largest chest impulse 40 % into the third left single support [N s]\n")
    print("| variant | " + " | ".join(dirs) + " |\n|---|" + "---|" * len(dirs))
    for v, params in VARIANTS.items():
        path = write(out, f"directions_{v}", scenario_yaml(GAIT, walk_duration(GAIT, 8), params, wall=False))
        row = [maxpush(path, d, T_PUSH, out / "runs" / f"directions_{v}_{d}.csv") for d in dirs]
        print(f"| {v} | " + " | ".join(f"{x:.1f}" for x in row) + " |")
        sys.stdout.flush()
    print()


OFFSETS = [-0.4, -0.3, -0.2, -0.1, 0.0, 0.05, 0.1, 0.2, 0.3, 0.4]


def pushes_by_phase(out, name, prefix, variants, heading, plot_title):
    """The largest chest impulse forward (+x) and sideways (-y) at OFFSETS around the double
    support after the fourth step, per variant (name -> controller keys): NAME.csv, a table on
    stdout with the means, and NAME_forward.png, NAME_sideways.png; the scenarios and the runs'
    CSVs are named PREFIX_VARIANT..."""
    rows = []
    for o in OFFSETS:
        row = {"offset": o}
        for v, params in variants.items():
            path = write(out, f"{prefix}_{v}", scenario_yaml(GAIT, walk_duration(GAIT, 8), params, wall=False))
            for d, key in [("x", "forward"), ("-y", "sideways")]:
                row[f"{v}_{key}"] = maxpush(path, d, T_DS + o, out / "runs" / f"{prefix}_{v}_{o}_{d}.csv", settle=2.0)
        rows.append(row)
        print("  offset %+.2f s: " % o + ", ".join(f"{k} {x:.1f}" for k, x in row.items() if k != "offset"),
              file=sys.stderr)
    keys = [k for k in rows[0] if k != "offset"]
    results = out / f"{name}.csv"
    with open(results, "w") as f:
        f.write("offset," + ",".join(keys) + "\n")
        for r in rows:
            f.write(f"{r['offset']}," + ",".join(str(r[k]) for k in keys) + "\n")
    print(f"### {heading} [N s]\n")
    print("| time from the double support's start [s] | " + " | ".join(keys) + " |\n|---|" + "---|" * len(keys))
    for r in rows:
        print(f"| {r['offset']:+.2f} | " + " | ".join(f"{r[k]:.1f}" for k in keys) + " |")
    mean = {k: sum(r[k] for r in rows) / len(rows) for k in keys}
    print("| **mean** | " + " | ".join(f"{mean[k]:.1f}" for k in keys) + " |\n")
    for key in ["forward", "sideways"]:
        cols = ",".join(f"{v}_{key}" for v in variants)
        subprocess.run([str(PUSHSIM), "plot", str(results), "--x", "offset", "--y", cols,
                        "--out", str(out / f"{name}_{key}.png"), "--height", "420",
                        "--title", plot_title.format(key=key)], check=True)


def phases(out):
    pushes_by_phase(out, "mpc_pushes_by_phase", "phases", {v: VARIANTS[v] for v in ["preview+lqr", "preview+id_qp", "mpc+id_qp"]},
                    "Largest chest impulse around the double support after the fourth step",
                    "Largest impulse ({key}) vs time from the double support [N s]")


def timing(out):
    pushes_by_phase(out, "mpc_step_timing", "timing", TIMING_VARIANTS, "Largest chest impulse, fixed step timing against adapted",
                    "Largest impulse ({key}), fixed vs adapted step timing [N s]")


def sweep(out):
    """The largest impulse at nine times around the double support after the fourth step in
    the eight directions of the ground plane, fixed footsteps against the footstep MPC (both on
    the ID-QP); one CSV row per time and direction (mpc_sweep.csv) and a PNG per direction."""
    offsets = [-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4]
    dirs = ["x", "x+y", "y", "-x+y", "-x", "-x-y", "-y", "x-y"]
    variants = ["preview+id_qp", "mpc+id_qp"]
    paths = {v: write(out, f"sweep_{v}", scenario_yaml(GAIT, walk_duration(GAIT, 8), VARIANTS[v], wall=False))
             for v in variants}
    results = out / "mpc_sweep.csv"
    rows = []
    for o in offsets:
        for d in dirs:
            row = {"offset": o, "direction": d}
            for v in variants:
                csv_path = out / "runs" / f"sweep_{v}_{o}_{d}.csv"
                row[v] = maxpush(paths[v], d, T_DS + o, csv_path, settle=2.0, scan=4, tolerance=1.0)
            rows.append(row)
            print(f"  offset {o:+.1f} s, {d}: " + ", ".join(f"{v} {row[v]:.1f}" for v in variants), file=sys.stderr)
            with open(results, "w") as f:
                f.write("offset,direction," + ",".join(variants) + "\n")
                for r in rows:
                    f.write(f"{r['offset']},{r['direction']}," + ",".join(str(r[v]) for v in variants) + "\n")
    print("### Largest impulse around the double support after the fourth step, 8 directions [N s]\n")
    print("| time [s] | " + " | ".join(f"{d} fixed / MPC" for d in dirs) + " |\n|---|" + "---|" * len(dirs))
    for o in offsets:
        cells = []
        for d in dirs:
            r = next(r for r in rows if r["offset"] == o and r["direction"] == d)
            cells.append(f"{r['preview+id_qp']:.1f} / {r['mpc+id_qp']:.1f}")
        print(f"| {o:+.1f} | " + " | ".join(cells) + " |")
    print()
    for d in dirs:
        per_dir = out / f"mpc_sweep_{d}.csv"
        with open(per_dir, "w") as f:
            f.write("offset," + ",".join(variants) + "\n")
            for r in rows:
                if r["direction"] == d:
                    f.write(f"{r['offset']}," + ",".join(str(r[v]) for v in variants) + "\n")
        subprocess.run([str(PUSHSIM), "plot", str(per_dir), "--x", "offset", "--y", ",".join(variants),
                        "--out", str(out / f"mpc_sweep_{d}.png"), "--height", "420",
                        "--title", f"Largest impulse ({d}) vs time from the double support [N s]"], check=True)
    mean = {v: sum(r[v] for r in rows) / len(rows) for v in variants}
    print("mean over the sweep: " + ", ".join(f"{v} {mean[v]:.1f} N s" for v in variants) + "\n")


def standing(out):
    yaml = lambda controller: "\n".join([
        "robot:", f"  urdf: {URDF}", "  posture: stand_centered", "world:", "  wall: {enabled: false}",
        "duration: 6.0", "controller:"] + [f"  {k}: {v}" for k, v in controller.items()]) + "\n"
    cases = {"lqr_momentum (ankles)": {"type": "lqr_momentum"},
             "MPC + ID-QP, idqp_stance_damping 0 (rigid)": {"type": "walking_lqr", "planner": "mpc",
                                                            "stabilizer": "id_qp", "idqp_stance_damping": 0},
             "MPC + ID-QP": {"type": "walking_lqr", "planner": "mpc", "stabilizer": "id_qp"},
             "MPC + ID-QP, recovery_steps 2": {"type": "walking_lqr", "planner": "mpc", "stabilizer": "id_qp",
                                               "recovery_steps": 2},
             "MPC + ID-QP, recovery_steps 2, recovery_dcm_scale 0.5": {
                 "type": "walking_lqr", "planner": "mpc", "stabilizer": "id_qp", "recovery_steps": 2,
                 "recovery_dcm_scale": 0.5}}
    dirs = ["x", "-x", "y", "-y"]
    print("### From standing: largest chest impulse [N s]\n")
    print("| controller | " + " | ".join(dirs) + " |\n|---|" + "---|" * len(dirs))
    for i, (label, c) in enumerate(cases.items()):
        path = write(out, f"standing_{i}", yaml(c))
        # scan 10: standing pushes are not monotonic near the limit (docs/mpc.md)
        row = [maxpush(path, d, 1.0, out / "runs" / f"standing_{i}_{d}.csv", settle=4.0, scan=10) for d in dirs]
        print(f"| {label} | " + " | ".join(f"{x:.1f}" for x in row) + " |")
        sys.stdout.flush()
    print()


def bounds(out):
    """The capture-point bounds for 0, 1 and 2 steps (Koolen et al. 2012's N-step capturability
    on the LIPM), forward and backward, for the push of `directions`: the DCM may start up to
    d_N from the stance sole's centre, d_0 = r (the sole's edge), and with the CoP on the edge
    until the next step lands dt later, at most l_max ahead,
        d_N(dt) = r + (l_max + d_{N-1}(dt') - r) exp(-w dt)
    where d_{N-1}(dt') is the bound from the landed foot with its own next step dt' later (the
    recursion runs from the last step back to the first). The impulse bound
    is m w d_N. m w comes from maxpush's own 0-step bound (capture_point_bound / support
    distance); r and l_max are the sole's and the MPC's reach (mpc_reach_forward 0.14 m,
    mpc_reach_backward 0.10 m), dt_1 = 0.6 s (the swing left 40 % into it), dt_2 = 1.1 s."""
    import math
    path = write(out, "bounds_probe", scenario_yaml(GAIT, walk_duration(GAIT, 8), VARIANTS["mpc+id_qp"], wall=False))
    probe = out / "runs" / "bounds_probe.csv"
    probe.parent.mkdir(parents=True, exist_ok=True)
    subprocess.run([str(PUSHSIM), "maxpush", str(path), "--dir", "x", "--start", "0.2", "--max-impulse", "0.5",
                    "--tolerance", "0.5", "--out", str(probe), "-q"], check=True)
    with open(probe) as f:
        row = next(csv.DictReader(f))
    m_w = float(row["capture_point_bound"]) / float(row["support_distance"])
    w = math.sqrt(9.81 / 0.78)
    r = 0.11  # the sole's front and back edges from its centre: x in [-0.07, 0.15] about 0.04
    measured = {}
    for v in ["preview+id_qp", "mpc+id_qp"]:
        for d in ["x", "-x"]:
            f = out / "runs" / f"directions_{v}_{d}.csv"
            if f.exists():
                with open(f) as fh:
                    measured[(v, d)] = float(next(csv.DictReader(fh))["impulse_recovered"])
    print("### Capture-point bounds and what was recovered, 40 % into the single support [N s]\n")
    print(f"m w = {m_w:.1f} kg/s from maxpush's 0-step bound, w = {w:.3f} 1/s, r = {r} m\n")
    print("| direction | l_max [m] | 0 steps | 1 step | 2 steps | preview + ID-QP | MPC + ID-QP |\n|---|---|---|---|---|---|---|")
    for d, l_max in [("x", 0.14), ("-x", 0.10)]:
        d0 = r
        d1 = r + (l_max + d0 - r) * math.exp(-w * 0.6)
        # two steps: the second lands 1.1 s after the first, which lands 0.6 s after the push
        d1_after_first = r + (l_max + d0 - r) * math.exp(-w * 1.1)
        d2 = r + (l_max + d1_after_first - r) * math.exp(-w * 0.6)
        meas = [measured.get((v, d)) for v in ["preview+id_qp", "mpc+id_qp"]]
        cells = " | ".join("-" if x is None else f"{x:.1f}" for x in meas)
        print(f"| {d} | {l_max} | {m_w * d0:.1f} | {m_w * d1:.1f} | {m_w * d2:.1f} | {cells} |")
    print()


EXPERIMENTS = {"walk": walk, "directions": directions, "phases": phases, "timing": timing, "sweep": sweep,
               "standing": standing, "bounds": bounds}


if __name__ == "__main__":
    add, use = walking_experiments.offsets_option(
        OFFSETS, "phases: comma-separated times from the double support's start [s] "
        "(default: ten from -0.4 to +0.4; each costs about 6 min on 2 cores)")
    walking_experiments.main(__doc__, EXPERIMENTS, add, use, default=[e for e in EXPERIMENTS if e != "sweep"])
