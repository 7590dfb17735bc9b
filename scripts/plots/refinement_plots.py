"""Log-log plots of the refinement study (scripts/refinement.sh): for each case, every
<case>_<quantity>.csv that `gsph validate --report` wrote, with a line of the expected order
through the finest point, or, for an error that tends to a constant, the fitted model
E_inf + C h^p and E_inf. Orders and models are read from the case's metrics (METRICS_JSONL), so
the plot shows what the check judged.
Usage: refinement_plots.py REPORT_DIR METRICS_JSONL OUT_DIR"""
import argparse
import glob
import json
import math
import os

from plot_common import plt, read_rows, save


def orders(metrics_jsonl):
    """{(case, quantity): ("order", fitted, expected, band) from a `.fitted_order` check, or
    ("model", p, E_inf, None) from the error model's rows}."""
    found = {}
    with open(metrics_jsonl) as handle:
        for raw in handle:
            if not raw.strip():
                continue
            case = json.loads(raw)
            values = {m["name"]: m["value"] for m in case["metrics"]}
            for m in case["metrics"]:
                if m["name"].endswith(".fitted_order") and m.get("comparison") == "near":
                    quantity = m["name"][: -len(".fitted_order")]
                    found[(case["case"], quantity)] = ("order", m["value"], m["target"], m["limit"])
                if m["name"].endswith(".converged_error_bound"):
                    quantity = m["name"][: -len(".converged_error_bound")]
                    found[(case["case"], quantity)] = ("model", values.get(quantity + ".model_order"),
                                                       values.get(quantity + ".extrapolated"), None)
    return found


def is_number(value):
    """A finite number (the metrics JSON writes a NaN as the string "nan")."""
    try:
        return math.isfinite(float(value))
    except (TypeError, ValueError):
        return False


def plot_case(case, paths, known, out_dir):
    figure, axes = plt.subplots(figsize=(6, 4.5))
    for path in paths:
        quantity = os.path.basename(path)[len("%s_" % case): -len(".csv")]
        rows = read_rows(path)
        resolution_name = list(rows[0].keys())[0]
        h = [float(row[resolution_name]) for row in rows]
        e = [float(row[quantity]) for row in rows]
        line, = axes.loglog(h, e, "o-", label=quantity)
        finest = min(range(len(h)), key=lambda i: h[i])
        kind, first, second, band = known.get((case, quantity), (None, None, None, None))
        if kind == "order":
            xs = [min(h), max(h)]
            axes.loglog(xs, [e[finest] * (x / h[finest]) ** second for x in xs], ":",
                        color=line.get_color(),
                        label="expected order %.3g ± %.2g (fitted %.3g)" % (second, band, first))
        elif kind == "model" and is_number(first) and is_number(second):
            p, e_inf = float(first), float(second)
            c = (e[finest] - e_inf) / h[finest] ** p
            xs = [min(h) + (max(h) - min(h)) * k / 50 for k in range(51)]
            axes.loglog(xs, [e_inf + c * x ** p for x in xs], ":", color=line.get_color(),
                        label="E_inf + C h^p: E_inf %.3g, p %.3g" % (e_inf, p))
            axes.axhline(e_inf, color=line.get_color(), linewidth=0.6, linestyle="--")
        axes.set_xlabel(resolution_name)
    axes.set_ylabel("error")
    axes.set_title(case)
    axes.legend(fontsize=7)
    save(figure, os.path.join(out_dir, "%s.png" % case))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("report_dir")
    parser.add_argument("metrics_jsonl")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    known = orders(args.metrics_jsonl)
    by_case = {}
    for path in sorted(glob.glob(os.path.join(args.report_dir, "refinement_*.csv"))):
        name = os.path.basename(path)
        case = next((c for (c, q) in known if name.startswith(c + "_")), None)
        if case is not None:
            by_case.setdefault(case, []).append(path)
    for case, paths in by_case.items():
        plot_case(case, paths, known, args.out_dir)
    if not by_case:
        print("refinement_plots: no refinement CSV with a fitted order in %s" % args.report_dir)


if __name__ == "__main__":
    main()
