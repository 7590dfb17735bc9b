#!/usr/bin/env python3
"""Plots of the validation cases from the CSVs `gsph validate --report DIR` writes: hydrostatic
pressure against the exact profile, the dam-break front and residual column against Martin & Moyce
(1952), the orders of convergence of the covariance updates and the implicit-pressure tolerance
ladder. A plot whose CSV is missing is skipped with a message, so a partial run still plots.
Usage: validation_plots.py REPORT_DIR OUT_DIR [--martin-moyce validation/data/martin_moyce_1952.md]"""
import argparse
import glob
import os
import re

import numpy as np
from matplotlib.ticker import NullFormatter

from plot_common import plt, read_columns, read_rows, save

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Simulated end times of the convergence ladders (the cases' t_end): covariance_rotation.cpp
# integrates to T = 1 s, covariance_stretch.cpp to T = 0.5 s, so dt = T / N.
ROTATION_END_S = 1.0
STRETCH_END_S = 0.5
# Below this an error is round-off (the cases' own limit for exact updates over N <= 1000 steps):
# no order to fit.
ROUND_OFF = 1e-12


def read_data_table(path, header):
    """The numeric block after the line `header` ("T,Z" or "tau,H") of the Martin & Moyce file."""
    x, y, inside = [], [], False
    with open(path) as handle:
        for line in handle:
            line = line.strip()
            if line == header:
                inside = True
            elif inside:
                if not line or not re.match(r"^[-+0-9.eE]+,[-+0-9.eE]+$", line):
                    break
                a, b = line.split(",")
                x.append(float(a))
                y.append(float(b))
    if not x:
        raise ValueError("%s: no table after a line %r" % (path, header))
    return x, y


def plot_hydrostatic(report_dir, out_dir):
    path = os.path.join(report_dir, "hydrostatic_pressure.csv")
    if not os.path.exists(path):
        return "hydrostatic_pressure.png: skipped, no %s" % path
    c = read_columns(path, ["z_m", "p_pa", "p_exact_pa"])
    order = np.argsort(c["z_m"])
    figure, axes = plt.subplots(figsize=(6.0, 4.2))
    axes.scatter(c["z_m"], c["p_pa"], s=4, alpha=0.5, label="simulated particles")
    axes.plot(np.array(c["z_m"])[order], np.array(c["p_exact_pa"])[order], "k-",
              label="exact rho0 g (H - z)")
    axes.set_xlabel("height z (m)")
    axes.set_ylabel("pressure p (Pa)")
    axes.set_title("Hydrostatic column")
    axes.grid(True, alpha=0.3)
    axes.legend()
    save(figure, os.path.join(out_dir, "hydrostatic_pressure.png"))
    return None


def dam_break_series(report_dir, suffix):
    """[(particles across, path)] of dam_break_n<N>_<suffix>.csv, by resolution."""
    found = []
    for path in glob.glob(os.path.join(report_dir, "dam_break_n*_%s.csv" % suffix)):
        match = re.search(r"dam_break_n(\d+)_%s\.csv$" % suffix, path)
        if match:
            found.append((int(match.group(1)), path))
    return sorted(found)


def plot_dam_break(report_dir, out_dir, data_path, suffix, columns, labels, title, name):
    series = dam_break_series(report_dir, suffix)
    if not series:
        return "%s: skipped, no dam_break_n*_%s.csv in %s" % (name, suffix, report_dir)
    figure, axes = plt.subplots(figsize=(6.0, 4.2))
    for across, path in series:
        c = read_columns(path, columns)
        axes.plot(c[columns[0]], c[columns[1]], "-", label="simulated, %d particles across" % across)
    if os.path.exists(data_path):
        x, y = read_data_table(data_path, ",".join(columns))
        axes.plot(x, y, "ko", markersize=4, label="Martin & Moyce (1952)")
    else:
        print("%s: no experiment points, %s not found" % (name, data_path))
    axes.set_xlabel(labels[0])
    axes.set_ylabel(labels[1])
    axes.set_title(title)
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize=8)
    save(figure, os.path.join(out_dir, name))
    return None


def metric_values(path):
    """{metric name: value} of a case's metrics CSV (case,metric,value,...)."""
    return {row["metric"]: float(row["value"]) for row in read_rows(path)}


def slope(dt, error):
    """Least-squares slope of log error against log dt: the observed order of convergence."""
    return np.polyfit(np.log(dt), np.log(error), 1)[0]


def ladder(metrics, pattern):
    """[(N, value)] of the metrics whose name matches `pattern` (one group: N), by N."""
    points = []
    for name, value in metrics.items():
        match = re.fullmatch(pattern, name)
        if match:
            points.append((int(match.group(1)), value))
    return sorted(points)


