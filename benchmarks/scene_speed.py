#!/usr/bin/env python3
"""Wall time of the scenes of prm/ for two builds, side by side in one run.

Runs every scene with the executable (and scene folder) "before" and "after",
alternating, --repeat times each, and prints one table row per scene: the
DoFs, the fastest wall time of each build, the speed-up and the summary
lines (beat table or tracked points) of both, so that a speed-up is read
next to what it computed.

    python3 benchmarks/scene_speed.py \\
        --before "env LD_LIBRARY_PATH=OLD_BUILD OLD_BUILD/sarcomere" \\
        --before-prm OLD_CHECKOUT/prm --after build/sarcomere --after-prm prm
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import time

# scene file, extra --set entries, label
SCENES = [
    ("default.prm", [], "default.prm"),
    ("lv_heartbeat.prm", ["Time/End time=0.8"], "lv_heartbeat.prm, one beat"),
    ("beam_twitch.prm", [], "beam_twitch.prm"),
    ("land2015_problem1.prm", [], "Land 2015 Problem 1"),
    ("land2015_problem2.prm", [], "Land 2015 Problem 2"),
    ("land2015_problem3.prm", [], "Land 2015 Problem 3"),
]


def run(command, prm, sets, folder):
    """Runs one scene; returns (wall time [s], its output)."""
    arguments = shlex.split(command) + [prm,
                                        "--set", "Output/Directory=" + folder,
                                        "--set", "Output/Write VTU=false"]
    for s in sets:
        arguments += ["--set", s]
    start = time.time()
    result = subprocess.run(arguments, capture_output=True, text=True)
    wall = time.time() - start
    if result.returncode != 0:
        sys.exit("failed: " + " ".join(arguments) + "\n" + result.stderr[-2000:])
    return wall, result.stdout


def summary(output):
    """The lines of the run's summary that hold its results."""
    lines = output.splitlines()
    keep = [l.strip() for l in lines
            if re.match(r"\s+1\s+\d", l) or "point " in l or "summary:" in l]
    return "; ".join(keep)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--before", required=True)
    parser.add_argument("--before-prm", required=True)
    parser.add_argument("--after", required=True)
    parser.add_argument("--after-prm", required=True)
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--work", default="scene_speed_runs")
    parser.add_argument("--only", default="", help="comma-separated scene files")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    print("| scene | DoFs | before [s] | after [s] | speed-up | before: summary | after: summary |")
    print("|---|---|---|---|---|---|---|")
    for prm, sets, label in SCENES:
        if args.only and prm not in args.only.split(","):
            continue
        walls = {"before": [], "after": []}
        outputs = {}
        for k in range(args.repeat):
            for side in ("before", "after"):
                command = getattr(args, side)
                folder = os.path.join(args.work, side + "_" + prm[:-4])
                wall, out = run(command,
                                os.path.join(getattr(args, side + "_prm"), prm),
                                sets, folder)
                walls[side].append(wall)
                outputs[side] = out
        dofs = re.search(r"(\d+) DoFs", outputs["after"])
        b, a = min(walls["before"]), min(walls["after"])
        print("| %s | %s | %.2f | %.2f | %.2f | %s | %s |"
              % (label, dofs.group(1) if dofs else "?", b, a, b / a,
                 summary(outputs["before"]), summary(outputs["after"])),
              flush=True)


if __name__ == "__main__":
    main()
