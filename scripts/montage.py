#!/usr/bin/env python3
"""A montage of rendered frames: one row per `gsph run` directory (its frames/NNNN.png, timed by
its fidelity.csv), one column per requested time (the PNG frame nearest to it), each tile labelled
with the run, the frame's time and its IoU / covered-outside share. Used by
scripts/fidelity_study.sh --results (docs/findings/rendering_fidelity.md).
Usage: montage.py OUT.png --times 0,0.15,0.3,0.6 RUN_DIR[=LABEL]..."""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def frames_of(run_dir):
    with open(os.path.join(run_dir, "fidelity.csv")) as f:
        return list(csv.DictReader(f))


def nearest(rows, t):
    return min(rows, key=lambda r: abs(float(r["time_s"]) - t))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--times", required=True, help="comma-separated seconds")
    parser.add_argument("runs", nargs="+", help="RUN_DIR or RUN_DIR=LABEL")
    args = parser.parse_args()
    times = [float(t) for t in args.times.split(",")]
    runs = [(r.split("=", 1) + [os.path.basename(os.path.normpath(r))])[:2] for r in args.runs]
    fig, axes = plt.subplots(len(runs), len(times), figsize=(3.2 * len(times), 2.9 * len(runs)), squeeze=False)
    for row, (run_dir, label) in enumerate(runs):
        rows = frames_of(run_dir)
        for col, t in enumerate(times):
            frame = nearest(rows, t)
            image = mpimg.imread(os.path.join(run_dir, "frames", "%04d.png" % int(frame["png_frame"])))
            ax = axes[row][col]
            ax.imshow(image)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title("%s, t = %.2f s\nIoU %.3f, outside %.1f %%" % (
                label, float(frame["time_s"]), float(frame["iou"]),
                100 * float(frame["covered_outside_fraction"])), fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=72)


if __name__ == "__main__":
    main()