def draw_ladder(axes, points, end_s, label):
    if len(points) < 2:
        return
    dt = np.array([end_s / n for n, _ in points])
    error = np.abs(np.array([v for _, v in points]))
    fitted = "round-off" if error.max() < ROUND_OFF else "slope %.2f" % slope(dt, error)
    axes.loglog(dt, error, "o-", label="%s (%s)" % (label, fitted))


def plot_covariance(report_dir, out_dir):
    rotation = os.path.join(report_dir, "covariance_rotation.csv")
    stretch = os.path.join(report_dir, "covariance_stretch.csv")
    if not os.path.exists(rotation) and not os.path.exists(stretch):
        return "covariance_convergence.png: skipped, no covariance_rotation.csv or covariance_stretch.csv"
    figure, (left, right) = plt.subplots(1, 2, figsize=(11.0, 4.2))
    if os.path.exists(rotation):
        metrics = metric_values(rotation)
        for integrator in ("implicit_euler", "cayley"):
            draw_ladder(left, ladder(metrics, r"%s\.error_vs_exact\.N(\d+)" % integrator),
                        ROTATION_END_S, integrator)
        left.set_title("rigid rotation: error of Sigma at T = %g s" % ROTATION_END_S, fontsize=10)
    else:
        left.text(0.5, 0.5, "no covariance_rotation.csv", ha="center", transform=left.transAxes)
    left.set_ylabel("relative Frobenius error")
    if os.path.exists(stretch):
        metrics = metric_values(stretch)
        fields = sorted({name.split(".")[0] for name in metrics})
        for field in fields:
            for integrator in ("implicit_euler", "cayley"):
                draw_ladder(right, ladder(metrics, r"%s\.N(\d+)\.%s\.log_det_ratio" % (
                    re.escape(field), integrator)), STRETCH_END_S, "%s, %s" % (integrator, field))
        right.set_title("trace-free stretch: |log det Sigma_N / det Sigma_0| at T = %g s\n"
                        "(exact: 0; the exponential update keeps it to round-off)" % STRETCH_END_S,
                        fontsize=10)
    else:
        right.text(0.5, 0.5, "no covariance_stretch.csv", ha="center", transform=right.transAxes)
    right.set_ylabel("volume error |log det ratio|")
    for axes in (left, right):
        axes.set_xlabel("time step dt (s)")
        steps = sorted({x for line in axes.get_lines() for x in line.get_xdata()})
        axes.xaxis.set_minor_formatter(NullFormatter())  # label the ladder's own steps instead
        axes.set_xticks(steps)
        axes.set_xticklabels(["%g" % x for x in steps])
        axes.grid(True, which="both", alpha=0.3)
        if axes.get_legend_handles_labels()[0]:
            axes.legend(fontsize=8)
    save(figure, os.path.join(out_dir, "covariance_convergence.png"))
    return None


def plot_implicit_pressure(report_dir, out_dir):
    path = os.path.join(report_dir, "implicit_pressure_tolerances.csv")
    if not os.path.exists(path):
        return "implicit_pressure_tolerance.png: skipped, no %s" % path
    rows = read_rows(path)
    figure, axes = plt.subplots(figsize=(6.0, 4.2))
    for scene in dict.fromkeys(r["scene"] for r in rows):
        points = sorted((float(r["tolerance_percent"]), float(r["q_relative_error"]))
                        for r in rows if r["scene"] == scene)
        tolerance, error = zip(*points)
        axes.loglog(tolerance, error, "o-", label=scene)
    axes.set_xlabel("density solve tolerance (% of rho0)")
    axes.set_ylabel("|q_DFSPH - q_direct| / |q_direct|")
    axes.set_title("DFSPH density solve against the direct solve")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend()
    save(figure, os.path.join(out_dir, "implicit_pressure_tolerance.png"))
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report_dir", help="the --report DIR of `gsph validate`")
    parser.add_argument("out_dir", help="where the PNGs go (results/validation)")
    parser.add_argument("--martin-moyce",
                        default=os.path.join(ROOT, "validation", "data", "martin_moyce_1952.md"))
    args = parser.parse_args()
    messages = [
        plot_hydrostatic(args.report_dir, args.out_dir),
        plot_dam_break(args.report_dir, args.out_dir, args.martin_moyce, "front", ["T", "Z"],
                       ["T = t sqrt(2g/a)", "Z = z / a (front position)"],
                       "Dam break: surge front", "dam_break_front.png"),
        plot_dam_break(args.report_dir, args.out_dir, args.martin_moyce, "height", ["tau", "H"],
                       ["tau = t sqrt(g/a)", "H = h / (2a) (residual column)"],
                       "Dam break: residual column height", "dam_break_height.png"),
        plot_covariance(args.report_dir, args.out_dir),
        plot_implicit_pressure(args.report_dir, args.out_dir),
    ]
    for message in messages:
        if message:
            print(message)


if __name__ == "__main__":
    main()
