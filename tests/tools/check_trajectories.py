#!/usr/bin/env python3
"""tools.trajectories: every robot of a run has DIR/trajectories/NAME.tum and NAME.truth.tum
in TUM format, and the ATE recomputed from them (poses matched by timestamp, as report.json
does) equals the report's ate_rmse_m, ate_max_m and ate_samples.

    check_trajectories.py RUN_DIR
"""
import json
import math
import sys


def read_tum(path):
    poses = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            fields = line.split()
            if len(fields) != 8:
                sys.exit(f"FAIL: {path}:{number}: expected 't x y z qx qy qz qw'")
            t, x, y, z, qx, qy, qz, qw = (float(v) for v in fields)
            if abs(qx * qx + qy * qy + qz * qz + qw * qw - 1) > 1e-6 or z or qx or qy:
                sys.exit(f"FAIL: {path}:{number}: not a planar pose with a unit quaternion")
            poses[fields[0]] = (x, y)  # the timestamp text: exact microseconds
    return poses


def main():
    run_dir = sys.argv[1]
    with open(f"{run_dir}/report.json") as f:
        report = json.load(f)
    robots = report["robots"]
    if not robots:
        sys.exit("FAIL: the report has no robot")
    for robot in robots:
        name = robot["name"]
        estimate = read_tum(f"{run_dir}/trajectories/{name}.tum")
        truth = read_tum(f"{run_dir}/trajectories/{name}.truth.tum")
        errors = [math.dist(p, truth[t]) for t, p in estimate.items() if t in truth]
        if not errors:
            sys.exit(f"FAIL: {name}: no estimated pose has a ground-truth pose at its time")
        rmse = math.sqrt(sum(e * e for e in errors) / len(errors))
        print(f"{name}: {len(errors)} poses, ATE {rmse:.6f} m (report {robot['ate_rmse_m']:.6f}),"
              f" max {max(errors):.6f} m (report {robot['ate_max_m']:.6f})")
        if len(errors) != robot["ate_samples"]:
            sys.exit(f"FAIL: {name}: {len(errors)} matched poses, the report {robot['ate_samples']}")
        if abs(rmse - robot["ate_rmse_m"]) > 1e-6 or abs(max(errors) - robot["ate_max_m"]) > 1e-6:
            sys.exit(f"FAIL: {name}: the ATE from the TUM files differs from the report's")
    print("PASS")


main()
