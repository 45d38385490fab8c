#!/usr/bin/env python3
"""N-step capture bounds (Koolen et al. 2012's capturability on the LIPM) for pushes on a walk in
place, in any ground-plane direction, beside what a sweep measured. docs/mpc.md, "The full sweep".

    tools/capture_bounds.py RESULTS.csv WALK_LOG.csv [--out BOUNDS.csv]

RESULTS.csv is `pushsim sweep sweeps/mpc_8_directions.yaml`'s (columns controller.planner,
push.start [s], push.direction [deg], impulse_recovered [N s]); WALK_LOG.csv is the log.csv of
the same walk undisturbed, for the CoM's position and velocity at each push start and where the
soles stand. The gait is the sweep's: 8 steps in place, step k swinging over [1.5 + 1.1 k,
2.5 + 1.1 k] s, the right foot on odd k.

The bound for at most N = 0, 1, 2 steps is the largest impulse J along u for which the DCM
xi = c + cd / w + u J / (m w), started at the push, can be brought to rest by the LIPM with its
CoP anywhere in the support and its next N feet landing anywhere in the reach, at their planned
touchdowns (an upper bound: the push is taken as instantaneous, the swing as free to move until
it lands, the robot as a point mass with an ideal CoP). With the CoP held in a convex polygon P
for a time dt, the DCM can reach exactly e^(w dt) xi - (e^(w dt) - 1) P (convex: the CoP's
integral is a weighted mean), so each condition is an intersection of convex polygons:
  0 steps: xi in the support polygon (the stance sole, or the hull of both in double support);
  1 step:  e^(w dt1) xi - (e^(w dt1) - 1) P0 meets hull(stance sole, R1 + sole), R1 the reach of
           the swing foot's landing point; the hull is the union over landing points of the
           double support it leaves, both polygons being convex;
  2 steps: for some landing point p1 of the first step (a 9 x 9 grid over R1), the same set
           meets the DCMs from which the CoP in sole(p1) for dt2 reaches hull(sole(p1),
           R2(p1) + sole): (T2 + (e^(w dt2) - 1) sole(p1)) / e^(w dt2).
The soles are x in [-0.07, 0.15] m, y in [-0.05, 0.05] m of the sole frame (docs/humanoid.md);
the reach is the MPC's (mpc_reach_forward 0.14 m, mpc_reach_backward 0.10 m, width 0.16-0.32 m
from the stance sole, on the swing foot's side); m = 62.5 kg, w = sqrt(9.81 / 0.78) 1/s.
Standard library only.
"""
import argparse
import csv
import math
import sys

MASS = 62.5  # [kg]
OMEGA = math.sqrt(9.81 / 0.78)  # [1/s]
SOLE = (-0.07, 0.15, -0.05, 0.05)  # x_min, x_max, y_min, y_max of the sole frame [m]
REACH = {"forward": 0.14, "backward": 0.10, "width_min": 0.16, "width_max": 0.32}  # [m]
# the walk: step k swings over [T0 + 1.1 k, T0 + 1.1 k + 1.0]; the right foot on odd k
T0, SINGLE, DOUBLE, STEPS = 1.5, 1.0, 0.1, 8


