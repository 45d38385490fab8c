#!/usr/bin/env python3
"""A long pushsim-gui session under Xvfb with scripted input, for memory and frame time over time.

The robot stands under scenarios/soak_random_pushes.yaml (seeded random pushes every 2-4 s) while
the script drags a push onto it, changes the camera, the LQR's torque cost R and the speed, and
resets the session, over and over. The app's --stats file then holds a sample a minute (frame
time median and p95, resident memory, simulated time); this prints them and the change of each
from the first minutes to the last.

  tools/gui_soak.py --minutes 20 --out /tmp/gui_soak     # needs xvfb-run and build/bin/pushsim-gui
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def script_lines(sim_seconds):
    """The scripted input, in simulated seconds (the script's clock counts across resets)."""
    lines = []
    t = 2.0
    k = 0
    cameras = ["side", "front", "follow", "free"]
    while t < sim_seconds:
        # a push dragged from the window's middle to the right (the robot stands there at start)
        lines.append(f"{t:.2f} drag 640 330 720 340 8")
        lines.append(f"{t + 0.5:.2f} camera {cameras[k % len(cameras)]}")
        lines.append(f"{t + 1.0:.2f} key {'WASD'[k % 4]}")
        if k % 3 == 0:
            lines.append(f"{t + 1.5:.2f} param R {100 + 20 * (k % 5)}")
        if k % 10 == 9:
            lines.append(f"{t + 2.0:.2f} reset")
        t += 5.0
        k += 1
    lines.append(f"{sim_seconds:.2f} quit")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--minutes", type=float, default=20.0, help="simulated minutes of session")
    ap.add_argument("--out", required=True, help="folder for the script, stats.json and the app's output")
    ap.add_argument("--gui", default=os.path.join(ROOT, "build", "bin", "pushsim-gui"))
    ap.add_argument("--speed", type=float, default=1.0, help="the app's --speed")
    args = ap.parse_args()
    if shutil.which("xvfb-run") is None:
        sys.exit("gui_soak.py: xvfb-run is not installed (Debian package xvfb)")
    if not os.access(args.gui, os.X_OK):
        sys.exit(f"gui_soak.py: no program {args.gui} (scripts/run.sh builds it)")
    os.makedirs(args.out, exist_ok=True)
    script = os.path.join(args.out, "script.txt")
    with open(script, "w") as f:
        f.write("\n".join(script_lines(60.0 * args.minutes)) + "\n")
    stats = os.path.join(args.out, "stats.json")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", args.gui,
           os.path.join(ROOT, "scenarios", "soak_random_pushes.yaml"), "--width", "1280", "--height", "720",
           "--script", script, "--stats", stats, "--speed", str(args.speed)]
    t0 = time.time()
    with open(os.path.join(args.out, "gui.log"), "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    wall = time.time() - t0
    if rc != 0:
        sys.exit(f"gui_soak.py: pushsim-gui exited {rc} after {wall:.0f} s; see {args.out}/gui.log")
    with open(stats) as f:
        s = json.load(f)
    rows = s["timeline"]
    print(f"{s['frames']} frames in {s['wall_time']:.0f} s, {s['sim_time']:.0f} s simulated; "
          f"whole session: frame median {s['frame_ms_median']} ms, p95 {s['frame_ms_p95']} ms")
    print("minute  frames  frame_ms_median  frame_ms_p95  rss_mb  sim_time")
    for r in rows:
        print(f"{r['wall_s'] / 60:6.0f}  {r['frames']:6d}  {r['frame_ms_median']:15.2f}  {r['frame_ms_p95']:12.2f}"
              f"  {r['rss_mb']:6.1f}  {r['sim_time']:8.1f}")
    if len(rows) >= 4:
        head, tail = rows[1:3], rows[-2:]  # the first minute holds the start-up
        avg = lambda rs, k: sum(r[k] for r in rs) / len(rs)
        for k in ("rss_mb", "frame_ms_median", "frame_ms_p95"):
            print(f"{k}: minutes 2-3 {avg(head, k):.2f}, last two {avg(tail, k):.2f}")


if __name__ == "__main__":
    main()
