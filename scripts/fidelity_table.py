#!/usr/bin/env python3
"""Tabulates the rendering fidelity of `gsph run` directories (their fidelity.csv, written with
render.fidelity.enabled; docs/findings/rendering_fidelity.md): per run the PNG frames measured, the
worst and mean IoU, the worst share of covered pixels outside the fluid and of fluid pixels left
uncovered, how many frames meet IoU >= 0.9 with at most 5 % outside, and the last frame's shape
statistics. Optionally copies each fidelity.csv to CSV_DIR/<run name>.csv.
Usage: fidelity_table.py RUN_DIR... [--csv-dir results/fidelity] > table.md"""
import argparse
import csv
import os
import shutil


def read(run_dir):
    with open(os.path.join(run_dir, "fidelity.csv")) as f:
        return list(csv.DictReader(f))


def summary(rows):
    iou = [float(r["iou"]) for r in rows]
    outside = [float(r["covered_outside_fraction"]) for r in rows]
    holes = [float(r["fluid_uncovered_fraction"]) for r in rows]
    meets = sum(1 for a, b in zip(iou, outside) if a >= 0.9 and b <= 0.05)
    last = rows[-1]
    worst = min(range(len(rows)), key=lambda k: iou[k])
    return {
        "frames": len(rows),
        "min_iou": min(iou),
        "min_iou_time": float(rows[worst]["time_s"]),
        "mean_iou": sum(iou) / len(iou),
        "max_outside": max(outside),
        "mean_outside": sum(outside) / len(outside),
        "max_holes": max(holes),
        "meets": meets,
        "last_iou": iou[-1],
        "last_outside": outside[-1],
        "last_ratio39": float(last["axis_ratio_ge_3_9_fraction"]),
        "last_ratio2": float(last["axis_ratio_ge_2_fraction"]),
        "last_median_axis": float(last["median_largest_axis_over_r"]),
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--csv-dir")
    args = parser.parse_args()
    print("| run | frames | IoU min (at t) | IoU mean | outside max | outside mean | holes max | "
          "frames with IoU >= 0.9 and outside <= 5 % | last frame: IoU, outside | last frame: ratio >= 3.9, >= 2, "
          "median largest axis / r |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for run in args.runs:
        name = os.path.basename(os.path.normpath(run))
        s = summary(read(run))
        print(f"| {name} | {s['frames']} | {s['min_iou']:.3f} ({s['min_iou_time']:.2f} s) | {s['mean_iou']:.3f} | "
              f"{100 * s['max_outside']:.1f} % | {100 * s['mean_outside']:.1f} % | {100 * s['max_holes']:.1f} % | "
              f"{s['meets']} of {s['frames']} | {s['last_iou']:.3f}, {100 * s['last_outside']:.1f} % | "
              f"{100 * s['last_ratio39']:.1f} %, {100 * s['last_ratio2']:.1f} %, {s['last_median_axis']:.2f} |")
        if args.csv_dir:
            os.makedirs(args.csv_dir, exist_ok=True)
            shutil.copyfile(os.path.join(run, "fidelity.csv"), os.path.join(args.csv_dir, name + ".csv"))


if __name__ == "__main__":
    main()
