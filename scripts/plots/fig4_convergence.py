#!/usr/bin/env python3
"""The paper's Fig. 4: per-iteration error of the divergence-free and the density solve at frame 120,
from the convergence case's convergence_step120.csv (solve,iteration,error_percent), with the
solver tolerances of the case file it ran (cases/convergence.json) as horizontal lines.
Usage: fig4_convergence.py CONVERGENCE_CSV [--out-dir results] [--case cases/convergence.json]"""
import argparse
import json
import os
import sys

from matplotlib.ticker import MaxNLocator

from plot_common import plt, read_rows, save, write_csv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

LABELS = {"divergence": "velocity divergence (divergence-free solve)",
          "density": "density error (density solve)"}


def tolerances_percent(case_path):
    """Tolerance of each solve in percent of rho0, as set in the case file."""
    with open(case_path) as handle:
        solver = json.load(handle)["solver"]
    return {"divergence": float(solver["divergence"]["max_divergence_error_percent"]),
            "density": float(solver["density"]["max_density_error_percent"])}


def histories(csv_path):
    """{solve: [(iteration, error_percent), ...]} in iteration order."""
    series = {}
    for row in read_rows(csv_path):
        series.setdefault(row["solve"], []).append((int(row["iteration"]), float(row["error_percent"])))
    for points in series.values():
        points.sort()
    return series


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="convergence_step120.csv of `gsph validate convergence --report DIR`")
    parser.add_argument("--out-dir", default="results")
    parser.add_argument("--case", default=os.path.join(ROOT, "cases", "convergence.json"),
                        help="the case file the history comes from (for the tolerances)")
    args = parser.parse_args()
    series = histories(args.csv)
    if not series:
        sys.exit("%s: no rows" % args.csv)
    tolerance = tolerances_percent(args.case)

    rows = [(solve, k, error, tolerance.get(solve)) for solve in ("divergence", "density")
            for k, error in series.get(solve, [])]
    write_csv(os.path.join(args.out_dir, "fig4_convergence.csv"),
              ["solve", "iteration", "error_percent", "tolerance_percent"], rows)

    figure, axes = plt.subplots(figsize=(6.4, 4.2))
    colours = {"divergence": "tab:blue", "density": "tab:orange"}
    for solve in ("divergence", "density"):
        if solve not in series:
            continue
        k, error = zip(*series[solve])
        axes.plot(k, error, "o-", markersize=3, color=colours[solve], label=LABELS[solve])
    drawn = set()
    for solve, value in tolerance.items():
        if value in drawn:
            continue
        drawn.add(value)
        same = [s for s, v in tolerance.items() if v == value]
        axes.axhline(value, color="k", linestyle="--", linewidth=1,
                     label="tolerance %g %% (%s)" % (value, " and ".join(same)))
    axes.set_yscale("log")
    axes.xaxis.set_major_locator(MaxNLocator(integer=True))
    axes.set_xlabel("iteration")
    axes.set_ylabel("error (% of rest density)")
    axes.set_title("Solver convergence at frame 120 (both solves started from zero pressure)")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=8)
    save(figure, os.path.join(args.out_dir, "fig4_convergence.png"))


if __name__ == "__main__":
    main()