def rect(x0, x1, y0, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def shift(poly, p):
    return [(x + p[0], y + p[1]) for x, y in poly]


def scale(poly, k):
    return [(k * x, k * y) for x, y in poly]


def hull(points):
    """Convex hull, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def minkowski(a, b):
    return hull([(p[0] + q[0], p[1] + q[1]) for p in a for q in b])


def intersect(a, b):
    """Whether two convex polygons meet (separating axis theorem)."""
    for poly in (a, b):
        n = len(poly)
        for i in range(n):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % n]
            nx, ny = y1 - y0, x0 - x1
            pa = [nx * x + ny * y for x, y in a]
            pb = [nx * x + ny * y for x, y in b]
            if max(pa) < min(pb) - 1e-12 or max(pb) < min(pa) - 1e-12:
                return False
    return True


def sole_at(p):
    return shift(rect(*SOLE), p)


def reach_from(stance, swing_side):
    """Where the swing foot's sole origin may land, from the stance sole's origin (yaw 0)."""
    s = 1.0 if swing_side == "left" else -1.0
    y0, y1 = sorted((s * REACH["width_min"], s * REACH["width_max"]))
    return shift(rect(-REACH["backward"], REACH["forward"], y0, y1), stance)


def side_of(k):
    return "right" if k % 2 == 1 else "left"


def gait_at(t, soles):
    """At t: the support polygon, and the next two landings as (time to land, swing side)."""
    for k in range(STEPS):
        lift = T0 + 1.1 * k
        land = lift + SINGLE
        if lift <= t < land:
            stance = soles["left" if side_of(k) == "right" else "right"]
            return sole_at(stance), stance, [(land - t, side_of(k)), (land + DOUBLE + SINGLE - t, side_of(k + 1))]
        if land <= t < land + DOUBLE:
            # double support: the hull of both; the next swing lifts off at its end, from the
            # foot that just landed as its stance
            nxt = k + 1
            stance = soles[side_of(k)]
            support = hull(sole_at(soles["left"]) + sole_at(soles["right"]))
            return support, stance, [(land + DOUBLE + SINGLE - t, side_of(nxt)),
                                     (land + 2 * (DOUBLE + SINGLE) - t, side_of(nxt + 1))]
    raise ValueError(f"t = {t} s is not inside the walk")


def capturable(xi, support, stance, landings, steps):
    if steps == 0:
        return intersect([xi], support) if len(support) > 2 else False
    dt1, side1 = landings[0]
    e1 = math.exp(OMEGA * dt1)
    reach1 = reach_from(stance, side1)
    reachable1 = shift(scale(support, -(e1 - 1.0)), (e1 * xi[0], e1 * xi[1]))
    if steps == 1:
        target = hull(sole_at(stance) + minkowski(reach1, rect(*SOLE)))
        return intersect(reachable1, target)
    dt2 = landings[1][0] - dt1
    e2 = math.exp(OMEGA * dt2)
    x0, y0 = min(p[0] for p in reach1), min(p[1] for p in reach1)
    x1, y1 = max(p[0] for p in reach1), max(p[1] for p in reach1)
    for i in range(9):
        for j in range(9):
            p1 = (x0 + (x1 - x0) * i / 8, y0 + (y1 - y0) * j / 8)
            reach2 = reach_from(p1, landings[1][1])
            target2 = hull(sole_at(p1) + minkowski(reach2, rect(*SOLE)))
            pre = scale(minkowski(target2, scale(sole_at(p1), e2 - 1.0)), 1.0 / e2)
            if intersect(reachable1, pre):
                return True
    return False


def bound(c, cd, u, support, stance, landings, steps, j_max=200.0):
    """The largest impulse along u [N s] that leaves the walk capturable in `steps` steps."""
    xi0 = (c[0] + cd[0] / OMEGA, c[1] + cd[1] / OMEGA)

    def ok(j):
        d = j / (MASS * OMEGA)
        return capturable((xi0[0] + u[0] * d, xi0[1] + u[1] * d), support, stance, landings, steps)

    if not ok(0.0):
        return 0.0
    lo, hi = 0.0, j_max
    if ok(hi):
        return hi
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return lo


def walk_state(log_path):
    rows = {}
    with open(log_path) as f:
        for r in csv.DictReader(f):
            rows[round(float(r["t"]), 3)] = r
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("walk_log")
    ap.add_argument("--out")
    a = ap.parse_args()
    state = walk_state(a.walk_log)
    measured = {}
    with open(a.results) as f:
        for r in csv.DictReader(f):
            key = (float(r["push.start"]), float(r["push.direction"]))
            measured.setdefault(key, {})[r["controller.planner"]] = float(r["impulse_recovered"])
    out_rows = []
    for (t, deg), m in sorted(measured.items()):
        r = state.get(round(t, 3))
        if r is None:
            sys.exit(f"capture_bounds: {a.walk_log}: no row at t = {t} s")
        c = (float(r["com_x"]), float(r["com_y"]))
        cd = (float(r["comd_x"]), float(r["comd_y"]))
        soles = {"left": (float(r["sole_l_x"]), float(r["sole_l_y"])),
                 "right": (float(r["sole_r_x"]), float(r["sole_r_y"]))}
        u = (math.cos(math.radians(deg)), math.sin(math.radians(deg)))
        support, stance, landings = gait_at(t, soles)
        # in at most N steps: a walk captured with one step is also captured with two
        b = [bound(c, cd, u, support, stance, landings, n) for n in (0, 1, 2)]
        b[1] = max(b[0], b[1])
        b[2] = max(b[1], b[2])
        out_rows.append({"push.start": t, "push.direction": deg, "bound_0": b[0], "bound_1": b[1], "bound_2": b[2],
                         "preview": m.get("preview", float("nan")), "mpc": m.get("mpc", float("nan"))})
    if a.out:
        with open(a.out, "w") as f:
            w = csv.DictWriter(f, fieldnames=list(out_rows[0]))
            w.writeheader()
            w.writerows(out_rows)
    print("| t [s] | direction [deg] | 0 steps | 1 step | 2 steps | fixed | MPC |\n|---|---|---|---|---|---|---|")
    for r in out_rows:
        print(f"| {r['push.start']:.1f} | {r['push.direction']:.0f} | {r['bound_0']:.1f} | {r['bound_1']:.1f} | "
              f"{r['bound_2']:.1f} | {r['preview']:.1f} | {r['mpc']:.1f} |")


if __name__ == "__main__":
    main()
