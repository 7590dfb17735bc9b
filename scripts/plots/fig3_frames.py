#!/usr/bin/env python3
"""The paper's Fig. 3: a strip of N evenly spaced rendered frames of a `gsph run` directory
(frames/NNNN.png) with the simulated time under each. The time of PNG k follows the run's frame
schedule (src/sim/run_case.cpp: an output frame at step 0 and when output.frame_interval_steps
divides the step, or when the time passes the next multiple of output.frame_interval_s;
src/output/png_frame_sink.cpp: a PNG at an output frame at least render.frame_interval_steps after the
last PNG), replayed over the run's stats.csv (step,time_s,dt_s,...) and checked against the
number of PNGs; without stats.csv or on a mismatch the frames are labelled by index.
Usage: fig3_frames.py RUN_DIR [--count 6] [--out results/fig3_frames.png]"""
import argparse
import glob
import json
import os

import matplotlib.image as mpimg

from plot_common import plt, read_rows, save


def frame_schedule(case, stats_rows):
    """Simulated time of each PNG the run wrote, replaying the frame rules over stats.csv."""
    output = case.get("output", {})
    interval_steps = int(output.get("frame_interval_steps", 0))
    interval_s = float(output.get("frame_interval_s", 0.04))
    render_steps = int(case.get("render", {}).get("frame_interval_steps", 1))
    output_frames = [(0, 0.0)]  # (step, time_s): the initial state is frame 0
    next_time = interval_s
    for row in stats_rows:
        step, time_s, dt_s = int(row["step"]), float(row["time_s"]), float(row["dt_s"])
        if interval_steps > 0:
            due = step % interval_steps == 0
        else:
            due = time_s >= next_time - 0.5 * dt_s
            while next_time <= time_s + 0.5 * dt_s:
                next_time += interval_s
        if due:
            output_frames.append((step, time_s))
    times, last_step = [], None
    for step, time_s in output_frames:
        if last_step is None or step >= last_step + render_steps:
            last_step = step
            times.append(time_s)
    return times


def frame_labels(run_dir, count):
    """'t = ... s' for each of `count` PNGs when the schedule can be replayed, else 'frame k'."""
    case_path, stats_path = os.path.join(run_dir, "case.json"), os.path.join(run_dir, "stats.csv")
    if os.path.exists(case_path) and os.path.exists(stats_path):
        with open(case_path) as handle:
            case = json.load(handle)
        times = frame_schedule(case, read_rows(stats_path))
        if len(times) == count:
            return ["t = %.3f s" % t for t in times]
        print("fig3_frames: the frame schedule gives %d frames, %s has %d PNGs: labelled by index"
              % (len(times), run_dir, count))
    else:
        print("fig3_frames: no case.json/stats.csv in %s: frames labelled by index" % run_dir)
    return ["frame %d" % k for k in range(count)]


def evenly_spaced(total, count):
    """`count` indices from 0 to total - 1, first and last included."""
    if count >= total:
        return list(range(total))
    if count == 1:
        return [total - 1]
    return [round(k * (total - 1) / (count - 1)) for k in range(count)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", help="a `gsph run -o DIR` directory with frames/*.png")
    parser.add_argument("--count", type=int, default=6, help="frames in the strip")
    parser.add_argument("--out", default=os.path.join("results", "fig3_frames.png"))
    args = parser.parse_args()
    if args.count < 1:
        parser.error("--count: expected a positive integer, got %d" % args.count)
    paths = sorted(glob.glob(os.path.join(args.run_dir, "frames", "*.png")))
    if not paths:
        raise SystemExit("%s: no frames/*.png (was the run rendered? render.enabled)" % args.run_dir)
    labels = frame_labels(args.run_dir, len(paths))
    chosen = evenly_spaced(len(paths), args.count)
    first = mpimg.imread(paths[chosen[0]])
    aspect = first.shape[0] / first.shape[1]
    width = 2.6 * len(chosen)
    figure, axes = plt.subplots(1, len(chosen), figsize=(width, 2.6 * aspect + 0.5), squeeze=False)
    for axis, index in zip(axes[0], chosen):
        axis.imshow(mpimg.imread(paths[index]))
        axis.set_xticks([])
        axis.set_yticks([])
        axis.set_xlabel(labels[index], fontsize=10)
    figure.subplots_adjust(wspace=0.03)
    save(figure, args.out)


if __name__ == "__main__":
    main()
