#!/usr/bin/env python3
"""The paper's Fig. 2 (internal filling ablation) from the filling_ablation case's report files:
filling_ablation.csv (one row per scene and variant) and filling_ablation_<scene>_<variant>_slice.csv
(x_m,y_m,z_m,rho_over_rho0,seeded of the particles in a one-layer slab through the scene's centre).
Writes fig2_ablation.csv (the metrics table) and fig2_ablation.png (one slice per scene and variant
coloured by rho/rho0 on a shared scale, and the early-frame jitter of the simulated variants).
Usage: fig2_ablation.py REPORT_DIR [--out-dir results]"""
import argparse
import os
import sys

import numpy as np

from plot_common import plt, read_rows, save, write_csv

# rho/rho0 colour scale: narrow enough to show percent-level deviations in the bulk; values outside
# (unfilled shells, surface layers) take the end colours, their numbers are in fig2_ablation.csv.
COLOUR_RANGE = (0.7, 1.3)

TABLE_HEADER = ["scene", "variant", "particles", "mean_rho_over_rho0", "std_rho_over_rho0",
                "p05_rho_over_rho0", "share_within_1pct", "bulk_particles", "mean_rho_over_rho0_bulk",
                "std_rho_over_rho0_bulk", "p05_rho_over_rho0_bulk", "share_within_1pct_bulk",
                "jitter_mean_m_s"]


def table_rows(summary):
    """The metrics table; jitter is empty where the variant was not simulated (written as 0)."""
    rows = []
    for r in summary:
        jitter = float(r["jitter_mean_m_s"])
        bulk = int(r["bulk_count"])
        rows.append([r["scene"], r["variant"], int(r["particles"]),
                     float(r["mean_all"]), float(r["std_all"]), float(r["p05_all"]),
                     float(r["within_1pct_all"]), bulk,
                     float(r["mean_bulk"]) if bulk else None, float(r["std_bulk"]) if bulk else None,
                     float(r["p05_bulk"]) if bulk else None,
                     float(r["within_1pct_bulk"]) if bulk else None,
                     jitter if jitter > 0 else None])
    return rows


def read_slice(path):
    """In-plane coordinates (the two axes the slab spans) and rho/rho0 of a slice CSV."""
    rows = read_rows(path)
    xyz = np.array([[float(r["x_m"]), float(r["y_m"]), float(r["z_m"])] for r in rows]).reshape(-1, 3)
    rho = np.array([float(r["rho_over_rho0"]) for r in rows])
    if len(rows) == 0:
        return xyz[:, :2], rho, ("x", "y")
    normal = int(np.argmin(xyz.max(axis=0) - xyz.min(axis=0)))  # the slab is one layer thick
    axes = [a for a in range(3) if a != normal]
    return xyz[:, axes], rho, tuple("xyz"[a] for a in axes)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report_dir", help="the --report DIR of `gsph validate filling_ablation`")
    parser.add_argument("--out-dir", default="results")
    args = parser.parse_args()
    summary_path = os.path.join(args.report_dir, "filling_ablation.csv")
    if not os.path.exists(summary_path):
        sys.exit("%s: not found (run `gsph validate filling_ablation --report DIR`)" % summary_path)
    summary = read_rows(summary_path)
    rows = table_rows(summary)
    write_csv(os.path.join(args.out_dir, "fig2_ablation.csv"), TABLE_HEADER, rows)

    scenes = list(dict.fromkeys(r["scene"] for r in summary))
    variants = list(dict.fromkeys(r["variant"] for r in summary))
    figure = plt.figure(figsize=(3.0 * len(variants) + 1.0, 3.0 * len(scenes) + 2.6))
    grid = figure.add_gridspec(len(scenes) + 1, len(variants) + 1,
                               width_ratios=[1] * len(variants) + [0.06],
                               height_ratios=[1] * len(scenes) + [0.75])
    image = None
    for row, scene in enumerate(scenes):
        for column, variant in enumerate(variants):
            axes = figure.add_subplot(grid[row, column])
            path = os.path.join(args.report_dir, "filling_ablation_%s_%s_slice.csv" % (scene, variant))
            if not os.path.exists(path):
                axes.text(0.5, 0.5, "no slice", ha="center", va="center", transform=axes.transAxes)
                axes.set_axis_off()
                continue
            plane, rho, names = read_slice(path)
            # Marker area ~ particle disk: the panel spans the scene, so scale by the particle count.
            size = max(1.0, 4000.0 / max(len(rho), 1))
            image = axes.scatter(plane[:, 0], plane[:, 1], c=rho, s=size, cmap="coolwarm",
                                 vmin=COLOUR_RANGE[0], vmax=COLOUR_RANGE[1], linewidths=0)
            axes.set_aspect("equal")
            axes.set_xticks([])
            axes.set_yticks([])
            axes.set_xlabel("%s (%d in slab)" % (names[0], len(rho)), fontsize=8)
            axes.set_ylabel(names[1], fontsize=8)
            if row == 0:
                axes.set_title(variant, fontsize=10)
            if column == 0:
                axes.set_ylabel("%s\n%s" % (scene, names[1]), fontsize=10)
    if image is not None:
        bar = figure.colorbar(image, cax=figure.add_subplot(grid[:len(scenes), -1]), extend="both")
        bar.set_label("rho / rho0")

    jitter_axes = figure.add_subplot(grid[len(scenes), :len(variants)])
    simulated = [r for r in rows if r[-1] is not None]
    if simulated:
        labels = ["%s\n%s" % (r[0], r[1]) for r in simulated]
        jitter_axes.bar(range(len(simulated)), [r[-1] for r in simulated], color="tab:gray")
        jitter_axes.set_xticks(range(len(simulated)))
        jitter_axes.set_xticklabels(labels, fontsize=8)
        jitter_axes.set_yscale("log")
        jitter_axes.set_ylabel("jitter (m/s)")
        jitter_axes.set_title("free-fall jitter: RMS |v - v_com|, mean over the first frames",
                              fontsize=9)
    else:
        jitter_axes.text(0.5, 0.5, "no simulated variant (jitter not measured)", ha="center",
                         va="center", transform=jitter_axes.transAxes)
        jitter_axes.set_axis_off()
    save(figure, os.path.join(args.out_dir, "fig2_ablation.png"))


if __name__ == "__main__":
    main()
